// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/tree/cell_tree.hpp"

#include "widgets/document/cell_document.hpp"
#include "widgets/document/properties.hpp"

#include <QHeaderView>
#include <QSignalBlocker>

namespace cablecell::widgets {

CellTree::CellTree(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("cellTree"));
  setHeaderHidden(true);
  setColumnCount(1);
  setSelectionMode(QAbstractItemView::SingleSelection);
  connect(this, &QTreeWidget::itemSelectionChanged, this, [this] {
    if (!rebuilding_) emit elementSelected(selectedElement());
  });
}

void CellTree::setDocument(CellDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (!document_) return;
  connect(document_, &CellDocument::cellReset, this, &CellTree::rebuild);
  connect(document_, &CellDocument::propertyChanged, this, [this](const ElementRef& ref, const QString& key) {
    if (key == QLatin1String("name") || ref.kind == ElementKind::Cable) relabel(ref);
  });
  rebuild();
}

QTreeWidgetItem* CellTree::addItem(QTreeWidgetItem* parent, const ElementRef& ref, const QString& label) {
  auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
  item->setText(0, label);
  item->setData(0, kRefRole, QVariant::fromValue(ref));
  if (!ref.valid()) {
    item->setFlags(item->flags() & ~Qt::ItemIsSelectable);
    QFont font = item->font(0);
    font.setBold(true);
    item->setFont(0, font);
  }
  return item;
}

void CellTree::rebuild() {
  if (!document_) return;
  const ElementRef keep = selectedElement();
  rebuilding_ = true;
  clear();
  const model::Cell& cell = document_->cell();
  auto label = [&cell](const ElementRef& ref) { return element_label(cell, ref); };

  QTreeWidgetItem* root = addItem(nullptr, {ElementKind::Cell, {}}, label({ElementKind::Cell, {}}));
  QTreeWidgetItem* building = addItem(root, {ElementKind::Building, {}}, tr("Building"));
  QTreeWidgetItem* obstacles = addItem(building, {}, tr("Obstacles"));
  for (const auto& o : cell.building.obstacles) {
    addItem(obstacles, {ElementKind::Obstacle, o.id}, label({ElementKind::Obstacle, o.id}));
  }
  QTreeWidgetItem* cranes = addItem(root, {}, tr("Cranes and bases"));
  for (const auto& crane : cell.cranes) {
    QTreeWidgetItem* crane_item =
        addItem(cranes, {ElementKind::Crane, crane.id}, label({ElementKind::Crane, crane.id}));
    for (const auto& base : cell.bases) {
      if (base.crane != crane.id) continue;
      QTreeWidgetItem* base_item =
          addItem(crane_item, {ElementKind::Base, base.id}, label({ElementKind::Base, base.id}));
      for (const auto& e : base.exit_points) {
        addItem(base_item, {ElementKind::ExitPoint, e.id},
                tr("Exit point %1").arg(QString::fromStdString(e.id)));
      }
    }
  }
  QTreeWidgetItem* parameters = addItem(root, {}, tr("Reconfiguration parameters"));
  for (const auto& p : cell.parameters) {
    addItem(parameters, {ElementKind::Parameter, p.id}, label({ElementKind::Parameter, p.id}));
  }
  QTreeWidgetItem* platform = addItem(root, {ElementKind::Platform, {}}, label({ElementKind::Platform, {}}));
  for (const auto& a : cell.platform.anchors) {
    addItem(platform, {ElementKind::Anchor, a.id}, tr("Anchor %1").arg(QString::fromStdString(a.id)));
  }
  QTreeWidgetItem* types = addItem(root, {}, tr("Cable types"));
  for (const auto& t : cell.cable_types) {
    addItem(types, {ElementKind::CableType, t.id}, label({ElementKind::CableType, t.id}));
  }
  QTreeWidgetItem* cables = addItem(root, {}, tr("Cables"));
  for (const auto& c : cell.cables)
    addItem(cables, {ElementKind::Cable, c.id}, label({ElementKind::Cable, c.id}));
  addItem(root, {ElementKind::Performance, {}},
          tr("Performance set (%1 cases)").arg(cell.performance_case_count()));
  QTreeWidgetItem* trajectories = addItem(root, {}, tr("Trajectories"));
  for (const auto& t : cell.trajectories) {
    addItem(trajectories, {ElementKind::Trajectory, t.id}, label({ElementKind::Trajectory, t.id}));
  }
  addItem(root, {ElementKind::Analysis, {}}, tr("Analysis settings"));
  expandToDepth(1);
  rebuilding_ = false;
  if (keep.valid() && itemFor(keep)) {
    selectElement(keep);
  } else if (keep.valid()) {
    emit elementSelected({});
  }
}

void CellTree::relabel(const ElementRef& ref) {
  if (!document_) return;
  if (QTreeWidgetItem* item = itemFor(ref)) {
    const QString text = element_label(document_->cell(), ref);
    if (!text.isEmpty()) item->setText(0, text);
  }
}

ElementRef CellTree::selectedElement() const {
  const auto items = selectedItems();
  if (items.isEmpty()) return {};
  return items.front()->data(0, kRefRole).value<ElementRef>();
}

QTreeWidgetItem* CellTree::itemFor(const ElementRef& ref) const {
  for (QTreeWidgetItemIterator it(const_cast<CellTree*>(this)); *it; ++it) {
    if ((*it)->data(0, kRefRole).value<ElementRef>() == ref) return *it;
  }
  return nullptr;
}

void CellTree::selectElement(const ElementRef& ref) {
  if (selectedElement() == ref) return;
  QTreeWidgetItem* item = ref.valid() ? itemFor(ref) : nullptr;
  {
    const QSignalBlocker blocker(this);
    clearSelection();
    if (item) {
      item->setSelected(true);
      setCurrentItem(item);
      scrollToItem(item);
    }
  }
  emit elementSelected(item ? ref : ElementRef{});
}

}  // namespace cablecell::widgets
