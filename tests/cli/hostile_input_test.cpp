// SPDX-License-Identifier: GPL-3.0-or-later
// Values no analysis can take are refused by validation with their JSON pointer, before any
// work; what the command line prints never carries a raw control character; ids cannot break
// the CSV or YAML a controller reads.
#include "cablecell/model/examples.hpp"
#include "run_process.hpp"
#include "test_folder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include <unistd.h>

namespace {

using cablecell::testing::run_cablecell;

namespace fs = std::filesystem;
using nlohmann::json;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class HostileInput : public ::testing::Test {
 protected:
  // The paper cell with one change.
  fs::path cell(const std::function<void(json&)>& change, const std::string& name = "cell.json") {
    json c = json::parse(cablecell::model::example_json("paper-2014"));
    change(c);
    const fs::path file = dir_ / name;
    std::ofstream(file) << c.dump(2);
    return file;
  }
  cablecell::testing::TestFolder folder_{"cablecell-hostile"};
  const fs::path& dir_ = folder_.path();
};

struct Extreme {
  const char* pointer;
  double value;
  const char* message;
};

TEST_F(HostileInput, ValuesNoAnalysisCanTakeAreRefusedWithTheirPointer) {
  // Each was accepted before and then failed deep inside the analysis (an infinite wrench, a
  // search that never ends, an allocation of gigabytes), naming no field.
  const Extreme rows[] = {
      {"/cable_types/0/tension_max", 1e300, "must be at most 1e+09 in size (a tension in N)"},
      {"/cable_types/0/weight_per_length", 1e308,
       "must be at most 1e+06 in size (a weight per length in N/m)"},
      {"/performance/angular_velocity/0", 1e300,
       "must be at most 100 in size (an angular velocity in rad/s)"},
      {"/performance/acc_x/max", 1e300, "must be at most 1000 in size (an acceleration in m/s²)"},
      {"/trajectories/0/max_acceleration/0", 1e300, "must be at most 1000 in size (an acceleration in m/s²)"},
      {"/analysis/bound_step", 1e-300,
       "must be at least 1e-04 m: a finer step is below what any drive can position"},
      {"/analysis/bound_tolerance", 1e-300, "must be at least 1e-07 m"},
      {"/analysis/certification_samples", 2147483647, "must be 0 to 10000"},
  };
  for (const auto& row : rows) {
    SCOPED_TRACE(row.pointer);
    const auto file = cell([&](json& c) { c[json::json_pointer(row.pointer)] = row.value; });
    const auto r = run_cablecell({"validate", file.string(), "--json"});
    EXPECT_EQ(r.exit_code, 2) << r.out;
    const json j = json::parse(r.out);
    ASSERT_EQ(j["problems"].size(), 1U) << r.out;
    EXPECT_EQ(j["problems"][0]["pointer"], row.pointer);
    EXPECT_TRUE(contains(j["problems"][0]["message"].get<std::string>(), row.message)) << r.out;
    const auto report = run_cablecell({"report", file.string()});
    EXPECT_EQ(report.exit_code, 2);
    EXPECT_FALSE(contains(report.err, "internal error")) << report.err;
  }
}

TEST_F(HostileInput, ABoundSearchOfTooManyStepsIsRefusedWithTheCount) {
  const auto file = cell([](json& c) { c["analysis"]["bound_step"] = 1e-4; });
  const auto r = run_cablecell({"bounds", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err,
                       "/analysis/bound_step: 1e-04 — walks /parameters/0 (8 m) in 80000 steps; at most "
                       "10000 are searched"))
      << r.err;
}

TEST_F(HostileInput, ATrajectoryTooFineForMemoryIsRefusedWithTheEstimate) {
  const auto file = cell([](json& c) { c["trajectories"][0]["sample_time"] = 4.2e-6; });
  const auto r = run_cablecell({"report", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err,
                       "/trajectories/0/sample_time: 4.2e-06 — gives 9952382 samples over 41.8 s, which "
                       "would need about 44.8 GB of memory; at most 1000000 samples are analysed"))
      << r.err;
}

TEST_F(HostileInput, ACellWithoutParametersIsRefusedByTheCommandsThatNeedThem) {
  const auto file = cell([](json& c) { c["parameters"] = json::array(); });
  for (const char* command : {"bounds", "offline", "report"}) {
    const auto r = run_cablecell({command, file.string()});
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_TRUE(contains(r.err, "/parameters is empty")) << command << ": " << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  }
  const auto r = run_cablecell({"export", file.string(), "--out", (dir_ / "pkg").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "/parameters is empty")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "pkg"));
}

