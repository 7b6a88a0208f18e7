// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/document/cell_document.hpp"

#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/validation.hpp"
#include "widgets/commands/change_property_command.hpp"
#include "widgets/commands/replace_cell_command.hpp"
#include "widgets/document/properties.hpp"

#include <QFileInfo>

#include <set>

namespace cablecell::widgets {

namespace {

std::filesystem::path base_dir_of(const QString& file_path) {
  if (file_path.isEmpty()) return {};
  return std::filesystem::path(QFileInfo(file_path).absolutePath().toStdString());
}

QString join_problems(const model::Problems& problems, std::size_t limit = 12) {
  QStringList lines;
  for (std::size_t i = 0; i < problems.size() && i < limit; ++i) {
    lines << QString::fromStdString(problems[i].to_string());
  }
  if (problems.size() > limit) lines << QString("... and %1 more").arg(problems.size() - limit);
  return lines.join('\n');
}

double middle(const model::Range& r) { return 0.5 * (r.min + r.max); }

}  // namespace

compute::Pose default_pose(const model::Cell& cell) {
  const auto& p = cell.performance;
  compute::Pose pose;
  pose.position = compute::Vec3(middle(p.x), middle(p.y), middle(p.z));
  pose.angles = compute::Vec3(middle(p.theta_x), middle(p.theta_y), middle(p.theta_z));
  return pose;
}

CellDocument::CellDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool) { emit modifiedChanged(isModified()); });
}

QString CellDocument::displayName() const {
  return file_path_.isEmpty() ? tr("untitled") : QFileInfo(file_path_).fileName();
}

void CellDocument::reset(model::Cell cell, const QString& file_path, bool modified) {
  const bool was_modified = isModified();
  cell_ = std::move(cell);
  undo_.clear();
  undo_.setClean();
  dirty_without_history_ = modified;
  pose_ = default_pose(cell_);
  results_ = {};
  if (file_path_ != file_path) {
    file_path_ = file_path;
    emit filePathChanged(file_path_);
  }
  touched();
  emit cellReset();
  emit cellChanged();
  emit poseChanged();
  emit resultsChanged();
  if (was_modified != isModified()) emit modifiedChanged(isModified());
}

bool CellDocument::load(const QString& file_path, QString* error) {
  model::Loaded<model::Cell> loaded = model::load_cell(std::filesystem::path(file_path.toStdString()));
  if (!loaded.ok()) {
    if (error) {
      *error = loaded.problems.empty() ? tr("%1: could not be read").arg(file_path)
                                       : tr("%1:\n%2").arg(file_path, join_problems(loaded.problems));
    }
    return false;
  }
  reset(std::move(*loaded.value), QFileInfo(file_path).absoluteFilePath());
  return true;
}

bool CellDocument::save(const QString& file_path, QString* error) {
  std::string message;
  if (!model::save_cell(cell_, std::filesystem::path(file_path.toStdString()), &message)) {
    if (error) *error = QString::fromStdString(message);
    return false;
  }
  const QString absolute = QFileInfo(file_path).absoluteFilePath();
  if (absolute != file_path_) {
    file_path_ = absolute;
    emit filePathChanged(file_path_);
  }
  const bool was_modified = isModified();
  dirty_without_history_ = false;
  undo_.setClean();
  if (was_modified != isModified()) emit modifiedChanged(isModified());
  return true;
}

bool CellDocument::checkEdit(const model::Cell& before, const model::Cell& after, QString* error) const {
  // Only problems the edit introduces refuse it, so a cell with an old problem stays editable.
  const auto base_dir = base_dir_of(file_path_);
  std::set<std::string> old_problems;
  for (const auto& p : model::validate(before, base_dir)) old_problems.insert(p.to_string());
  model::Problems introduced;
  for (const auto& p : model::validate(after, base_dir)) {
    if (!old_problems.contains(p.to_string())) introduced.push_back(p);
  }
  if (introduced.empty()) return true;
  if (error) *error = join_problems(introduced);
  return false;
}

bool CellDocument::setProperty(const ElementRef& ref, const QString& key, const QVariant& value,
                               QString* error, int drag) {
  const std::optional<QVariant> before = property_value(cell_, ref, key);
  if (!before) {
    if (error) *error = tr("%1 has no property \"%2\"").arg(describe(ref), key);
    return false;
  }
  model::Cell edited = cell_;
  if (!set_property_value(edited, ref, key, value, error)) return false;
  const QVariant after = *property_value(edited, ref, key);
  if (after == *before && drag == 0) return true;
  if (!checkEdit(cell_, edited, error)) return false;
  const auto info = property_info(cell_, ref, key);
  const QString text = tr("Set %1 of %2").arg(info ? info->label : key, describe(ref));
  undo_.push(new ChangePropertyCommand(this, ref, key, *before, after, drag, text));
  return true;
}

bool CellDocument::replaceCell(const model::Cell& after, const QString& text, QString* error, int drag) {
  if (after == cell_ && drag == 0) return true;
  if (!checkEdit(cell_, after, error)) return false;
  undo_.push(new ReplaceCellCommand(this, cell_, after, drag, text));
  return true;
}

void CellDocument::applyProperty(const ElementRef& ref, const QString& key, const QVariant& value) {
  QString error;
  if (!set_property_value(cell_, ref, key, value, &error)) {
    // Commands only carry values that passed the same check when they were made.
    qWarning("cablecell: undo/redo could not apply %s", qPrintable(error));
    return;
  }
  touched();
  emit propertyChanged(ref, key);
  emit cellChanged();
}

void CellDocument::applyCell(const model::Cell& cell) {
  cell_ = cell;
  touched();
  emit cellReset();
  emit cellChanged();
}

void CellDocument::touched() {
  ++revision_;
  emit resultsChanged();
}

compute::ParameterVector CellDocument::parameterValues() const {
  compute::ParameterVector r(static_cast<Eigen::Index>(cell_.parameters.size()));
  for (std::size_t k = 0; k < cell_.parameters.size(); ++k)
    r[static_cast<Eigen::Index>(k)] = cell_.parameters[k].initial;
  return r;
}

void CellDocument::setPose(const compute::Pose& pose) {
  if (pose.position == pose_.position && pose.angles == pose_.angles) return;
  pose_ = pose;
  emit poseChanged();
}

void CellDocument::setFeasibility(compute::FeasibilityReport report, quint64 revision) {
  results_.feasibility = KeptResult<compute::FeasibilityReport>{std::move(report), revision};
  emit resultsChanged();
}

void CellDocument::setBounds(compute::BoundsResult bounds, quint64 revision) {
  results_.bounds = KeptResult<compute::BoundsResult>{std::move(bounds), revision};
  emit resultsChanged();
}

void CellDocument::setTrajectoryAnalysis(std::shared_ptr<const analysis::TrajectoryAnalysis> analysis,
                                         quint64 revision) {
  results_.trajectory =
      KeptResult<std::shared_ptr<const analysis::TrajectoryAnalysis>>{std::move(analysis), revision};
  emit resultsChanged();
}

}  // namespace cablecell::widgets
