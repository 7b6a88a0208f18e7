// SPDX-License-Identifier: GPL-3.0-or-later
// The open cell: the model, its file, its undo history and the view state that is not saved
// (the platform pose shown). Every edit goes through a command on the undo stack; views react
// to the change signals, never to the commands themselves.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"
#include "widgets/document/element.hpp"
#include "widgets/document/job_results.hpp"

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <QVariant>

#include <memory>
#include <optional>

namespace cablecell::widgets {

class CellDocument : public QObject {
  Q_OBJECT

 public:
  explicit CellDocument(QObject* parent = nullptr);

  [[nodiscard]] const model::Cell& cell() const { return cell_; }
  [[nodiscard]] QString filePath() const { return file_path_; }
  // The file name, or "untitled" for a cell never saved.
  [[nodiscard]] QString displayName() const;
  [[nodiscard]] QUndoStack* undoStack() { return &undo_; }
  [[nodiscard]] bool isModified() const { return !undo_.isClean() || dirty_without_history_; }
  // Counts every change of the cell; results remember the revision they were computed from.
  [[nodiscard]] quint64 revision() const { return revision_; }

  // A new history for a new cell (File New / Open / Examples). `modified` marks a recovered
  // autosave that the user has not saved yet.
  void reset(model::Cell cell, const QString& file_path, bool modified = false);
  // Loads and validates; on failure the document is unchanged and `error` lists the problems.
  bool load(const QString& file_path, QString* error);
  // Atomic write (model::save_cell); marks the history clean and adopts the path.
  bool save(const QString& file_path, QString* error);

  // Edits, validated on a copy first: a value the field's limits or model::validate refuse is
  // not applied, and `error` says why. A value equal to the current one pushes nothing.
  // Commands pushed with the same non-zero `drag` id merge into one undo step.
  bool setProperty(const ElementRef& ref, const QString& key, const QVariant& value, QString* error = nullptr,
                   int drag = 0);
  // A structural edit (add or remove an element, a handle drag that moves several fields):
  // the whole cell before and after, as one undo step.
  bool replaceCell(const model::Cell& after, const QString& text, QString* error = nullptr, int drag = 0);
  // A fresh id for a drag (slider press to release).
  int beginDrag() { return ++last_drag_; }

  // The parameter values r shown: each parameter's `initial` value.
  [[nodiscard]] compute::ParameterVector parameterValues() const;
  [[nodiscard]] const compute::Pose& pose() const { return pose_; }
  void setPose(const compute::Pose& pose);

  // Job results, each kept with the revision of the cell it was computed from.
  [[nodiscard]] const JobResults& results() const { return results_; }
  template <class T>
  [[nodiscard]] bool isStale(const std::optional<KeptResult<T>>& kept) const {
    return kept && kept->revision != revision_;
  }
  void setFeasibility(compute::FeasibilityReport report, quint64 revision);
  void setBounds(compute::BoundsResult bounds, quint64 revision);
  void setTrajectoryAnalysis(std::shared_ptr<const analysis::TrajectoryAnalysis> analysis, quint64 revision);

  // Mutators for the undo commands: no validation, no history.
  void applyProperty(const ElementRef& ref, const QString& key, const QVariant& value);
  void applyCell(const model::Cell& cell);

 signals:
  // The whole cell may have changed (new cell, structural edit): rebuild.
  void cellReset();
  // One property of one element changed.
  void propertyChanged(const cablecell::widgets::ElementRef& ref, const QString& key);
  // Any change of the cell (after cellReset or propertyChanged).
  void cellChanged();
  void modifiedChanged(bool modified);
  void filePathChanged(const QString& path);
  void poseChanged();
  void resultsChanged();

 private:
  bool checkEdit(const model::Cell& before, const model::Cell& after, QString* error) const;
  void touched();

  model::Cell cell_;
  QString file_path_;
  QUndoStack undo_;
  bool dirty_without_history_ = false;
  quint64 revision_ = 0;
  int last_drag_ = 0;
  compute::Pose pose_;
  JobResults results_;
};

// The pose shown when a cell opens: the centre of the performance set's position box,
// orientation at the middle of each angle range.
compute::Pose default_pose(const model::Cell& cell);

}  // namespace cablecell::widgets
