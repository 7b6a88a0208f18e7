// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view/cell_view.hpp"

#include "cablecell/compute/bounds.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QMouseEvent>
#include <QStackedLayout>

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>

namespace cablecell::widgets {

CellView::CellView(QWidget* parent) : QWidget(parent), scene_(std::make_unique<CellScene>()) {
  stack_ = new QStackedLayout(this);
  stack_->setContentsMargins(0, 0, 0, 0);
  fallback_ = new QLabel(this);
  fallback_->setObjectName(QStringLiteral("noOpenGLMessage"));
  fallback_->setAlignment(Qt::AlignCenter);
  fallback_->setWordWrap(true);
  fallback_->setMargin(24);
  stack_->addWidget(fallback_);

  QString reason;
  if (VtkOpenGLWidget::openGLAvailable(&reason)) {
    gl_ = new VtkOpenGLWidget(this);
    gl_->setObjectName(QStringLiteral("cellView3D"));
    gl_->renderWindow()->AddRenderer(scene_->renderer());
    stack_->addWidget(gl_);
    stack_->setCurrentWidget(gl_);
    gl_->installEventFilter(this);
    connect(gl_, &VtkOpenGLWidget::contextFailed, this, &CellView::showFallback);
    connect(gl_, &VtkOpenGLWidget::clicked, this, [this](QPoint display) {
      // A click on the handle (press and release without motion) keeps the selection.
      if (handle_pressed_) return;
      const ElementRef ref = scene_->pick(display.x(), display.y());
      emit elementPicked(ref);
    });
    handle_representation_ = vtkSmartPointer<vtkBoxRepresentation>::New();
    handle_representation_->SetPlaceFactor(1.0);
    handle_representation_->GetOutlineProperty()->SetColor(0.85, 0.1, 0.85);
    handle_representation_->GetHandleProperty()->SetColor(0.85, 0.1, 0.85);
    handle_widget_ = vtkSmartPointer<vtkBoxWidget2>::New();
    handle_widget_->SetInteractor(gl_->interactor());
    handle_widget_->SetCurrentRenderer(scene_->renderer());
    handle_widget_->SetRepresentation(handle_representation_);
    // Rotation would need an angle edit the handle cannot clamp; right button keeps zooming.
    handle_widget_->RotationEnabledOff();
    handle_widget_->ScalingEnabledOff();
    for (const unsigned long event :
         {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent, vtkCommand::EndInteractionEvent})
      handle_widget_->AddObserver(event, this, &CellView::onHandleEvent);
  } else {
    showFallback(reason);
  }
}

CellView::~CellView() {
  if (handle_widget_) {
    handle_widget_->RemoveAllObservers();
    handle_widget_->EnabledOff();
  }
}

QString CellView::fallbackMessage() const { return gl_ ? QString() : fallback_->text(); }

void CellView::showFallback(const QString& reason) {
  fallback_->setText(tr("The 3D view is not available: %1.\nEverything else works; the tension chart and the "
                        "tree still follow the cell.")
                         .arg(reason));
  stack_->setCurrentWidget(fallback_);
  // The handle observes the GL widget's interactor, which goes with it.
  if (handle_widget_) {
    handle_widget_->RemoveAllObservers();
    handle_widget_->EnabledOff();
    handle_widget_->SetInteractor(nullptr);
    handle_widget_ = nullptr;
    handle_target_.reset();
    handle_drag_.reset();
  }
  if (gl_) {
    gl_->hide();
    gl_->deleteLater();
    gl_ = nullptr;
  }
}

void CellView::setDocument(CellDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (!document_) return;
  connect(document_, &CellDocument::cellReset, this, &CellView::rebuild);
  connect(document_, &CellDocument::propertyChanged, this, &CellView::onPropertyChanged);
  connect(document_, &CellDocument::poseChanged, this, &CellView::updateConfiguration);
  connect(document_, &CellDocument::resultsChanged, this, &CellView::updateBounds);
  rebuild();
}

void CellView::rebuild() {
  if (!document_) return;
  const QString path = document_->filePath();
  scene_->setCell(document_->cell(),
                  path.isEmpty() ? std::filesystem::path()
                                 : std::filesystem::path(QFileInfo(path).absolutePath().toStdString()));
  updateConfiguration();
  // A handle drag rebuilds on every move: the handle stays where the mouse has it until release.
  if (!handle_drag_) updateHandle();
}

void CellView::onPropertyChanged(const ElementRef& ref, const QString& key) {
  // r is not part of the static scene (grid, walls, meshes): a slider or a base drag moves the
  // moving parts only, which keeps a drag update well under the 50 ms target.
  if (ref.kind == ElementKind::Parameter && key == QLatin1String("initial")) {
    scene_->setParameters(document_->cell().parameters);
    updateConfiguration();
    return;
  }
  rebuild();
}

bool CellView::startBridgeDrag(const QPointF& widget_position) {
  if (!document_ || override_active_) return false;
  const ElementRef pressed = pickAt(widget_position.toPoint());
  const auto target = bridge_drag_target(document_->cell(), pressed, document_->parameterValues());
  if (!target) return false;
  const auto at = widgetPosition(target->reference);
  const auto ahead = widgetPosition(target->reference + target->axis);
  if (!at || !ahead) return false;
  drag_ = BridgeDrag::start(*document_, *target, widget_position, *ahead - *at);
  if (!drag_) return false;
  // The point the press hit stays under the cursor (the mouse ray re-projected on its line).
  if (const auto& grab = scene_->lastPickPoint()) drag_->setGrabPoint(*grab);
  drag_pressed_ = pressed;
  return true;
}

bool CellView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != gl_ || !gl_) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      // Modifiers keep their camera meaning (Shift pans), so only a plain left press drags.
      // The handle takes a plain left press on one of its balls and nothing else: its own
      // bindings (Shift or Ctrl + left and the middle button translate, the right one scales)
      // would take the camera's pan and zoom over the whole box.
      handle_pressed_ = mouse->button() == Qt::LeftButton && mouse->modifiers() == Qt::NoModifier &&
                        handleUnder(mouse->position());
      if (handle_widget_) handle_widget_->SetProcessEvents(handle_pressed_ ? 1 : 0);
      if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) break;
      // The handle's faces and centre come before what lies behind them.
      if (handle_pressed_) break;
      return startBridgeDrag(mouse->position());
    }
    case QEvent::MouseMove: {
      if (!drag_) break;
      auto* mouse = static_cast<QMouseEvent*>(event);
      QElapsedTimer timer;
      timer.start();
      const auto ray = viewRay(mouse->position());
      if (drag_->grabPoint() && ray) {
        drag_->moveTo(*ray);
      } else {
        drag_->moveTo(mouse->position());
      }
      last_drag_update_ms_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (!drag_ || mouse->button() != Qt::LeftButton) break;
      const bool moved = drag_->moved();
      drag_.reset();
      // A press and release without motion is still a click that selects what it hit.
      if (!moved) emit elementPicked(drag_pressed_);
      return true;
    }
    case QEvent::MouseButtonDblClick:
      if (drag_) return true;
      break;
    default:
      break;
  }
  return QWidget::eventFilter(watched, event);
}

