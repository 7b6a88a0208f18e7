// SPDX-License-Identifier: GPL-3.0-or-later
// The tree and the property editor edit the model; refused values are not applied.
#include "qt_test_app.hpp"

#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/properties/property_editor.hpp"
#include "widgets/tree/cell_tree.hpp"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTest>

namespace cablecell::widgets {
namespace {

QLineEdit* line_edit(PropertyEditor& editor, const QString& key) {
  return qobject_cast<QLineEdit*>(editor.editorFor(key));
}

void type_into(QLineEdit* line, const QString& text) {
  line->selectAll();
  QTest::keyClicks(line, text);
  QTest::keyClick(line, Qt::Key_Return);
}

TEST(PropertyEditor, TypedValueEditsTheModelAndUndoes) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  PropertyEditor editor;
  editor.setDocument(&doc);
  editor.setElement({ElementKind::Platform, {}});
  editor.show();
  QLineEdit* mass = line_edit(editor, "mass");
  ASSERT_NE(mass, nullptr);
  EXPECT_EQ(mass->text(), "2000");
  type_into(mass, "2300");
  EXPECT_DOUBLE_EQ(doc.cell().platform.mass, 2300.0);
  EXPECT_EQ(doc.undoStack()->count(), 1);
  doc.undoStack()->undo();
  EXPECT_DOUBLE_EQ(doc.cell().platform.mass, 2000.0);
  EXPECT_EQ(mass->text(), "2000");  // the field follows the model
}

TEST(PropertyEditor, AnglesAreTypedInDegrees) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  PropertyEditor editor;
  editor.setDocument(&doc);
  editor.setElement({ElementKind::Performance, {}});
  editor.show();
  QLineEdit* theta = line_edit(editor, "theta_z.max");
  ASSERT_NE(theta, nullptr);
  EXPECT_EQ(theta->text(), "70");
  type_into(theta, "65");
  EXPECT_NEAR(doc.cell().performance.theta_z.max, 65.0 * 3.14159265358979 / 180.0, 1e-12);
}

TEST(PropertyEditor, RefusedValueIsNotAppliedAndSaysWhy) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  PropertyEditor editor;
  editor.setDocument(&doc);
  editor.setElement({ElementKind::Platform, {}});
  editor.show();
  QSignalSpy refused(&editor, &PropertyEditor::editRefused);
  QLineEdit* mass = line_edit(editor, "mass");
  ASSERT_NE(mass, nullptr);
  type_into(mass, "-5");
  EXPECT_DOUBLE_EQ(doc.cell().platform.mass, 2000.0);
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_EQ(mass->text(), "2000");  // back to the value in force
  ASSERT_EQ(refused.count(), 1);
  EXPECT_TRUE(refused.at(0).at(0).toString().contains("must be > 0"));
  auto* error = editor.findChild<QLabel*>("propertyError");
  ASSERT_NE(error, nullptr);
  EXPECT_TRUE(error->text().contains("/platform/mass")) << error->text().toStdString();

  // Refused by model::validate: r1 beyond its upper limit.
  editor.setElement({ElementKind::Parameter, "r1"});
  QLineEdit* r = line_edit(editor, "initial");
  ASSERT_NE(r, nullptr);
  type_into(r, "12");
  EXPECT_DOUBLE_EQ(doc.cell().parameters[0].initial, testing::paper_cell().parameters[0].initial);
  EXPECT_TRUE(editor.lastError().contains("/parameters/0/initial")) << editor.lastError().toStdString();
  type_into(r, "not a number");
  EXPECT_TRUE(editor.lastError().contains("is not a number"));
  EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(PropertyEditor, ChoiceEditsAReference) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  PropertyEditor editor;
  editor.setDocument(&doc);
  editor.setElement({ElementKind::Cable, "cable-1"});
  auto* anchor = qobject_cast<QComboBox*>(editor.editorFor("anchor"));
  ASSERT_NE(anchor, nullptr);
  EXPECT_EQ(anchor->currentText(), "B1");
  EXPECT_EQ(anchor->count(), 8);
  ASSERT_TRUE(editor.commit("anchor", "B5"));
  EXPECT_EQ(doc.cell().cables[0].anchor, "B5");
  EXPECT_FALSE(editor.commit("anchor", "B42"));
  EXPECT_EQ(doc.cell().cables[0].anchor, "B5");
}

TEST(CellTree, ListsTheCellAndSelects) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  CellTree tree;
  tree.setDocument(&doc);
  for (const auto& c : doc.cell().cables)
    EXPECT_NE(tree.itemFor({ElementKind::Cable, c.id}), nullptr) << c.id;
  for (const auto& b : doc.cell().bases) EXPECT_NE(tree.itemFor({ElementKind::Base, b.id}), nullptr) << b.id;
  EXPECT_NE(tree.itemFor({ElementKind::ExitPoint, "base-3-inner"}), nullptr);
  EXPECT_NE(tree.itemFor({ElementKind::Anchor, "B8"}), nullptr);
  EXPECT_NE(tree.itemFor({ElementKind::Trajectory, "paper-trajectory"}), nullptr);
  EXPECT_NE(tree.itemFor({ElementKind::Performance, {}}), nullptr);

  QSignalSpy selected(&tree, &CellTree::elementSelected);
  tree.selectElement({ElementKind::Cable, "cable-4"});
  ASSERT_EQ(selected.count(), 1);
  EXPECT_EQ(selected.at(0).at(0).value<ElementRef>(), (ElementRef{ElementKind::Cable, "cable-4"}));
  EXPECT_EQ(tree.selectedElement(), (ElementRef{ElementKind::Cable, "cable-4"}));

  // A rename shows in the tree; a structural edit rebuilds it and keeps the selection.
  ASSERT_TRUE(doc.setProperty({ElementKind::Crane, "crane-a"}, "name", QString("North bridge")));
  EXPECT_TRUE(tree.itemFor({ElementKind::Crane, "crane-a"})->text(0).startsWith("North bridge"));
  model::Cell cell = doc.cell();
  cell.building.obstacles.push_back({"pillar", "Pillar", model::BoxShape{}});
  ASSERT_TRUE(doc.replaceCell(cell, "add"));
  EXPECT_NE(tree.itemFor({ElementKind::Obstacle, "pillar"}), nullptr);
  EXPECT_EQ(tree.selectedElement(), (ElementRef{ElementKind::Cable, "cable-4"}));
}

}  // namespace
}  // namespace cablecell::widgets
