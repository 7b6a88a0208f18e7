// SPDX-License-Identifier: GPL-3.0-or-later
// The document: edits through commands, undo/redo, drags merged into one step, refused values,
// open/save/modified tracking, stale results.
#include "qt_test_app.hpp"

#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/examples.hpp"
#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/document/properties.hpp"

#include <QSignalSpy>
#include <QTemporaryDir>

#include <numbers>

namespace cablecell::widgets {
namespace {

const ElementRef kPlatform{ElementKind::Platform, {}};
const ElementRef kR1{ElementKind::Parameter, "r1"};
const double kR1Initial = testing::paper_cell().parameters[0].initial;

TEST(CellDocument, ExampleIsThePaperCell) {
  EXPECT_EQ(model::example_cell("paper-2014"), testing::paper_cell());
}

TEST(CellDocument, EditUndoRedoRoundTrip) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  EXPECT_FALSE(doc.isModified());
  QSignalSpy modified(&doc, &CellDocument::modifiedChanged);
  QSignalSpy changed(&doc, &CellDocument::propertyChanged);

  QString error;
  ASSERT_TRUE(doc.setProperty(kPlatform, "mass", 2500.0, &error)) << error.toStdString();
  EXPECT_DOUBLE_EQ(doc.cell().platform.mass, 2500.0);
  EXPECT_TRUE(doc.isModified());
  EXPECT_EQ(modified.count(), 1);
  EXPECT_EQ(changed.count(), 1);
  EXPECT_EQ(doc.undoStack()->count(), 1);

  doc.undoStack()->undo();
  EXPECT_DOUBLE_EQ(doc.cell().platform.mass, 2000.0);
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.cell(), testing::paper_cell());
  doc.undoStack()->redo();
  EXPECT_DOUBLE_EQ(doc.cell().platform.mass, 2500.0);
  EXPECT_TRUE(doc.isModified());
}

TEST(CellDocument, EveryKindOfPropertyRoundTrips) {
  CellDocument doc;
  const model::Cell original = testing::paper_cell();
  doc.reset(original, {});
  ASSERT_TRUE(doc.setProperty({ElementKind::Cell, {}}, "name", QString("renamed")));
  ASSERT_TRUE(doc.setProperty({ElementKind::Crane, "crane-a"}, "bridge_origin.z", 6.2));
  ASSERT_TRUE(doc.setProperty({ElementKind::Anchor, "B3"}, "position.x", 1.1));
  ASSERT_TRUE(doc.setProperty({ElementKind::Cable, "cable-2"}, "anchor", QString("B2")));
  ASSERT_TRUE(
      doc.setProperty({ElementKind::Performance, {}}, "theta_z.max", 60.0 * std::numbers::pi / 180.0));
  ASSERT_TRUE(doc.setProperty({ElementKind::Analysis, {}}, "cable_model", QString("straight")));
  ASSERT_TRUE(doc.setProperty({ElementKind::Trajectory, "paper-trajectory"}, "blend", true));
  ASSERT_TRUE(doc.setProperty({ElementKind::Performance, {}}, "x.samples", 5));
  EXPECT_EQ(doc.cell().name, "renamed");
  EXPECT_DOUBLE_EQ(doc.cell().cranes[0].bridge_origin.z(), 6.2);
  EXPECT_DOUBLE_EQ(doc.cell().platform.anchors[2].position.x(), 1.1);
  EXPECT_EQ(doc.cell().analysis.cable_model, model::CableModel::Straight);
  EXPECT_TRUE(doc.cell().trajectories[0].blend);
  EXPECT_EQ(doc.cell().performance.x.samples, 5);
  // cable-2 already used B2: setting it again pushes nothing.
  EXPECT_EQ(doc.undoStack()->count(), 7);
  const model::Cell edited = doc.cell();
  while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
  EXPECT_EQ(doc.cell(), original);
  while (doc.undoStack()->canRedo()) doc.undoStack()->redo();
  EXPECT_EQ(doc.cell(), edited);
}

TEST(CellDocument, RefusedValueIsNotApplied) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  QString error;
  EXPECT_FALSE(doc.setProperty(kPlatform, "mass", -3.0, &error));
  EXPECT_TRUE(error.contains("/platform/mass")) << error.toStdString();
  EXPECT_TRUE(error.contains("-3")) << error.toStdString();
  EXPECT_DOUBLE_EQ(doc.cell().platform.mass, 2000.0);
  // A value within the field's own limits that model::validate refuses: r1 outside [0, 8].
  error.clear();
  EXPECT_FALSE(doc.setProperty(kR1, "initial", 9.0, &error));
  EXPECT_TRUE(error.contains("/parameters/0/initial")) << error.toStdString();
  EXPECT_DOUBLE_EQ(doc.cell().parameters[0].initial, kR1Initial);
  EXPECT_FALSE(doc.setProperty(kPlatform, "mass", QString("heavy"), &error));
  EXPECT_TRUE(error.contains("not a number"));
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_FALSE(doc.isModified());
}