TEST_F(HostileInput, TensionsRefusesMotionNoAnalysisCanTakeWithTheOption) {
  // 1e300 m/s² once ran the tension solver without end; 1e308 overflowed the wrench.
  struct Row {
    const char* option;
    const char* value;
    const char* message;
  };
  const Row rows[] = {{"--acc", "1e300,0,0", "--acc: 1e+300 must be at most 1000 m/s² in size"},
                      {"--acc", "-1e308,1e308,1e308", "--acc: -1e+308 must be at most 1000 m/s² in size"},
                      {"--alpha", "1e308,0,0", "--alpha: 1e+308 must be at most 1000 rad/s² in size"},
                      {"--omega", "0,0,1e200", "--omega: 1e+200 must be at most 100 rad/s in size"},
                      {"--wrench", "1e12,0,0,0,0,0", "--wrench: 1e+12 must be at most 1e+09 N in size"},
                      {"--wrench", "0,0,0,0,0,1e300", "--wrench: 1e+300 must be at most 1e+10 N m in size"},
                      {"--pose", "1e300,0,1,0,0,0", "--pose: 1e+300 must be at most 10000 m in size"}};
  for (const auto& row : rows) {
    SCOPED_TRACE(row.option);
    std::vector<std::string> args{"tensions", "--example", "paper-2014", "--pose", "0,0,1,0,0,0"};
    if (std::string(row.option) == "--pose") args.pop_back(), args.pop_back();
    args.insert(args.end(), {row.option, row.value});
    const auto r = run_cablecell(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, row.message)) << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  }
  EXPECT_EQ(
      run_cablecell({"tensions", "--example", "paper-2014", "--pose", "0,0,1,0,0,0", "--acc", "0.7,0.7,0.7"})
          .exit_code,
      0);
}

TEST_F(HostileInput, AResultThatCannotBeWrittenIsNoSuccess) {
  // /dev/full takes no byte: the old command line exited 0 having printed nothing.
  for (const char* command : {"example paper-2014", "validate --example-file", "--help"}) {
    std::string line = std::string(CABLECELL_BINARY) + " " + command + " > /dev/full";
    if (std::string(command) == "validate --example-file") {
      const auto file = cell([](json&) {});
      line = std::string(CABLECELL_BINARY) + " validate " + file.string() + " --json > /dev/full";
    }
    SCOPED_TRACE(line);
    const auto r = cablecell::testing::run_process({"/bin/sh", "-c", line});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "cannot write standard output")) << r.err;
  }
}

TEST_F(HostileInput, AnOnlineStepOptionBelowWhatADriveCanPositionIsRefused) {
  for (const char* step : {"1e-300", "5e-324", "1e-7", "1e300"}) {
    const auto r = run_cablecell({"report", "--example", "paper-2014", "--step", step});
    EXPECT_EQ(r.exit_code, 2) << step;
    EXPECT_TRUE(contains(r.err, "--step: '" + std::string(step) + "' must be from 1e-06 to 10000 m"))
        << r.err;
  }
}