void CellView::updateBounds() {
  if (!document_) return;
  const auto& bounds = document_->results().bounds;
  if (bounds && bounds->value.status == compute::BoundsStatus::Certified) {
    scene_->setBounds(bounds->value.lower, bounds->value.upper, document_->isStale(bounds));
  } else {
    scene_->clearBounds();
  }
  // r_opt is known once a trajectory analysis reached the offline optimum.
  const auto analysis = stored_trajectory_analysis(*document_);
  if (analysis && analysis->study.offline.ok &&
      analysis->study.offline.r_opt.size() ==
          static_cast<Eigen::Index>(document_->cell().parameters.size())) {
    scene_->setOptimum(analysis->study.offline.r_opt, document_->isStale(document_->results().trajectory));
  } else {
    scene_->clearOptimum();
  }
  refresh();
}

bool CellView::handleShown() const { return handle_widget_ && handle_widget_->GetEnabled() != 0; }

bool CellView::handleUnder(const QPointF& widget_position) const {
  if (!handleShown() || !gl_) return false;
  const double ratio = gl_->devicePixelRatioF();
  const int height = static_cast<int>(std::lround(gl_->height() * ratio));
  const int x = static_cast<int>(std::lround(widget_position.x() * ratio));
  const int y = height - 1 - static_cast<int>(std::lround(widget_position.y() * ratio));
  // Only the balls the widget acts on: a face of the box (rotation, off) and the balls of a
  // disabled motion leave the press to the camera, the bridge drag and picking.
  const int state = handle_representation_->ComputeInteractionState(x, y);
  if (state >= vtkBoxRepresentation::MoveF0 && state <= vtkBoxRepresentation::MoveF5)
    return handle_target_ && handle_target_->resizable;
  return state == vtkBoxRepresentation::Translating && handle_target_ && handle_target_->movable;
}

