// SPDX-License-Identifier: GPL-3.0-or-later
// The map job's defaults (where the fixed values come from) and its writers: CSV rows and units,
// JSON without infinities, an SVG that parses, and the folder kind that guards --out.
#include "cablecell/analysis/feasibility_map.hpp"

#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace cablecell::analysis {
namespace {

const Workcell& paper() {
  static const Workcell w(testing::paper_cell());
  return w;
}

int count_lines(const std::string& text) {
  int n = 0;
  for (const char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(MapContext, FixedValuesComeFromTheGivenThenTheCertifiedBoxThenTheRanges) {
  compute::NullProgress progress;
  MapSettings settings;
  settings.with_bounds = false;
  settings.fixed = {std::nullopt, 2.5, std::nullopt, std::nullopt};
  const MapContext without = map_context(paper(), settings, progress);
  EXPECT_FALSE(without.searched);
  EXPECT_EQ(without.fixed[1], 2.5);
  EXPECT_EQ(without.fixed_source[1], FixedSource::Given);
  EXPECT_EQ(without.fixed[0], 4.0);  // the centre of [0, 8]
  EXPECT_EQ(without.fixed_source[0], FixedSource::ParameterRange);

  settings.with_bounds = true;
  settings.bounds = paper().options().bounds;
  settings.offline = paper().options().offline;
  const MapContext with = map_context(paper(), settings, progress);
  ASSERT_TRUE(with.searched);
  ASSERT_TRUE(with.bounds.certified());
  EXPECT_TRUE(with.offline.ok);
  EXPECT_EQ(with.fixed[1], 2.5);
  EXPECT_EQ(with.fixed_source[3], FixedSource::CertifiedBox);
  EXPECT_DOUBLE_EQ(with.fixed[3], 0.5 * (with.bounds.lower[3] + with.bounds.upper[3]));
}

TEST(MapWriters, CsvJsonAndSvgOfASmallMap) {
  compute::NullProgress progress;
  MapSettings settings;
  settings.with_bounds = false;
  settings.fixed = {std::nullopt, 3.3, 3.3, std::nullopt};
  // r1 over [2.5, 4.5] crosses from the feasible region into cable 1's interference.
  const MapStudy study = map_feasible_region(paper(), settings, compute::MapAxis{0, 2.5, 4.5, 3},
                                             compute::MapAxis{3, 1, 0, 2}, progress);
  ASSERT_EQ(study.map.points.size(), 6u);
  EXPECT_EQ(study.map.y.lower, 0.0);  // lower > upper took r4's limits
  EXPECT_EQ(study.map.y.upper, 8.0);
  const model::Cell& cell = paper().cell();

  const std::string csv = map_csv(cell, study);
  EXPECT_EQ(count_lines(csv), 7);
  EXPECT_EQ(csv.rfind("r1_m,r4_m,tension_margin_N,clearance_m,feasible,binding,", 0), 0u) << csv;
  // The second row: r1 = 3.5, r4 = 0.
  std::istringstream lines(csv);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_EQ(second.rfind("3.5,0,", 0), 0u) << second;

  const nlohmann::json j = map_json(cell, study);
  EXPECT_EQ(j["format"], kMapFormat);
  EXPECT_EQ(j["version"], kMapVersion);
  EXPECT_EQ(j["tension_margin_N"].size(), 2u);
  EXPECT_EQ(j["tension_margin_N"][0].size(), 3u);
  for (std::size_t row = 0; row < 2; ++row) {
    for (std::size_t col = 0; col < 3; ++col) {
      const compute::WorstCase& w = study.map.at(static_cast<int>(col), static_cast<int>(row));
      EXPECT_EQ(j["tension_margin_N"][row][col].get<double>(), w.tension_margin);
      EXPECT_EQ(j["feasible"][row][col].get<bool>(), w.feasible());
      EXPECT_EQ(j["binding"][row][col]["kind"], compute::to_string(w.binding));
    }
  }
  // r1 = 4.5: cable 1 cuts the platform whatever r4.
  EXPECT_EQ(j["binding"][0][2]["kind"], "interference");
  EXPECT_EQ(j["binding"][0][2]["first"], "cable-1");
  EXPECT_EQ(binding_text(cell, study.map.at(2, 0)), "cable-1 / platform (cable-platform)");
  // JSON has no infinities: the text parses back.
  EXPECT_FALSE(nlohmann::json::parse(j.dump(), nullptr, false).is_discarded());

  const std::string svg = map_svg(cell, study);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("url(#interference)"), std::string::npos);
  EXPECT_EQ(svg.find("certified-box"), std::string::npos);  // no search: no boxes
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(MapWriters, WithoutTheInterferenceCheckTheClearanceIsEmpty) {
  compute::NullProgress progress;
  MapSettings settings;
  settings.with_bounds = false;
  settings.check_interference = false;
  compute::ParameterVector direction(4);
  direction << 1, 0, 0, 1;
  const ProfileStudy study =
      profile_feasible_region(paper(), settings, {3.0, 3.3, 3.3, 3.0}, direction, -0.1, 0.1, 3, progress);
  ASSERT_EQ(study.profile.points.size(), 3u);
  const nlohmann::json j = profile_json(paper().cell(), study);
  EXPECT_EQ(j["kind"], "profile");
  EXPECT_TRUE(j["clearance_m"][0].is_null());
  EXPECT_FALSE(j["interference_checked"].get<bool>());
  const std::string csv = profile_csv(paper().cell(), study);
  EXPECT_EQ(count_lines(csv), 4);
  // t, r1..r4, the margin, then an empty clearance.
  std::istringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  std::size_t commas = 0, at = 0;
  for (; at < row.size() && commas < 6; ++at) commas += row[at] == ',' ? 1U : 0U;
  EXPECT_EQ(row[at], ',') << row;
}

TEST(MapFolder, KnowsItsFilesAndMarker) {
  const model::OutputFolderKind& kind = map_folder_kind();
  EXPECT_EQ(kind.marker, "map.json");
  EXPECT_EQ(kind.format, "cablecell-map");
  EXPECT_EQ(kind.names, (std::vector<std::string>{"map.json", "map.csv", "map.svg"}));
}

}  // namespace
}  // namespace cablecell::analysis
