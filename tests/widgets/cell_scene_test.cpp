// SPDX-License-Identifier: GPL-3.0-or-later
// What the scene draws, without OpenGL (a renderer needs no window until it renders): cables as
// their catenary curves when that model is selected, and the cables and obstacles that
// interfere at the pose shown in red with their contact points.
#include "qt_test_app.hpp"

#include "cell_analysis.hpp"
#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/document/pose_evaluation.hpp"
#include "widgets/view/scene.hpp"

namespace cablecell::widgets {
namespace {

using model::Vec3;

using testing::initial_r;

void show(CellScene& scene, const model::Cell& cell) {
  scene.setCell(cell, {});
  const auto r = initial_r(cell);
  const auto pose = default_pose(cell);
  scene.setConfiguration(r, pose, evaluate_pose(cell, r, pose));
}

bool is_red(const std::array<double, 3>& rgb) {
  return rgb[0] == kInterferenceColor[0] && rgb[1] == kInterferenceColor[1] &&
         rgb[2] == kInterferenceColor[2];
}

TEST(CellScene, CablesAreStraightTubesWithTheHeftyModel) {
  model::Cell cell = testing::paper_cell();
  cell.analysis.cable_model = model::CableModel::Hefty;
  CellScene scene;
  show(scene, cell);
  ASSERT_EQ(scene.cableCurves().size(), cell.cables.size());
  for (const auto& curve : scene.cableCurves()) EXPECT_EQ(curve.size(), 2u);
}

TEST(CellScene, CablesFollowTheirCatenaryWithTheCatenaryModel) {
  model::Cell cell = testing::paper_cell();
  cell.analysis.cable_model = model::CableModel::Catenary;
  CellScene scene;
  show(scene, cell);
  ASSERT_EQ(scene.cableCurves().size(), cell.cables.size());
  for (std::size_t i = 0; i < cell.cables.size(); ++i) {
    const auto& curve = scene.cableCurves()[i];
    ASSERT_EQ(curve.size(), static_cast<std::size_t>(kCatenaryDrawPoints)) << "cable " << i;
    const Vec3 a = curve.front(), b = curve.back();
    const Vec3 chord_middle = 0.5 * (a + b);
    const Vec3 middle = scene.cableMidpoint(i);
    // A heavy cable hangs below its chord: by centimetres at these tensions, never metres.
    const double drop = chord_middle.z() - middle.z();
    EXPECT_GT(drop, 1e-4) << "cable " << i;
    EXPECT_LT(drop, 1.0) << "cable " << i;
    // Every point lies in the chord's vertical plane.
    const Vec3 horizontal = Vec3(b.x() - a.x(), b.y() - a.y(), 0).normalized();
    const Vec3 normal = horizontal.cross(Vec3::UnitZ());
    for (const Vec3& p : curve) EXPECT_NEAR((p - a).dot(normal), 0.0, 1e-9) << "cable " << i;
    // The curve leaves the exit point and arrives near the anchor before the snapped end.
    EXPECT_LT((curve[curve.size() - 2] - b).norm(), 0.2 * (b - a).norm()) << "cable " << i;
  }
}

TEST(CellScene, TheInterferingCableAndObstacleAreRedWithTheirContactPoint) {
  model::Cell cell = testing::paper_cell();
  CellScene probe;
  show(probe, cell);
  ASSERT_TRUE(probe.contacts().empty()) << "the paper cell is interference free at its default pose";
  for (const auto& rgb : probe.cableColors()) EXPECT_FALSE(is_red(rgb));

  // A small block across cable-1, half way between its exit point and its anchor.
  const Vec3 middle = probe.cableMidpoint(0);
  cell.building.obstacles.push_back(model::Obstacle{
      "block", "Block on cable-1", model::BoxShape{middle, Vec3(0.3, 0.3, 0.3), Vec3::Zero()}});
  CellScene scene;
  show(scene, cell);
  ASSERT_FALSE(scene.contacts().empty());
  bool cable_1_hit = false;
  for (const auto& contact : scene.contacts()) {
    if (contact.kind == compute::ContactKind::CableObstacle && contact.first == 0 && contact.second == 0) {
      cable_1_hit = true;
      EXPECT_LT((contact.point - middle).norm(), 0.5);
    }
  }
  EXPECT_TRUE(cable_1_hit);
  EXPECT_TRUE(is_red(scene.cableColors()[0]));
  // cable-5 leaves base-3 on the other bridge, far from the block.
  EXPECT_FALSE(is_red(scene.cableColors()[4]));
}

}  // namespace
}  // namespace cablecell::widgets
