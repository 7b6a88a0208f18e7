// SPDX-License-Identifier: GPL-3.0-or-later
// The results of the trajectory analysis as a table: bounds r_min, r_max, the offline optimum
// r_opt and the trajectory's own optimum per parameter, the energies at r_min, at r_opt, at the
// trajectory's own optimum and with online reconfiguration, the saving rates and the time of each
// step (the paper's numbers beside ours for the paper cell), marked stale once the cell changed
// after it. The trajectory is chosen here.
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace cablecell::analysis {
struct TrajectoryAnalysis;
}  // namespace cablecell::analysis

namespace cablecell::widgets {

class CellDocument;
using analysis::TrajectoryAnalysis;

class ResultsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ResultsPanel(QWidget* parent = nullptr);
  void setDocument(CellDocument* document);

  [[nodiscard]] QComboBox* trajectoryBox() const { return trajectory_; }
  [[nodiscard]] QPushButton* analyseButton() const { return analyse_; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] QLabel* statusLabel() const { return status_; }
  // The "ours" column of the row named `quantity` (empty when there is no such row).
  [[nodiscard]] QString value(const QString& quantity) const;
  [[nodiscard]] QString selectedTrajectory() const;

 signals:
  void analyseRequested(const QString& trajectory_id);

 private:
  void updateTrajectories();
  void updateResults();
  void addRow(const QString& quantity, const QString& ours, const QString& paper = {});

  CellDocument* document_ = nullptr;  // outlives this panel (the window owns both)
  QComboBox* trajectory_ = nullptr;
  QPushButton* analyse_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace cablecell::widgets
