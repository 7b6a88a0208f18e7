// The analysis subcommands end to end: tensions, feasibility, bounds, offline and its optimum along
// a trajectory (exit codes, JSON, messages).
#include "run_process.hpp"
#include "test_folder.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace {

using cablecell::testing::run_cablecell;

nlohmann::json parsed(const cablecell::testing::ProcessResult& r) {
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "not JSON: " << r.out;
  return j;
}

TEST(TensionsCommand, FeasiblePoseGivesEveryCableAndTheWrenchMatrix) {
  const auto r = run_cablecell({"tensions", "--example", "paper-2014", "--r", "3,3,3,3", "--pose",
                                "0,-1,1,0,0,30", "--acc", "0,0,0.5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parsed(r);
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_EQ(j["status"], "feasible");
  EXPECT_EQ(j["model"], "hefty");
  ASSERT_EQ(j["cables"].size(), 8u);
  ASSERT_EQ(j["wrench_matrix"].size(), 6u);
  EXPECT_EQ(j["wrench_matrix"][0].size(), 8u);
  // Vertical balance: F_z = m (g + a_z) = 2000 (9.81 + 0.5).
  EXPECT_NEAR(j["required_wrench"][2].get<double>(), 2000.0 * 10.31, 1e-6);
  double tension_sum = 0;
  for (const auto& c : j["cables"]) {
    const double t = c["tension"].get<double>();
    EXPECT_GE(t, 100.0);
    EXPECT_LE(t, 31000.0);
    // The winch end carries the cable's weight too: more tension there than at the platform.
    EXPECT_GT(c["tension_exit"].get<double>(), c["tension_platform"].get<double>());
    EXPECT_GT(c["chord_length"].get<double>(), 3.0);
    tension_sum += t;
  }
  EXPECT_GT(tension_sum, 2000.0 * 9.81);  // cables are not vertical: more than the weight in total
  EXPECT_NEAR(j["pose"]["angles_deg"][2].get<double>(), 30.0, 1e-12);
}

TEST(TensionsCommand, UnreachableLoadIsInfeasibleWithExitOne) {
  // 20 m/s² upwards needs more than eight cables at 31 kN can give in this layout.
  const auto r = run_cablecell(
      {"tensions", "--example", "paper-2014", "--pose", "0,-1,1,0,0,0", "--acc", "0,0,200", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(parsed(r)["feasible"].get<bool>());
}

TEST(TensionsCommand, TheCellsAngularVelocityAndExternalWrenchAreTheDefaults) {
  // As the designer's tension chart: the performance set's ω and external wrench unless the
  // options say otherwise.
  const cablecell::testing::TestFolder folder("cablecell-tensions");
  auto cell = nlohmann::json::parse(cablecell::testing::read_text_file(std::string(CABLECELL_SOURCE_DIR) +
                                                                       "/resources/cells/paper-2014.json"));
  cell["performance"]["angular_velocity"] = {0.0, 0.0, 0.2};
  cell["performance"]["external_wrench"] = {0.0, 0.0, -1500.0, 0.0, 0.0, 0.0};
  const std::string file = (folder.path() / "loaded.json").string();
  std::ofstream(file) << cell.dump(2);
  const std::vector<std::string> pose{"tensions", file, "--pose", "0,-1,1,0,0,0", "--json"};
  auto with = [&pose](std::vector<std::string> extra) {
    auto args = pose;
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_cablecell(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return parsed(r);
  };
  const auto loaded = with({});
  // F_z = m g - (external F_z) = 2000 · 9.81 + 1500.
  EXPECT_NEAR(loaded["required_wrench"][2].get<double>(), 2000.0 * 9.81 + 1500.0, 1e-6);
  const auto same = with({"--omega", "0,0,0.2", "--wrench", "0,0,-1500,0,0,0"});
  EXPECT_EQ(same["cables"], loaded["cables"]);
  const auto still = with({"--omega", "0,0,0", "--wrench", "0,0,0,0,0,0"});
  EXPECT_NEAR(still["required_wrench"][2].get<double>(), 2000.0 * 9.81, 1e-6);
  const auto example =
      run_cablecell({"tensions", "--example", "paper-2014", "--pose", "0,-1,1,0,0,0", "--json"});
  ASSERT_EQ(example.exit_code, 0) << example.err;
  EXPECT_EQ(still["cables"], parsed(example)["cables"]);
  double sum_loaded = 0, sum_still = 0;
  for (const auto& c : loaded["cables"]) sum_loaded += c["tension"].get<double>();
  for (const auto& c : still["cables"]) sum_still += c["tension"].get<double>();
  EXPECT_GT(sum_loaded - sum_still, 1000.0);  // the cables carry the 1.5 kN pushing down
}

TEST(TensionsCommand, BadArgumentsNameTheOptionAndExitTwo) {
  auto r = run_cablecell({"tensions", "--example", "paper-2014", "--pose", "0,0,1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pose"), std::string::npos) << r.err;
  r = run_cablecell({"tensions", "--example", "paper-2014", "--pose", "0,-1,1,0,0,0", "--r", "3,3,3,9"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("r4"), std::string::npos) << r.err;
  r = run_cablecell({"tensions", "--example", "paper-2014", "--pose", "0,-1,1,0,0,0", "--model", "rubber"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rubber"), std::string::npos) << r.err;
  r = run_cablecell({"tensions", "--example", "nope", "--pose", "0,-1,1,0,0,0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("paper-2014"), std::string::npos) << r.err;  // lists the known examples
}

TEST(FeasibilityCommand, CountsCasesAndFailures) {
  auto r = run_cablecell({"feasibility", "--example", "paper-2014", "--r", "3,3,3,3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parsed(r);
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_EQ(j["cases"], 9216);
  EXPECT_EQ(j["poses"], 144);
  EXPECT_GT(j["tension_margin"].get<double>(), 0.0);

  r = run_cablecell({"feasibility", "--example", "paper-2014", "--r", "7.5,7.5,7.5,7.5", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  j = parsed(r);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_GT(j["tension_failures"].get<int>() + j["interference_failures"].get<int>(), 0);
  ASSERT_FALSE(j["failures"].empty());
  EXPECT_LT(j["failures"][0]["margin"].get<double>(), 0.0);
}

TEST(BoundsAndOfflineCommands, PaperCellBoxIsCertifiedAndROptIsRMax) {
  const auto r = run_cablecell({"offline", "--example", "paper-2014", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parsed(r);
  EXPECT_TRUE(j["bounds"]["certified"].get<bool>());
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_TRUE(j["on_upper_bounds"].get<bool>());
  for (const char* id : {"r1", "r2", "r3", "r4"}) {
    const double lo = j["bounds"]["r_min"][id].get<double>();
    const double hi = j["bounds"]["r_max"][id].get<double>();
    EXPECT_LT(lo, hi) << id;
    EXPECT_NEAR(j["r_opt"][id].get<double>(), hi, 1e-3) << id;
  }
  EXPECT_EQ(j["poses"].size(), 144u);
  EXPECT_EQ(j["cross_check"]["method"], "LN_BOBYQA");

  const auto text = run_cablecell({"bounds", "--example", "paper-2014"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("certified"), std::string::npos);
  EXPECT_NE(text.out.find("r4"), std::string::npos);
}

TEST(OfflineCommand, TheTrajectoryOptimumIsAtMostRMinAndROpt) {
  for (const char* criterion : {"energy", "tensions"}) {
    const auto r = run_cablecell({"offline", "--example", "paper-2014", "--trajectory", "paper-trajectory",
                                  "--criterion", criterion, "--mode", "motoring", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = parsed(r);
    EXPECT_TRUE(j["bounds"]["certified"].get<bool>());
    const auto& t = j["trajectory_optimum"];
    ASSERT_TRUE(t["ok"].get<bool>()) << t.dump();
    EXPECT_EQ(t["criterion"], criterion);
    EXPECT_EQ(t["energy_mode"], "motoring");
    EXPECT_EQ(t["samples"], 4181);
    const double value = t["value"];
    EXPECT_LE(value, t["at_r_opt"]["value"].get<double>()) << criterion;
    EXPECT_LE(value, t["at_r_min"]["value"].get<double>()) << criterion;
    EXPECT_EQ(value, t[std::string(criterion) == "energy" ? "energy_J" : "sum_of_tensions_N"].get<double>());
    for (const char* id : {"r1", "r2", "r3", "r4"}) {
      EXPECT_GE(t["r"][id].get<double>(), j["bounds"]["r_min"][id].get<double>()) << id;
      EXPECT_LE(t["r"][id].get<double>(), j["bounds"]["r_max"][id].get<double>()) << id;
    }
    EXPECT_EQ(t["local"]["method"], "LD_SLSQP");
    EXPECT_EQ(t["cross_check"]["method"], "LN_COBYLA");
  }
  const auto text = run_cablecell({"offline", "--example", "paper-2014", "--trajectory", "paper-trajectory"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("trajectory optimum along paper-trajectory"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("every sample feasible"), std::string::npos) << text.out;
}

TEST(OfflineCommand, BadTrajectoryOptionsAreNamed) {
  auto r = run_cablecell({"offline", "--example", "paper-2014", "--trajectory", "nowhere"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--trajectory: no trajectory 'nowhere'"), std::string::npos) << r.err;
  r = run_cablecell(
      {"offline", "--example", "paper-2014", "--trajectory", "paper-trajectory", "--criterion", "sum"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--criterion: 'sum' is not energy or tensions"), std::string::npos) << r.err;
  r = run_cablecell(
      {"offline", "--example", "paper-2014", "--trajectory", "paper-trajectory", "--mode", "fast"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mode: 'fast'"), std::string::npos) << r.err;
  r = run_cablecell({"offline", "--example", "paper-2014", "--criterion", "energy"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--criterion: applies to the optimum along a trajectory"), std::string::npos) << r.err;
}

}  // namespace
