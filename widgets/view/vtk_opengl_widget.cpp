// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QGuiApplication>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QScopedValueRollback>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>

#include <cmath>

namespace cablecell::widgets {

QSurfaceFormat VtkOpenGLWidget::defaultFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(0);
  format.setSamples(0);  // VTK multisamples in its own framebuffer
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return format;
}

bool VtkOpenGLWidget::openGLAvailable(QString* reason) {
  // Probed once: a QOpenGLWidget on a platform without GL (offscreen in Qt 6.4) never gets a
  // context, and VTK would dereference the missing one.
  static QString why;
  static const bool available = [] {
    if (!qEnvironmentVariableIsEmpty("CABLECELL_NO_GL")) {
      why = QStringLiteral("OpenGL is switched off (CABLECELL_NO_GL is set)");
      return false;
    }
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal")) {
      why = QStringLiteral("the \"%1\" platform has no OpenGL").arg(platform);
      return false;
    }
    QOpenGLContext context;
    context.setFormat(defaultFormat());
    if (!context.create()) {
      why = QStringLiteral("no OpenGL context could be created on the \"%1\" platform").arg(platform);
      return false;
    }
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface)) {
      why = QStringLiteral("the OpenGL context could not be made current");
      return false;
    }
    const auto version = context.format().version();
    context.doneCurrent();
    if (version < qMakePair(3, 2)) {
      why = QStringLiteral("OpenGL %1.%2 found, 3.2 or newer needed").arg(version.first).arg(version.second);
      return false;
    }
    return true;
  }();
  if (reason) *reason = why;
  return available;
}

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(160, 120);

  window_->SetReadyForRendering(false);
  window_->SetFrameBlitModeToBlitToCurrent();
  window_->SetMultiSamples(0);
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkOpenGLWidget::onWindowEvent);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkOpenGLWidget::onWindowEvent);
  window_->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkOpenGLWidget::onWindowEvent);

  interactor_->SetRenderWindow(window_);
  // Events only schedule update(); paintGL renders.
  interactor_->EnableRenderOff();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  interactor_->Initialize();
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  // Disconnect first: aboutToBeDestroyed must not reach a half-destroyed widget.
  if (QOpenGLContext* ctx = context()) {
    disconnect(ctx, nullptr, this, nullptr);
    if (ready_) {
      makeCurrent();
      releaseGraphics();
      doneCurrent();
    }
  }
  window_->RemoveAllObservers();
}

void VtkOpenGLWidget::releaseGraphics() {
  if (!ready_) return;
  window_->Finalize();
  window_->SetReadyForRendering(false);
  ready_ = false;
}

void VtkOpenGLWidget::onWindowEvent(vtkObject*, unsigned long event, void* call_data) {
  switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Not QOpenGLWidget::makeCurrent(): that rebinds Qt's framebuffer behind VTK's cached state.
      if (QOpenGLContext* ctx = context()) ctx->makeCurrent(ctx->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool& current = *static_cast<bool*>(call_data);
      current = context() != nullptr && QOpenGLContext::currentContext() == context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      if (!painting_) update();
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::initializeGL() {
  QOpenGLContext* ctx = context();
  if (!ctx || !ctx->isValid()) {
    emit contextFailed(QStringLiteral("the 3D view got no OpenGL context"));
    return;
  }
  if (ctx->format().version() < qMakePair(3, 2)) {
    emit contextFailed(QStringLiteral("OpenGL %1.%2 is too old for the 3D view (3.2 needed)")
                           .arg(ctx->format().majorVersion())
                           .arg(ctx->format().minorVersion()));
    return;
  }
  connect(
      ctx, &QOpenGLContext::aboutToBeDestroyed, this, [this] { releaseGraphics(); }, Qt::DirectConnection);
  window_->SetOwnContext(0);
  window_->SetReadyForRendering(true);
  window_->SetMapped(1);
  window_->OpenGLInitContext();
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->vtkglDepthFunc(GL_LEQUAL);
  ready_ = true;
  resizeGL(width(), height());
}

void VtkOpenGLWidget::resizeGL(int w, int h) {
  const double ratio = devicePixelRatioF();
  const int dw = static_cast<int>(std::lround(w * ratio));
  const int dh = static_cast<int>(std::lround(h * ratio));
  interactor_->UpdateSize(dw, dh);
  window_->SetSize(dw, dh);
  window_->SetDPI(static_cast<int>(std::lround(72.0 * ratio)));
}

void VtkOpenGLWidget::paintGL() {
  if (!ready_) return;
  QScopedValueRollback<bool> guard(painting_, true);
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  // The generic window blits into the framebuffer bound now: Qt's, defaultFramebufferObject().
  window_->Render();
  state->Pop();
}

void VtkOpenGLWidget::setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers,
                                          int repeat) {
  const double ratio = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(std::lround(position.x() * ratio)),
                                        static_cast<int>(std::lround(position.y() * ratio)),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* event) {
  if (!ready_) return;
  setEventInformation(event->position(), event->modifiers());
  press_position_ = event->position().toPoint();
  press_moved_ = false;
  if (event->button() == Qt::LeftButton) left_pressed_ = true;
  switch (event->button()) {
    case Qt::LeftButton:
      interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, event);
      break;
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent, event);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent, event);
      break;
    default:
      break;
  }
  update();
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* event) {
  if (!ready_) return;
  // A move without the left button while it is pressed comes from the window system, not from a
  // drag (another window mapped under the pointer sends one): it must neither turn the camera
  // nor turn the click into a drag.
  if (left_pressed_ && !(event->buttons() & Qt::LeftButton)) return;
  if ((event->position().toPoint() - press_position_).manhattanLength() > 3) press_moved_ = true;
  setEventInformation(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, event);
  if (event->buttons() != Qt::NoButton) update();
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (!ready_) return;
  setEventInformation(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton:
      interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, event);
      break;
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent, event);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent, event);
      break;
    default:
      break;
  }
  if (event->button() == Qt::LeftButton) left_pressed_ = false;
  if (event->button() == Qt::LeftButton && !press_moved_) {
    const int* position = interactor_->GetEventPosition();
    emit clicked(QPoint(position[0], position[1]));
  }
  update();
}

void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  if (!ready_) return;
  setEventInformation(event->position(), event->modifiers(), 1);
  if (event->button() == Qt::LeftButton) interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, event);
  update();
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* event) {
  if (!ready_) return;
  setEventInformation(event->position(), event->modifiers());
  // Touchpads send small deltas: one VTK step per notch of 120.
  wheel_accumulator_ += event->angleDelta().y();
  while (wheel_accumulator_ >= 120) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
    wheel_accumulator_ -= 120;
  }
  while (wheel_accumulator_ <= -120) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
    wheel_accumulator_ += 120;
  }
  event->accept();
  update();
}

void VtkOpenGLWidget::enterEvent(QEnterEvent* event) {
  if (ready_) interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
  QOpenGLWidget::enterEvent(event);
}

void VtkOpenGLWidget::leaveEvent(QEvent* event) {
  if (ready_) interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
  QOpenGLWidget::leaveEvent(event);
}

}  // namespace cablecell::widgets
