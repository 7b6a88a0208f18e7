// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/pose/pose_panel.hpp"

#include "cablecell/model/units.hpp"
#include "widgets/document/cell_document.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace cablecell::widgets {

namespace {

QWidget* make_row(QWidget* parent, QSlider*& slider, QDoubleSpinBox*& field, const QString& suffix,
                  int decimals) {
  auto* host = new QWidget(parent);
  auto* layout = new QHBoxLayout(host);
  layout->setContentsMargins(0, 0, 0, 0);
  slider = new QSlider(Qt::Horizontal, host);
  slider->setRange(0, PosePanel::kSliderSteps);
  field = new QDoubleSpinBox(host);
  field->setDecimals(decimals);
  field->setSuffix(suffix);
  field->setKeyboardTracking(false);
  field->setMinimumWidth(90);
  layout->addWidget(slider, 1);
  layout->addWidget(field);
  return host;
}

}  // namespace

PosePanel::PosePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("posePanel"));
  auto* layout = new QVBoxLayout(this);
  auto* pose_box = new QGroupBox(tr("Platform pose (shown)"), this);
  pose_form_ = new QFormLayout(pose_box);
  static const char* const names[6] = {"x", "y", "z", "θx", "θy", "θz"};
  for (int c = 0; c < 6; ++c) {
    Row& row = pose_[c];
    QWidget* host = make_row(pose_box, row.slider, row.field,
                             c < 3 ? QStringLiteral(" m") : QStringLiteral(" °"), c < 3 ? 3 : 2);
    row.slider->setObjectName(QString("pose.%1").arg(c));
    pose_form_->addRow(QString::fromUtf8(names[c]), host);
    connect(row.slider, &QSlider::valueChanged, this, [this, c](int position) {
      if (!syncing_) setPoseCoordinate(c, fromSlider(pose_[c], position));
    });
    connect(row.field, &QDoubleSpinBox::valueChanged, this, [this, c](double value) {
      if (!syncing_) setPoseCoordinate(c, value);
    });
  }
  layout->addWidget(pose_box);
  auto* parameter_box = new QGroupBox(tr("Reconfiguration r"), this);
  parameter_form_ = new QFormLayout(parameter_box);
  layout->addWidget(parameter_box);
  layout->addStretch(1);
}

void PosePanel::setDocument(CellDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (!document_) return;
  connect(document_, &CellDocument::cellReset, this, [this] {
    rebuildParameters();
    syncFromDocument();
  });
  connect(document_, &CellDocument::propertyChanged, this, &PosePanel::syncFromDocument);
  connect(document_, &CellDocument::poseChanged, this, &PosePanel::syncFromDocument);
  rebuildParameters();
  syncFromDocument();
}

QSlider* PosePanel::poseSlider(int coordinate) const { return pose_[coordinate].slider; }
QDoubleSpinBox* PosePanel::poseField(int coordinate) const { return pose_[coordinate].field; }
QSlider* PosePanel::parameterSlider(int k) const {
  return k >= 0 && k < static_cast<int>(parameters_.size()) ? parameters_[static_cast<std::size_t>(k)].slider
                                                            : nullptr;
}
QDoubleSpinBox* PosePanel::parameterField(int k) const {
  return k >= 0 && k < static_cast<int>(parameters_.size()) ? parameters_[static_cast<std::size_t>(k)].field
                                                            : nullptr;
}

int PosePanel::toSlider(const Row& row, double value) {
  if (!(row.max > row.min)) return 0;
  const double t = std::clamp((value - row.min) / (row.max - row.min), 0.0, 1.0);
  return static_cast<int>(std::lround(t * kSliderSteps));
}

double PosePanel::fromSlider(const Row& row, int position) {
  return row.min + (row.max - row.min) * static_cast<double>(position) / kSliderSteps;
}

void PosePanel::rebuildParameters() {
  while (parameter_form_->rowCount() > 0) parameter_form_->removeRow(0);
  parameters_.clear();
  if (!document_) return;
  const auto& cell = document_->cell();
  parameters_.resize(cell.parameters.size());
  for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
    Row& row = parameters_[k];
    row.min = cell.parameters[k].lower;
    row.max = cell.parameters[k].upper;
    QWidget* host = make_row(this, row.slider, row.field, QStringLiteral(" m"), 3);
    row.slider->setObjectName(QString("parameter.%1").arg(QString::fromStdString(cell.parameters[k].id)));
    row.field->setRange(row.min, row.max);
    row.field->setSingleStep(0.05);
    parameter_form_->addRow(QString::fromStdString(cell.parameters[k].id), host);
    const int index = static_cast<int>(k);
    // One drag, one undo step: the commands of a drag share an id and merge.
    connect(row.slider, &QSlider::sliderPressed, this, [this] {
      if (document_) drag_ = document_->beginDrag();
    });
    connect(row.slider, &QSlider::sliderReleased, this, [this] { drag_ = 0; });
    connect(row.slider, &QSlider::valueChanged, this, [this, index](int position) {
      if (!syncing_)
        setParameter(index, fromSlider(parameters_[static_cast<std::size_t>(index)], position), drag_);
    });
    connect(row.field, &QDoubleSpinBox::valueChanged, this, [this, index](double value) {
      if (!syncing_) setParameter(index, value, 0);
    });
  }
}

void PosePanel::syncFromDocument() {
  if (!document_) return;
  syncing_ = true;
  const auto& cell = document_->cell();
  const auto& perf = cell.performance;
  const auto& building = cell.building;
  // Positions over the building, angles over ±90° (wider than the performance set on purpose:
  // the user explores beyond it).
  const double lo[3] = {building.min_corner.x(), building.min_corner.y(), building.min_corner.z()};
  const auto hi_corner = building.max_corner();
  const double hi[3] = {hi_corner.x(), hi_corner.y(), hi_corner.z()};
  (void)perf;
  const auto& pose = document_->pose();
  for (int c = 0; c < 6; ++c) {
    Row& row = pose_[c];
    double value = 0;
    if (c < 3) {
      row.min = lo[c];
      row.max = hi[c];
      value = pose.position[c];
    } else {
      row.min = -90.0;
      row.max = 90.0;
      value = model::degrees_from_radians(pose.angles[c - 3]);
    }
    const QSignalBlocker b1(row.slider), b2(row.field);
    row.field->setRange(row.min, row.max);
    row.field->setValue(value);
    row.slider->setValue(toSlider(row, value));
  }
  const auto r = document_->parameterValues();
  for (std::size_t k = 0; k < parameters_.size() && static_cast<Eigen::Index>(k) < r.size(); ++k) {
    Row& row = parameters_[k];
    const double value = r[static_cast<Eigen::Index>(k)];
    const QSignalBlocker b1(row.slider), b2(row.field);
    row.field->setValue(value);
    if (!row.slider->isSliderDown()) row.slider->setValue(toSlider(row, value));
  }
  syncing_ = false;
}

void PosePanel::setPoseCoordinate(int coordinate, double shown_value) {
  if (!document_) return;
  compute::Pose pose = document_->pose();
  if (coordinate < 3) {
    pose.position[coordinate] = shown_value;
  } else {
    pose.angles[coordinate - 3] = model::radians_from_degrees(shown_value);
  }
  document_->setPose(pose);
}

void PosePanel::setParameter(int k, double value, int drag) {
  if (!document_) return;
  const auto& parameter = document_->cell().parameters[static_cast<std::size_t>(k)];
  document_->setProperty({ElementKind::Parameter, parameter.id}, QStringLiteral("initial"), value, nullptr,
                         drag);
}

}  // namespace cablecell::widgets