TEST(CellDocument, NoOpEditPushesNothing) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  EXPECT_TRUE(doc.setProperty(kPlatform, "mass", 2000.0));
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_FALSE(doc.isModified());
}

TEST(CellDocument, DragIsOneUndoStep) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  const int drag = doc.beginDrag();
  for (double r : {4.1, 4.3, 4.6, 5.0}) ASSERT_TRUE(doc.setProperty(kR1, "initial", r, nullptr, drag));
  EXPECT_EQ(doc.undoStack()->count(), 1);
  EXPECT_DOUBLE_EQ(doc.cell().parameters[0].initial, 5.0);
  doc.undoStack()->undo();
  EXPECT_DOUBLE_EQ(doc.cell().parameters[0].initial, kR1Initial);
  doc.undoStack()->redo();
  EXPECT_DOUBLE_EQ(doc.cell().parameters[0].initial, 5.0);

  // A second drag is a second step; a drag that returns to where it started is no step.
  const int second = doc.beginDrag();
  ASSERT_TRUE(doc.setProperty(kR1, "initial", 6.0, nullptr, second));
  EXPECT_EQ(doc.undoStack()->count(), 2);
  const int third = doc.beginDrag();
  ASSERT_TRUE(doc.setProperty(kR1, "initial", 6.5, nullptr, third));
  ASSERT_TRUE(doc.setProperty(kR1, "initial", 6.0, nullptr, third));
  EXPECT_EQ(doc.undoStack()->count(), 2);
  EXPECT_DOUBLE_EQ(doc.cell().parameters[0].initial, 6.0);
}

// The paper cell with a 1 x 1 x 2 m pillar at (8, 4, 1).
model::Cell with_pillar(const model::Cell& cell) {
  model::Cell c = cell;
  c.building.obstacles.push_back(
      {"pillar", "Pillar", model::BoxShape{model::Vec3(8, 4, 1), model::Vec3(1, 1, 2), model::Vec3::Zero()}});
  return c;
}

TEST(CellDocument, StructuralEditUndoes) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  QSignalSpy reset(&doc, &CellDocument::cellReset);
  ASSERT_TRUE(doc.replaceCell(with_pillar(doc.cell()), "Add pillar"));
  EXPECT_EQ(doc.cell().building.obstacles.size(), 1u);
  EXPECT_EQ(reset.count(), 1);
  ASSERT_TRUE(doc.setProperty({ElementKind::Obstacle, "pillar"}, "size.z", 3.0));
  EXPECT_DOUBLE_EQ(std::get<model::BoxShape>(doc.cell().building.obstacles[0].shape).size.z(), 3.0);
  doc.undoStack()->undo();
  doc.undoStack()->undo();
  EXPECT_TRUE(doc.cell().building.obstacles.empty());
  EXPECT_FALSE(doc.isModified());
}

// model::validate keeps the workspace and the obstacles in the building, so an edit that takes
// them out is refused with the field named, and the cell keeps its old value.
TEST(CellDocument, EditThatLeavesTheBuildingIsRefused) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  ASSERT_TRUE(doc.replaceCell(with_pillar(doc.cell()), "Add pillar"));
  QString error;
  EXPECT_FALSE(doc.setProperty({ElementKind::Obstacle, "pillar"}, "center.x", 8000.0, &error));
  EXPECT_TRUE(error.contains("/building/obstacles/0/shape/center")) << error.toStdString();
  EXPECT_TRUE(error.contains("wholly outside the building")) << error.toStdString();
  EXPECT_DOUBLE_EQ(std::get<model::BoxShape>(doc.cell().building.obstacles[0].shape).center.x(), 8.0);
  // Into the wall is fine: x from 10.5 to 11.5 with the wall at 11.
  EXPECT_TRUE(doc.setProperty({ElementKind::Obstacle, "pillar"}, "center.x", 11.0, &error));
  error.clear();
  EXPECT_FALSE(doc.setProperty({ElementKind::Performance, {}}, "y.max", 7.0, &error));
  EXPECT_TRUE(error.contains("/performance/y")) << error.toStdString();
  EXPECT_TRUE(error.contains("must lie inside the building (y from -8 to 6 m)")) << error.toStdString();
  EXPECT_DOUBLE_EQ(doc.cell().performance.y.max, 3.0);
  EXPECT_EQ(doc.undoStack()->count(), 2);
}

