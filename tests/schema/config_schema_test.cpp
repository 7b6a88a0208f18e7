// SPDX-License-Identifier: GPL-3.0-or-later
// docs/schema/config.schema.json against the controller export: every config.json the export
// writes conforms (each mode, with and without ROS 2, from the library and from `cablecell
// export`), a config the schema accepts is one analysis::read_controller_config reads (but for
// the lists' lengths, which a schema cannot relate), and whatever the reader refuses for a missing
// or mistyped field the schema refuses too.
#include "cablecell/analysis/controller_export.hpp"
#include "cablecell/compute/progress.hpp"
#include "json_schema.hpp"
#include "paper_cell.hpp"
#include "run_process.hpp"
#include "test_folder.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

namespace cablecell::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::JsonSchema;
using testing::read_text_file;

const JsonSchema& config_schema() {
  static const JsonSchema schema("config");
  return schema;
}

// The paper cell's trajectory study, once for the program.
const TrajectoryStudy& paper_study() {
  static const std::unique_ptr<TrajectoryStudy> study = [] {
    const model::Cell cell = testing::paper_cell();
    compute::NullProgress progress;
    return std::make_unique<TrajectoryStudy>(
        study_trajectory(cell, {}, "", analysis_options(cell), progress));
  }();
  return *study;
}

// config.json as write_controller_package puts it on disk.
json written_config(Strategy strategy, bool ros2, const fs::path& folder) {
  ControllerPackageOptions options;
  options.strategy = strategy;
  options.ros2 = ros2;
  options.source = "example paper-2014";
  options.generator = "cablecell test";
  const PackageResult made = make_controller_package(testing::paper_cell(), paper_study(), options);
  if (!made.ok()) throw std::runtime_error(made.refusal);
  std::string error;
  if (!write_controller_package(*made.package, folder, &error)) throw std::runtime_error(error);
  return json::parse(read_text_file(folder / "config.json"));
}

TEST(ConfigSchema, EveryExportedConfigConforms) {
  ASSERT_TRUE(paper_study().complete()) << paper_study().message;
  testing::TestFolder folder("cablecell-config-schema");
  int packages = 0;
  for (const Strategy strategy : {Strategy::FixedAtRMin, Strategy::FixedAtROpt, Strategy::Online}) {
    for (const bool ros2 : {false, true}) {
      const fs::path package = folder.path() / (to_string(strategy) + std::string(ros2 ? "-ros2" : ""));
      const json config = written_config(strategy, ros2, package);
      EXPECT_EQ(config_schema().errors(config), "") << package;
      EXPECT_EQ(config.at("trajectory").contains("ros2"), ros2);
      EXPECT_TRUE(read_controller_config(package / "config.json").ok()) << package;
      ++packages;
    }
  }
  EXPECT_EQ(packages, 6);
}

TEST(ConfigSchema, TheCommandLinesExportConforms) {
  testing::TestFolder folder("cablecell-config-schema-cli");
  const fs::path out = folder.path() / "package";
  const auto r = testing::run_cablecell(
      {"export", "--example", "paper-2014", "--mode", "offline", "--ros2", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json config = json::parse(read_text_file(out / "config.json"));
  EXPECT_EQ(config_schema().errors(config), "");
  EXPECT_EQ(config.at("mode"), "offline");
}

TEST(ConfigSchema, TheFuzzerSeedConforms) {
  const fs::path seed =
      fs::path(CABLECELL_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "controller_config" / "config.json";
  EXPECT_EQ(config_schema().errors(json::parse(read_text_file(seed))), "");
}

TEST(ConfigSchema, DocumentsTheFormatAndVersionTheReaderReads) {
  const json& s = config_schema().document();
  EXPECT_EQ(s.at("$schema"), "http://json-schema.org/draft-07/schema#");
  EXPECT_EQ(s.at("properties").at("format").at("const"), kControllerConfigFormat);
  EXPECT_EQ(s.at("properties").at("version").at("const"), kControllerConfigVersion);
}

// The reader's refusals that compare lists with each other: no schema keyword relates the
// length of one array to another's.
bool only_lengths(const model::Problems& problems) {
  return std::all_of(problems.begin(), problems.end(), [](const model::Problem& p) {
    return p.message.find("one value per parameter") != std::string::npos ||
           p.message.find("one exit point per cable") != std::string::npos ||
           p.message.find("one column per parameter") != std::string::npos;
  });
}

TEST(ConfigSchema, AgreesWithTheReaderOnEveryFieldMutated) {
  testing::TestFolder folder("cablecell-config-schema-mutations");
  const json config = written_config(Strategy::Online, true, folder.path() / "package");
  const std::vector<json> hostile{
      0, -1, 0.5, 1e300, 2, nullptr, true, "", "x", json::array(), json::object(), json::array({1, 2, 3})};
  int refused_by_both = 0;
  int accepted_by_both = 0;
  const auto check = [&](const json& mutated, const std::string& what) {
    const auto read = controller_config_from_json(mutated);
    const std::string schema_errors = config_schema().errors(mutated);
    if (!read.ok() && !only_lengths(read.problems)) {
      ++refused_by_both;
      EXPECT_NE(schema_errors, "") << what << ": the reader refuses it (" << read.problems.front().to_string()
                                   << "), the schema accepts it";
    }
    if (schema_errors.empty()) {
      EXPECT_TRUE(read.ok() || only_lengths(read.problems))
          << what << ": the schema accepts it, the reader refuses it: " << read.problems.front().to_string();
      if (read.ok()) ++accepted_by_both;
    }
  };
  testing::for_each_mutation(config, hostile, check);
  EXPECT_GE(refused_by_both, 500);
  EXPECT_GE(accepted_by_both, 100);
}

TEST(ConfigSchema, RefusesANewerVersionAndAnotherFormat) {
  testing::TestFolder folder("cablecell-config-schema-version");
  json config = written_config(Strategy::FixedAtROpt, false, folder.path() / "package");
  ASSERT_TRUE(config_schema().accepts(config));
  config["version"] = 2;
  EXPECT_FALSE(config_schema().accepts(config));
  EXPECT_FALSE(controller_config_from_json(config).ok());
  config["version"] = 1;
  config["format"] = "cablecell";
  EXPECT_FALSE(config_schema().accepts(config));
  EXPECT_FALSE(controller_config_from_json(config).ok());
}

}  // namespace
}  // namespace cablecell::analysis
