// SPDX-License-Identifier: GPL-3.0-or-later
// docs/schema/cell.schema.json against the loader: every bundled example conforms, every file
// the loader accepts conforms, and every file the loader refuses for its structure (a missing or
// unknown field, a wrong type, a value outside its enumeration) is refused by the schema too. The
// schema may accept what only the semantic rules of model::validate refuse.
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/examples.hpp"
#include "json_schema.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::JsonSchema;
using testing::read_text_file;

const JsonSchema& cell_schema() {
  static const JsonSchema schema("cell");
  return schema;
}

// The loader's messages about the structure, as cell_io.cpp words them; model::validate's
// (ranges, references, geometry) are not among them.
bool structural(const Problem& p) {
  constexpr std::array<const char*, 15> kStructural{"missing required field", "unknown field",
                                                    "must be a number, not",  "must be a finite number (NaN",
                                                    "must be a string, not",  "must be true or false",
                                                    "must be an array of",    "must be a 3x3 array",
                                                    "must be one of",         "must be an object, not",
                                                    "must be an array, not",  "must be a whole number",
                                                    "unknown format",         "unsupported version",
                                                    "must be a JSON object"};
  return std::any_of(kStructural.begin(), kStructural.end(),
                     [&](const char* prefix) { return p.message.rfind(prefix, 0) == 0; });
}

std::string problems_text(const Problems& problems) {
  std::string text;
  for (const auto& p : problems) text += "  " + p.to_string() + "\n";
  return text;
}

struct Agreement {
  int loaded = 0;            // the loader accepted; the schema must too
  int refused_by_both = 0;   // a structural problem, refused by the schema too
  int refused_semantic = 0;  // only model::validate's rules refuse it; the schema may accept
};

// Loads `text` and checks the schema against the loader's verdict; `what` names the input.
void expect_agreement(const std::string& text, const fs::path& base_dir, const std::string& what,
                      Agreement& tally) {
  const Loaded<Cell> loaded = cell_from_json_text(text, base_dir);
  const json document = json::parse(text, nullptr, false);
  if (document.is_discarded()) {
    // Not JSON at all: the loader must refuse it; there is nothing for a schema to see.
    EXPECT_FALSE(loaded.ok()) << what;
    return;
  }
  const std::string schema_errors = cell_schema().errors(document);
  if (loaded.ok()) {
    ++tally.loaded;
    EXPECT_EQ(schema_errors, "") << what << ": the loader accepts it, the schema refuses it";
    return;
  }
  if (std::any_of(loaded.problems.begin(), loaded.problems.end(), structural)) {
    ++tally.refused_by_both;
    EXPECT_NE(schema_errors, "") << what << ": the loader refuses its structure, the schema accepts it:\n"
                                 << problems_text(loaded.problems);
  } else {
    ++tally.refused_semantic;
  }
}

TEST(CellSchema, EveryBundledExampleConforms) {
  const auto names = example_names();
  ASSERT_FALSE(names.empty());
  for (const auto& name : names) {
    const std::string text(example_json(name));
    EXPECT_EQ(cell_schema().errors(json::parse(text)), "") << name;
  }
}