void CellView::updateHandle() {
  if (!handle_widget_ || !document_) return;
  const ElementRef& selected = scene_->selection();
  handle_target_ = handle_target(document_->cell(), selected, scene_->elementBounds(selected));
  if (!handle_target_) {
    if (handle_widget_->GetEnabled()) handle_widget_->EnabledOff();
    return;
  }
  place_representation(*handle_representation_, handle_target_->box);
  handle_widget_->SetTranslationEnabled(handle_target_->movable ? 1 : 0);
  handle_widget_->SetMoveFacesEnabled(handle_target_->resizable ? 1 : 0);
  if (!handle_widget_->GetEnabled()) handle_widget_->EnabledOn();
  refresh();
}

void CellView::onHandleEvent(vtkObject*, unsigned long event, void*) {
  if (!document_ || !handle_target_) return;
  switch (event) {
    case vtkCommand::StartInteractionEvent:
      handle_drag_ = HandleDrag::start(*document_, *handle_target_);
      handle_refusal_.clear();
      break;
    case vtkCommand::InteractionEvent: {
      if (!handle_drag_) return;
      QElapsedTimer timer;
      timer.start();
      const HandleBox wanted =
          box_from_corners(representation_corners(*handle_representation_), handle_target_->box.axes);
      QString error;
      // Once per drag: the reason quotes the value, which changes with every refused move.
      if (!handle_drag_->moveTo(wanted, &error) && handle_refusal_.isEmpty()) {
        handle_refusal_ = error;
        emit editRefused(error, handle_target_->element);
      }
      last_handle_update_ms_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
      break;
    }
    case vtkCommand::EndInteractionEvent: {
      if (!handle_drag_) return;
      const QString note = handle_drag_->clampNote();
      handle_drag_.reset();
      if (!note.isEmpty()) emit statusMessage(tr("Handle: %1").arg(note));
      // The handle snaps to what the cell holds now (clamped, or the last accepted value).
      updateHandle();
      break;
    }
    default:
      break;
  }
}

void CellView::updateConfiguration() {
  if (!document_) return;
  QElapsedTimer timer;
  timer.start();
  if (override_active_) {
    shown_r_ = override_.r;
    shown_pose_ = override_.pose;
    evaluation_ = override_.evaluation;
  } else {
    shown_r_ = document_->parameterValues();
    shown_pose_ = document_->pose();
    evaluation_ = evaluate_pose(document_->cell(), shown_r_, shown_pose_);
  }
  scene_->setConfiguration(shown_r_, shown_pose_, evaluation_);
  last_update_ms_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  emit evaluationChanged(evaluation_);
  refresh();
}

void CellView::setDisplayOverride(const DisplayOverride& state) {
  // Playback takes the view: a drag in progress ends where it is (its steps stay one undo step).
  drag_.reset();
  override_ = state;
  override_active_ = true;
  updateConfiguration();
}

void CellView::clearDisplayOverride() {
  if (!override_active_) return;
  override_active_ = false;
  updateConfiguration();
}

void CellView::refresh() {
  if (gl_) gl_->update();
}

void CellView::setSelection(const ElementRef& ref) {
  if (scene_->selection() == ref) return;
  scene_->setSelection(ref);
  if (!handle_drag_) updateHandle();
  refresh();
}

void CellView::setCameraView(CameraView view) {
  scene_->setCameraView(view);
  refresh();
}

void CellView::fitAll() {
  scene_->fitAll();
  refresh();
}

QImage CellView::grabImage() {
  if (!gl_ || !gl_->isVisible()) return {};
  return gl_->grabFramebuffer();
}

ElementRef CellView::pickAt(const QPoint& widget_position) {
  if (!gl_) return {};
  const double ratio = gl_->devicePixelRatioF();
  const int height = static_cast<int>(std::lround(gl_->height() * ratio));
  const int x = static_cast<int>(std::lround(widget_position.x() * ratio));
  const int y = height - 1 - static_cast<int>(std::lround(widget_position.y() * ratio));
  return scene_->pick(x, y);
}

std::optional<ViewRay> CellView::viewRay(const QPointF& widget_position) const {
  if (!gl_) return std::nullopt;
  const double ratio = gl_->devicePixelRatioF();
  const double height = gl_->height() * ratio;
  const auto ray = scene_->viewRay(widget_position.x() * ratio, height - 1 - widget_position.y() * ratio);
  if (!ray) return std::nullopt;
  return ViewRay{(*ray)[0], (*ray)[1]};
}

std::optional<QPointF> CellView::widgetPosition(const model::Vec3& world) const {
  if (!gl_) return std::nullopt;
  const auto display = scene_->project(world);
  if (!display) return std::nullopt;
  const double ratio = gl_->devicePixelRatioF();
  const double height = gl_->height() * ratio;
  return QPointF((*display)[0] / ratio, (height - 1 - (*display)[1]) / ratio);
}

}  // namespace cablecell::widgets
