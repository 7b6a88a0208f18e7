// SPDX-License-Identifier: GPL-3.0-or-later
// One row per job: name, progress bar with its stage, state (stale when the cell changed after
// it) and a cancel button while it runs.
#pragma once

#include <QPointer>
#include <QTreeWidget>

#include <map>

class QProgressBar;
class QPushButton;

namespace cablecell::widgets {

class JobRunner;

class JobsPanel : public QTreeWidget {
  Q_OBJECT

 public:
  explicit JobsPanel(QWidget* parent = nullptr);
  void setRunner(JobRunner* runner);
  [[nodiscard]] QProgressBar* progressBar(int id) const;
  [[nodiscard]] QPushButton* cancelButton(int id) const;
  [[nodiscard]] QString stateText(int id) const;

 private:
  void addJob(int id);
  void updateJob(int id);
  void updateStale();

  JobRunner* runner_ = nullptr;  // outlives this panel
  struct Row {
    QTreeWidgetItem* item = nullptr;
    QProgressBar* bar = nullptr;
    QPushButton* cancel = nullptr;
  };
  std::map<int, Row> rows_;
};

}  // namespace cablecell::widgets
