// SPDX-License-Identifier: GPL-3.0-or-later
// The 3D view of the document: the VTK bridge when OpenGL works, a message in its place
// otherwise (no context, e.g. QT_QPA_PLATFORM=offscreen), with everything else unaffected.
#pragma once

#include "widgets/document/element.hpp"
#include "widgets/document/pose_evaluation.hpp"
#include "widgets/view/bridge_drag.hpp"
#include "widgets/view/scene.hpp"
#include "widgets/view/shape_handle.hpp"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkSmartPointer.h>

#include <QImage>
#include <QPointer>
#include <QWidget>

#include <memory>
#include <optional>

class QLabel;
class QStackedLayout;

namespace cablecell::widgets {

class CellDocument;
class VtkOpenGLWidget;

// A configuration the view shows in place of the document's r, pose and tensions (trajectory
// playback). View state only: the cell and its undo history are untouched.
struct DisplayOverride {
  compute::ParameterVector r;
  compute::Pose pose;
  PoseEvaluation evaluation;
};

class CellView : public QWidget {
  Q_OBJECT

 public:
  explicit CellView(QWidget* parent = nullptr);
  ~CellView() override;

  void setDocument(CellDocument* document);
  [[nodiscard]] bool hasOpenGL() const { return gl_ != nullptr; }
  [[nodiscard]] QString fallbackMessage() const;
  [[nodiscard]] CellScene& scene() { return *scene_; }
  [[nodiscard]] VtkOpenGLWidget* glWidget() const { return gl_; }
  // Tensions at the shown pose (recomputed on every change of cell or pose).
  [[nodiscard]] const PoseEvaluation& evaluation() const { return evaluation_; }
  // Milliseconds of the last tension update + scene update (not the GL draw).
  [[nodiscard]] double lastUpdateMilliseconds() const { return last_update_ms_; }
  // Milliseconds of the last base or crane drag update: the document edit, the tensions and the
  // scene update it triggers (not the GL draw).
  [[nodiscard]] double lastDragUpdateMilliseconds() const { return last_drag_update_ms_; }
  // The base or crane drag in progress (press on a driven base, exit point or crane to release).
  [[nodiscard]] const std::optional<BridgeDrag>& bridgeDrag() const { return drag_; }

  // The box handle of the selected building, performance set or obstacle (vtkBoxWidget2 on the
  // GL widget's interactor); nothing shown for other selections or without OpenGL.
  [[nodiscard]] const std::optional<HandleTarget>& handleTarget() const { return handle_target_; }
  [[nodiscard]] bool handleShown() const;
  [[nodiscard]] vtkBoxRepresentation* handleRepresentation() const { return handle_representation_; }
  // The handle drag in progress (between the widget's start and end of interaction).
  [[nodiscard]] const std::optional<HandleDrag>& handleDrag() const { return handle_drag_; }
  // Milliseconds of the last handle move: the document edit and the scene rebuild it triggers.
  [[nodiscard]] double lastHandleUpdateMilliseconds() const { return last_handle_update_ms_; }

  // Renders now and returns the picture (null without OpenGL).
  QImage grabImage();
  // Picks at a widget position (logical pixels, origin top left).
  ElementRef pickAt(const QPoint& widget_position);
  // World point to widget position (logical pixels), for tests.
  std::optional<QPointF> widgetPosition(const model::Vec3& world) const;
  // The line of sight under a widget position (logical pixels); nothing without OpenGL.
  std::optional<ViewRay> viewRay(const QPointF& widget_position) const;

  // Shows `state` until clearDisplayOverride(); edits of the cell keep it until then.
  void setDisplayOverride(const DisplayOverride& state);
  void clearDisplayOverride();
  [[nodiscard]] bool hasDisplayOverride() const { return override_active_; }
  // The r and pose drawn now: the override's while one is set, else the document's.
  [[nodiscard]] const compute::ParameterVector& shownParameters() const { return shown_r_; }
  [[nodiscard]] const compute::Pose& shownPose() const { return shown_pose_; }

 public slots:
  void setSelection(const cablecell::widgets::ElementRef& ref);
  void setCameraView(cablecell::widgets::CameraView view);
  void fitAll();
  void refresh();

 signals:
  void elementPicked(const cablecell::widgets::ElementRef& ref);
  void evaluationChanged(const cablecell::widgets::PoseEvaluation& evaluation);
  // A handle drag the document refused (`reason` from model::validate, with the JSON pointer).
  void editRefused(const QString& reason, const cablecell::widgets::ElementRef& ref);
  // What a clamp of a handle drag held, once per drag.
  void statusMessage(const QString& message);

 protected:
  // Left presses on a driven base or crane start a drag instead of rotating the camera.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool startBridgeDrag(const QPointF& widget_position);
  // Whether a press at the widget position would take the handle (a face or the centre).
  bool handleUnder(const QPointF& widget_position) const;
  void updateHandle();
  void onHandleEvent(vtkObject* caller, unsigned long event, void* call_data);
  void onPropertyChanged(const ElementRef& ref, const QString& key);
  void showFallback(const QString& reason);
  void rebuild();
  void updateConfiguration();
  void updateBounds();

  CellDocument* document_ = nullptr;  // outlives this widget (the window owns both)
  std::unique_ptr<CellScene> scene_;
  QStackedLayout* stack_ = nullptr;
  VtkOpenGLWidget* gl_ = nullptr;
  QLabel* fallback_ = nullptr;
  PoseEvaluation evaluation_;
  double last_update_ms_ = 0;
  double last_drag_update_ms_ = 0;
  std::optional<BridgeDrag> drag_;
  ElementRef drag_pressed_;  // what the drag's press hit, selected on release without motion
  vtkSmartPointer<vtkBoxWidget2> handle_widget_;
  vtkSmartPointer<vtkBoxRepresentation> handle_representation_;
  std::optional<HandleTarget> handle_target_;
  std::optional<HandleDrag> handle_drag_;
  QString handle_refusal_;       // the first refusal of this drag, the only one logged
  bool handle_pressed_ = false;  // the left press went to the handle: its click selects nothing
  double last_handle_update_ms_ = 0;
  bool override_active_ = false;
  DisplayOverride override_;
  compute::ParameterVector shown_r_;
  compute::Pose shown_pose_;
};

}  // namespace cablecell::widgets
