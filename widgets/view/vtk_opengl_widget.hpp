// SPDX-License-Identifier: GPL-3.0-or-later
// VTK rendered inside a Qt6 QOpenGLWidget without VTK's Qt module (Debian builds that for
// Qt5): a vtkGenericOpenGLRenderWindow drawing into the widget's framebuffer, mouse events
// forwarded to a vtkGenericRenderWindowInteractor. See docs/qt6-vtk-bridge.md.
#pragma once

#include <QOpenGLWidget>
#include <QPoint>
#include <QSurfaceFormat>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>

namespace cablecell::widgets {

class VtkOpenGLWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  // OpenGL 3.2 core, RGBA8, depth 24, no multisampling: set as the default before QApplication.
  static QSurfaceFormat defaultFormat();
  // Whether this process can create a usable OpenGL context (>= 3.2) at all; cached. False on
  // the offscreen platform, without a display, or when CABLECELL_NO_GL is set. `reason` says why.
  static bool openGLAvailable(QString* reason = nullptr);

  [[nodiscard]] vtkGenericOpenGLRenderWindow* renderWindow() const { return window_; }
  [[nodiscard]] vtkGenericRenderWindowInteractor* interactor() const { return interactor_; }
  // True once initializeGL succeeded.
  [[nodiscard]] bool ready() const { return ready_; }

 signals:
  // A left click without a drag, in device pixels with VTK's origin (bottom left).
  void clicked(QPoint display_position);
  // The context could not be used; the owner should replace this widget by a message.
  void contextFailed(const QString& reason);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void onWindowEvent(vtkObject* caller, unsigned long event, void* call_data);
  void releaseGraphics();
  // Sets the interactor's event position (device pixels, y flipped) and modifiers.
  void setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0);

  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  bool ready_ = false;
  bool painting_ = false;
  int wheel_accumulator_ = 0;
  QPoint press_position_;
  bool press_moved_ = false;
  bool left_pressed_ = false;  // between a left press and its release
};

}  // namespace cablecell::widgets