TEST(CellSchema, EverySavedCellConforms) {
  // What save_cell writes, every field present: a cell with every shape and a trajectory.
  for (const auto& name : example_names()) {
    const Cell cell = example_cell(name);
    EXPECT_EQ(cell_schema().errors(cell_to_json(cell)), "") << name;
  }
  const fs::path seeds = fs::path(CABLECELL_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "cells";
  const fs::path meshes = fs::path(CABLECELL_TEST_DATA_DIR) / "meshes";
  for (const auto& entry : fs::directory_iterator(seeds)) {
    const Loaded<Cell> loaded = cell_from_json_text(read_text_file(entry.path()), meshes);
    ASSERT_TRUE(loaded.ok()) << entry.path() << "\n" << problems_text(loaded.problems);
    EXPECT_EQ(cell_schema().errors(cell_to_json(*loaded.value)), "") << entry.path();
  }
}

TEST(CellSchema, DocumentsTheFormatAndVersionTheLoaderReads) {
  const json& s = cell_schema().document();
  EXPECT_EQ(s.at("$schema"), "http://json-schema.org/draft-07/schema#");
  EXPECT_EQ(s.at("properties").at("format").at("const"), "cablecell");
  EXPECT_EQ(s.at("properties").at("version").at("const"), kFormatVersion);
  EXPECT_EQ(s.at("additionalProperties"), false);
}

TEST(CellSchema, RefusesWhatEveryCellNeeds) {
  json cell = json::parse(example_json("paper-2014"));
  ASSERT_TRUE(cell_schema().accepts(cell));
  for (const char* pointer : {"/format", "/version", "/building", "/cranes", "/platform/mass",
                              "/cables/0/anchor", "/performance/theta_z/samples"}) {
    json broken = cell;
    const json::json_pointer at(pointer);
    broken[at.parent_pointer()].erase(at.back());
    EXPECT_FALSE(cell_schema().accepts(broken)) << "without " << pointer;
  }
  json typo = cell;
  typo["platform"]["mas"] = 2000;
  EXPECT_NE(cell_schema().errors(typo).find("'mas'"), std::string::npos) << cell_schema().errors(typo);
  json cylinder_platform = cell;
  cylinder_platform["platform"]["shape"] = {
      {"type", "cylinder"}, {"center", {0, 0, 0}}, {"radius", 1}, {"height", 1}};
  EXPECT_FALSE(cell_schema().accepts(cylinder_platform));
  json whole = cell;
  whole["performance"]["x"]["samples"] = 3.0;  // read as 3
  EXPECT_TRUE(cell_schema().accepts(whole)) << cell_schema().errors(whole);
  whole["analysis"]["certification_samples"] = 0.0;
  EXPECT_TRUE(cell_schema().accepts(whole)) << cell_schema().errors(whole);
  for (const double fraction : {2.5, 1e-300, -1e-300}) {
    json part = whole;
    part["performance"]["x"]["samples"] = fraction;
    EXPECT_FALSE(cell_schema().accepts(part)) << fraction;
    part = whole;
    part["analysis"]["certification_samples"] = fraction;
    EXPECT_FALSE(cell_schema().accepts(part)) << fraction;
  }
}

TEST(CellSchema, AgreesWithTheLoaderOnTheBadFiles) {
  Agreement tally;
  const fs::path bad = fs::path(CABLECELL_TEST_DATA_DIR) / "bad";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(bad)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    expect_agreement(read_text_file(entry.path()), bad, entry.path().filename().string(), tally);
  }
  const fs::path regressions =
      fs::path(CABLECELL_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "cell_loader_fuzzer";
  for (const auto& entry : fs::directory_iterator(regressions)) {
    ++files;
    expect_agreement(read_text_file(entry.path()), regressions, entry.path().filename().string(), tally);
  }
  EXPECT_GE(files, 20);
  // The corpus holds structural and semantic refusals both.
  EXPECT_GE(tally.refused_by_both, 3);
  EXPECT_GE(tally.refused_semantic, 5);
}

// Every value of the paper cells replaced by hostile ones, and every field deleted, as
// tests/attack/run_attack.py does to the command line.
void mutate_everywhere(const std::string& name, Agreement& tally) {
  const json cell = json::parse(example_json(name));
  const std::vector<json> hostile{0,
                                  -1,
                                  -0.0,
                                  1e-300,
                                  1e300,
                                  0.5,
                                  3.0,
                                  2147483648.0,
                                  nullptr,
                                  true,
                                  "",
                                  "NaN",
                                  "r1",
                                  "B1",
                                  json::array(),
                                  json::object(),
                                  json::array({1, 2, 3}),
                                  std::string(65, 'a')};
  testing::for_each_mutation(cell, hostile, [&](const json& mutated, const std::string& what) {
    expect_agreement(mutated.dump(), {}, name + ": " + what, tally);
  });
}

TEST(CellSchema, AgreesWithTheLoaderOnEveryFieldMutated) {
  Agreement tally;
  for (const auto& name : example_names()) mutate_everywhere(name, tally);
  // Enough of each kind that the comparison means something.
  EXPECT_GE(tally.loaded, 500);
  EXPECT_GE(tally.refused_by_both, 3000);
  EXPECT_GE(tally.refused_semantic, 500);
  RecordProperty("loaded", tally.loaded);
  RecordProperty("refused_by_both", tally.refused_by_both);
  RecordProperty("refused_semantic", tally.refused_semantic);
  std::printf("loaded %d, refused by both %d, refused by validate only %d\n", tally.loaded,
              tally.refused_by_both, tally.refused_semantic);
}

}  // namespace
}  // namespace cablecell::model