TEST_F(HostileInput, ControlCharactersAreNeverPrintedRaw) {
  // An OSC sequence that would set the terminal's title, and a colour change.
  const std::string name = "evil\x1b]0;pwned\x07\x1b[31mred\xc2\x9b";
  const auto file = cell([&](json& c) { c["name"] = name; });
  for (const char* command : {"info", "validate"}) {
    const auto r = run_cablecell({command, file.string()});
    EXPECT_EQ(r.exit_code, 0) << command << r.err;
    EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << command;
    EXPECT_EQ(r.out.find('\x07'), std::string::npos) << command;
    EXPECT_EQ(r.out.find("\xc2\x9b"), std::string::npos) << command;  // C1 CSI
  }
  const auto r = run_cablecell({"info", file.string()});
  EXPECT_TRUE(contains(r.out, "evil\\u001b]0;pwned\\u0007\\u001b[31mred\\u009b")) << r.out;
  // An id with the same sequence: refused, and the message is escaped too.
  const auto bad = cell([&](json& c) { c["cables"][0]["id"] = "c\x1b[2J"; }, "bad-id.json");
  const auto v = run_cablecell({"validate", bad.string()});
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_EQ(v.out.find('\x1b'), std::string::npos);
  EXPECT_TRUE(contains(v.out, "/cables/0/id: \"c\\u001b[2J\" — must be 1 to 64 letters")) << v.out;
  // JSON output stays JSON with the same text.
  const auto j = run_cablecell({"info", file.string(), "--json"});
  ASSERT_EQ(j.exit_code, 0);
  EXPECT_EQ(j.out.find('\x1b'), std::string::npos);
  EXPECT_EQ(json::parse(j.out)["name"], name) << j.out;
}

TEST_F(HostileInput, ARefusedIdWithANewlineStaysOnItsProblemLine) {
  const auto file = cell([](json& c) { c["cables"][0]["id"] = "a\nb\"c"; });
  const auto r = run_cablecell({"validate", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  // The header line and one line for the one problem; the value is JSON text.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << r.out;
  EXPECT_TRUE(contains(r.out, "/cables/0/id: \"a\\nb\\\"c\" — must be 1 to 64 letters")) << r.out;
  const json j = json::parse(run_cablecell({"validate", file.string(), "--json"}).out);
  EXPECT_EQ(j["problems"][0]["value"], "\"a\\nb\\\"c\"");
}

TEST_F(HostileInput, BytesThatAreNotUtf8AreNeverPrintedRaw) {
  // A file name with a lone 0x9B (CSI to a terminal in an 8-bit mode), a truncated sequence and
  // an overlong one; valid UTF-8 beside them passes unchanged.
  const auto source = cell([](json&) {});
  const fs::path odd = dir_ / "z\x9b[2J\xe2\x82-\xc0\xaf-\xc3\xa9.json";
  fs::copy_file(source, odd);
  const auto r = run_cablecell({"validate", odd.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find('\x9b'), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\xc0'), std::string::npos) << r.out;
  EXPECT_TRUE(contains(r.out, "z\\x9b[2J\\xe2\\x82-\\xc0\\xaf-\xc3\xa9.json: valid")) << r.out;
}

TEST_F(HostileInput, IdsThatWouldBreakCsvOrYamlAreRefused) {
  for (const std::string& id : std::vector<std::string>{"cab,le", "a\nb", "x: [1]", "\"q\"", " lead", "-lead",
                                                        std::string(65, 'a')}) {
    SCOPED_TRACE(id);
    const auto file = cell([&](json& c) { c["cables"][0]["id"] = id; });
    const auto r = run_cablecell({"validate", file.string(), "--json"});
    EXPECT_EQ(r.exit_code, 2);
    const json j = json::parse(r.out);
    ASSERT_GE(j["problems"].size(), 1U);
    EXPECT_EQ(j["problems"][0]["pointer"], "/cables/0/id");
  }
  const auto ok = cell([](json& c) { c["cables"][0]["id"] = "Cable_1.a-b"; });
  EXPECT_EQ(run_cablecell({"validate", ok.string()}).exit_code, 0);
}

TEST_F(HostileInput, InvalidUtf8GivesJsonNotAnInternalError) {
  const fs::path file = dir_ / "cell.json";
  std::ofstream(file) << "{\"format\": \"cablecell\", \"name\": \"\xff\xfe\"}";
  const auto r = run_cablecell({"validate", file.string(), "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  const json j = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_FALSE(j["valid"].get<bool>());
  // A file name that is not UTF-8 either.
  const fs::path odd = dir_ / "\xff.json";
  fs::copy_file(file, odd);
  const auto r2 = run_cablecell({"info", odd.string(), "--json"});
  EXPECT_EQ(r2.exit_code, 2);
  const json e = json::parse(r2.out, nullptr, false);
  ASSERT_FALSE(e.is_discarded()) << r2.out;
  EXPECT_EQ(e["format"], "cablecell-error");
}

}  // namespace
