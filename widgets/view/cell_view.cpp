#include "widgets/view/cell_view.hpp"

#include "cablecell/compute/bounds.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QMouseEvent>
#include <QStackedLayout>

#include <vtkGenericOpenGLRenderWindow.h>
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
      const ElementRef ref = scene_->pick(display.x(), display.y());
      emit elementPicked(ref);
    });
  } else {
    showFallback(reason);
  }
}

CellView::~CellView() = default;

QString CellView::fallbackMessage() const { return gl_ ? QString() : fallback_->text(); }

void CellView::showFallback(const QString& reason) {
  fallback_->setText(tr("The 3D view is not available: %1.\nEverything else works; the tension chart and the "
                        "tree still follow the cell.")
                         .arg(reason));
  stack_->setCurrentWidget(fallback_);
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
  drag_pressed_ = pressed;
  return true;
}

bool CellView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != gl_ || !gl_) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      // Modifiers keep their camera meaning (Shift pans), so only a plain left press drags.
      if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) break;
      return startBridgeDrag(mouse->position());
    }
    case QEvent::MouseMove: {
      if (!drag_) break;
      auto* mouse = static_cast<QMouseEvent*>(event);
      QElapsedTimer timer;
      timer.start();
      drag_->moveTo(mouse->position());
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
  const QString key = QString::fromLatin1(kBoundsResultKey);
  const std::any* stored = document_->result(key);
  const auto* bounds = stored ? std::any_cast<compute::BoundsResult>(stored) : nullptr;
  if (bounds && bounds->status == compute::BoundsStatus::Certified) {
    scene_->setBounds(bounds->lower, bounds->upper, document_->resultIsStale(key));
  } else {
    scene_->clearBounds();
  }
  refresh();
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

std::optional<QPointF> CellView::widgetPosition(const model::Vec3& world) const {
  if (!gl_) return std::nullopt;
  const auto display = scene_->project(world);
  if (!display) return std::nullopt;
  const double ratio = gl_->devicePixelRatioF();
  const double height = gl_->height() * ratio;
  return QPointF((*display)[0] / ratio, (height - 1 - (*display)[1]) / ratio);
}

}  // namespace cablecell::widgets