TEST(CellDocument, OpenSaveAndModifiedTracking) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("cell.json");
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  ASSERT_TRUE(doc.setProperty(kPlatform, "mass", 2100.0));
  EXPECT_TRUE(doc.isModified());
  QString error;
  ASSERT_TRUE(doc.save(path, &error)) << error.toStdString();
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.filePath(), path);
  EXPECT_EQ(doc.displayName(), "cell.json");
  // Undo past the save point is a modification again; redo returns to the saved state.
  doc.undoStack()->undo();
  EXPECT_TRUE(doc.isModified());
  doc.undoStack()->redo();
  EXPECT_FALSE(doc.isModified());

  CellDocument other;
  ASSERT_TRUE(other.load(path, &error)) << error.toStdString();
  EXPECT_DOUBLE_EQ(other.cell().platform.mass, 2100.0);
  EXPECT_EQ(other.cell(), doc.cell());
  EXPECT_FALSE(other.isModified());

  // A file that does not parse leaves the document as it was and says why.
  QFile bad(dir.filePath("bad.json"));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("{\"format\": \"cablecell\", \"version\": 1, \"platform\": {\"mass\": -1}}");
  bad.close();
  EXPECT_FALSE(other.load(dir.filePath("bad.json"), &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_EQ(other.filePath(), path);
  EXPECT_DOUBLE_EQ(other.cell().platform.mass, 2100.0);

  // A save that cannot happen keeps the document modified.
  ASSERT_TRUE(other.setProperty(kPlatform, "mass", 2200.0));
  EXPECT_FALSE(other.save(dir.filePath("missing-folder/cell.json"), &error));
  EXPECT_TRUE(other.isModified());
}

TEST(CellDocument, ResultsGoStaleAfterAnEdit) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  EXPECT_FALSE(doc.results().bounds);
  EXPECT_FALSE(doc.isStale(doc.results().bounds));  // nothing kept: nothing stale
  QSignalSpy changed(&doc, &CellDocument::resultsChanged);
  compute::BoundsResult bounds;
  bounds.lower = compute::ParameterVector::Constant(4, 1.0);
  bounds.upper = compute::ParameterVector::Constant(4, 2.5);
  const quint64 before = doc.revision();
  doc.setBounds(bounds, before);
  EXPECT_EQ(changed.count(), 1);
  ASSERT_TRUE(doc.results().bounds);
  EXPECT_EQ(doc.results().bounds->revision, before);
  EXPECT_DOUBLE_EQ(doc.results().bounds->value.upper[3], 2.5);
  EXPECT_FALSE(doc.isStale(doc.results().bounds));
  compute::FeasibilityReport report;
  report.tension_failures = 7;
  doc.setFeasibility(report, before);
  ASSERT_TRUE(doc.results().feasibility);
  EXPECT_EQ(doc.results().feasibility->value.tension_failures, 7u);

  // An edit leaves the results in place and marks each stale.
  ASSERT_TRUE(doc.setProperty(kPlatform, "mass", 2400.0));
  EXPECT_NE(doc.revision(), before);
  EXPECT_TRUE(doc.isStale(doc.results().bounds));
  EXPECT_TRUE(doc.isStale(doc.results().feasibility));
  EXPECT_FALSE(doc.results().trajectory);
  // A result computed from the current cell is current again; a new cell drops them all.
  doc.setBounds(bounds, doc.revision());
  EXPECT_FALSE(doc.isStale(doc.results().bounds));
  doc.reset(testing::paper_cell(), {});
  EXPECT_FALSE(doc.results().bounds);
  EXPECT_FALSE(doc.results().feasibility);
}

TEST(Properties, AnglesAreStoredInRadians) {
  model::Cell cell = testing::paper_cell();
  const auto info = property_info(cell, {ElementKind::Performance, {}}, "theta_z.max");
  ASSERT_TRUE(info);
  EXPECT_TRUE(info->degrees);
  EXPECT_EQ(info->unit, QStringLiteral("°"));
  const auto value = property_value(cell, {ElementKind::Performance, {}}, "theta_z.max");
  ASSERT_TRUE(value);
  EXPECT_DOUBLE_EQ(value->toDouble(), 70.0 * std::numbers::pi / 180.0);
  QString error;
  EXPECT_FALSE(set_property_value(cell, {ElementKind::CableType, "steel-7.5"}, "diameter", 0.0, &error));
  EXPECT_TRUE(error.contains("must be > 0")) << error.toStdString();
  EXPECT_FALSE(set_property_value(cell, {ElementKind::Cable, "cable-1"}, "anchor", QString("B99"), &error));
  EXPECT_TRUE(error.contains("B99"));
  EXPECT_TRUE(element_properties(cell, {ElementKind::Cable, "cable-99"}).empty());
}

}  // namespace
}  // namespace cablecell::widgets
