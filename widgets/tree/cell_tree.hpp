// SPDX-License-Identifier: GPL-3.0-or-later
// The cell as a tree: building and obstacles, cranes with their bases and exit points,
// parameters, platform and anchors, cable types, cables, performance set, trajectories.
#pragma once

#include "widgets/document/element.hpp"

#include <QPointer>
#include <QTreeWidget>

namespace cablecell::widgets {

class CellDocument;

class CellTree : public QTreeWidget {
  Q_OBJECT

 public:
  static constexpr int kRefRole = Qt::UserRole + 1;

  explicit CellTree(QWidget* parent = nullptr);
  void setDocument(CellDocument* document);
  [[nodiscard]] ElementRef selectedElement() const;
  [[nodiscard]] QTreeWidgetItem* itemFor(const ElementRef& ref) const;

 public slots:
  void selectElement(const cablecell::widgets::ElementRef& ref);

 signals:
  void elementSelected(const cablecell::widgets::ElementRef& ref);

 private:
  void rebuild();
  void relabel(const ElementRef& ref);
  QTreeWidgetItem* addItem(QTreeWidgetItem* parent, const ElementRef& ref, const QString& label);

  CellDocument* document_ = nullptr;  // outlives this widget (the window owns both)
  bool rebuilding_ = false;
};

}  // namespace cablecell::widgets
