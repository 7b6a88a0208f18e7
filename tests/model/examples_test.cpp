// SPDX-License-Identifier: GPL-3.0-or-later
// The bundled examples must be exactly the cell the C++ fixture builds from
// docs/paper-cell.md, so compute tests and users see the same cell.
#include "cablecell/model/examples.hpp"
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/validation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace cablecell::model {
namespace {

TEST(Examples, NamesAreTheTwoPaperCells) {
  auto names = example_names();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"paper-2014", "paper-2014-movable-cranes"}));
}

TEST(Examples, PaperCellEqualsTheFixtureExactly) {
  const Cell loaded = example_cell("paper-2014");
  const Cell fixture = testing::paper_cell(false);
  EXPECT_EQ(loaded, fixture);
  // Spot checks so that a failure says which part differs.
  EXPECT_EQ(loaded.performance.theta_z, fixture.performance.theta_z);
  EXPECT_EQ(loaded.trajectories.at(0).via_points, fixture.trajectories.at(0).via_points);
  EXPECT_EQ(loaded.platform.anchors, fixture.platform.anchors);
  EXPECT_EQ(loaded.parameters.size(), 4U);
  EXPECT_EQ(loaded.cables.size(), 8U);
  EXPECT_EQ(loaded.performance_case_count(), 9216U);
}

TEST(Examples, MovableCranesCellEqualsTheFixtureExactly) {
  const Cell loaded = example_cell("paper-2014-movable-cranes");
  EXPECT_EQ(loaded, testing::paper_cell(true));
  ASSERT_EQ(loaded.parameters.size(), 6U);
  EXPECT_EQ(loaded.parameters[4].drives.at(0).target, Drive::Target::Crane);
  EXPECT_EQ(loaded.parameters[5].drives.at(0).id, "crane-b");
  EXPECT_EQ(loaded.parameters[5].drives.at(0).direction, -1.0);
}

TEST(Examples, FixtureCellsHaveNoValidationProblems) {
  for (bool movable : {false, true}) {
    const auto problems = validate(testing::paper_cell(movable));
    EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front().to_string());
  }
}

TEST(Examples, EmbeddedTextIsTheResourceFile) {
  for (const auto& name : example_names()) {
    std::ifstream in(std::string(CABLECELL_SOURCE_DIR) + "/resources/cells/" + name + ".cablecell.json");
    ASSERT_TRUE(in) << name;
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(example_json(name), text.str()) << name;
  }
}

TEST(Examples, ResourceFileIsWhatTheWriterProduces) {
  // The files are written by cell_to_json_text: regenerating them changes nothing.
  EXPECT_EQ(example_json("paper-2014"), cell_to_json_text(testing::paper_cell(false)));
  EXPECT_EQ(example_json("paper-2014-movable-cranes"), cell_to_json_text(testing::paper_cell(true)));
}

TEST(Examples, UnknownNameIsEmptyAndThrows) {
  EXPECT_TRUE(example_json("paper-2015").empty());
  EXPECT_THROW((void)example_cell("paper-2015"), std::logic_error);
}

}  // namespace
}  // namespace cablecell::model
