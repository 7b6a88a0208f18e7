// SPDX-License-Identifier: GPL-3.0-or-later
// The analysis subcommands end to end: tensions, feasibility, bounds, offline and its optimum along
// a trajectory (exit codes, JSON, messages).
#include "run_process.hpp"
#include "test_folder.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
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
  ASSERT_EQ(j["wrench_matrix_SI"].size(), 6u);
  EXPECT_EQ(j["wrench_matrix_SI"][0].size(), 8u);
  // Vertical balance: F_z = m (g + a_z) = 2000 (9.81 + 0.5).
  EXPECT_NEAR(j["required_wrench_SI"][2].get<double>(), 2000.0 * 10.31, 1e-6);
  double tension_sum = 0;
  for (const auto& c : j["cables"]) {
    const double t = c["tension_N"].get<double>();
    EXPECT_GE(t, 100.0);
    EXPECT_LE(t, 31000.0);
    // The winch end carries the cable's weight too: more tension there than at the platform.
    EXPECT_GT(c["tension_exit_N"].get<double>(), c["tension_platform_N"].get<double>());
    EXPECT_GT(c["chord_length_m"].get<double>(), 3.0);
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
  auto cell = nlohmann::json::parse(cablecell::testing::read_text_file(
      std::string(CABLECELL_SOURCE_DIR) + "/resources/cells/paper-2014.cablecell.json"));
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
  EXPECT_NEAR(loaded["required_wrench_SI"][2].get<double>(), 2000.0 * 9.81 + 1500.0, 1e-6);
  const auto same = with({"--omega", "0,0,0.2", "--wrench", "0,0,-1500,0,0,0"});
  EXPECT_EQ(same["cables"], loaded["cables"]);
  const auto still = with({"--omega", "0,0,0", "--wrench", "0,0,0,0,0,0"});
  EXPECT_NEAR(still["required_wrench_SI"][2].get<double>(), 2000.0 * 9.81, 1e-6);
  const auto example =
      run_cablecell({"tensions", "--example", "paper-2014", "--pose", "0,-1,1,0,0,0", "--json"});
  ASSERT_EQ(example.exit_code, 0) << example.err;
  EXPECT_EQ(still["cables"], parsed(example)["cables"]);
  double sum_loaded = 0, sum_still = 0;
  for (const auto& c : loaded["cables"]) sum_loaded += c["tension_N"].get<double>();
  for (const auto& c : still["cables"]) sum_still += c["tension_N"].get<double>();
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

// The stiffness indices agree with the printed matrix: the compliance's translation block by a
// singular value decomposition, the smallest eigenvalue with rotations scaled by L_c.
TEST(TensionsCommand, StiffnessIndicesFollowFromTheMatrix) {
  const auto r = run_cablecell(
      {"tensions", "--example", "paper-2014", "--r", "3,3,3,3", "--pose", "0,-1,1,0,-5,30", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = parsed(r)["stiffness"];
  ASSERT_TRUE(s.is_object()) << s;
  Eigen::Matrix<double, 6, 6> k;
  ASSERT_EQ(s["matrix_SI"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j)
      k(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = s["matrix_SI"][i][j].get<double>();
  const double lc = s["characteristic_length_m"].get<double>();
  // B2 = (0.28, -1.29, 2.07) m is the anchor farthest from O_p.
  EXPECT_NEAR(lc, std::sqrt(0.28 * 0.28 + 1.29 * 1.29 + 2.07 * 2.07), 1e-12);
  EXPECT_EQ(s["reference_force_N"].get<double>(), 1000.0);
  EXPECT_EQ(s["reference_moment_Nm"].get<double>(), 1000.0);
  EXPECT_TRUE(s["stable"].get<bool>());
  const Eigen::Matrix<double, 6, 6> c = k.inverse();
  const Eigen::JacobiSVD<Eigen::Matrix3d> translation(c.topLeftCorner<3, 3>());
  const Eigen::JacobiSVD<Eigen::Matrix3d> rotation(c.bottomRightCorner<3, 3>());
  EXPECT_NEAR(s["displacement_m"].get<double>(), 1000.0 * translation.singularValues()[0], 1e-9);
  EXPECT_NEAR(s["rotation_rad"].get<double>(), 1000.0 * rotation.singularValues()[0], 1e-12);
  // Eight 11-13 m steel cables of E A0 = 6.6 MN: a 1 kN force moves the platform by millimetres.
  EXPECT_GT(s["displacement_m"].get<double>(), 1e-4);
  EXPECT_LT(s["displacement_m"].get<double>(), 1e-2);
  Eigen::Matrix<double, 6, 6> scaled = k;
  scaled.topRightCorner<3, 3>() /= lc;
  scaled.bottomLeftCorner<3, 3>() /= lc;
  scaled.bottomRightCorner<3, 3>() /= lc * lc;
  const Eigen::Matrix<double, 6, 6> symmetric = 0.5 * (scaled + scaled.transpose());
  const double smallest = symmetric.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff();
  EXPECT_NEAR(s["min_eigenvalue_N_per_m"].get<double>(), smallest, 1e-9 * std::abs(smallest));
  // The softest direction is a unit vector with that Rayleigh quotient.
  Eigen::Matrix<double, 6, 1> v;
  for (std::size_t i = 0; i < 6; ++i)
    v[static_cast<Eigen::Index>(i)] = s["softest_direction_scaled"][i].get<double>();
  EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  EXPECT_NEAR(v.dot(symmetric * v), smallest, 1e-9 * std::abs(smallest));
  const auto whole = parsed(r);  // kept: a range-for over a temporary's member would dangle
  ASSERT_EQ(whole["cables"].size(), 8u);
  for (const auto& cable : whole["cables"]) {
    // E A0 / L0 (the paper cell's steel: 150 GPa x 43.937 mm²), a little softer for its sag.
    const double elastic = 150e9 * 4.3937e-5 / cable["unstrained_length_m"].get<double>();
    EXPECT_LE(cable["axial_stiffness_N_per_m"].get<double>(), elastic * (1 + 1e-12)) << cable;
    EXPECT_GT(cable["axial_stiffness_N_per_m"].get<double>(), 0.95 * elastic) << cable;
  }

  // An infeasible pose has no tensions, so no stiffness; an external wrench is the reference.
  const auto infeasible = run_cablecell(
      {"tensions", "--example", "paper-2014", "--pose", "0,-1,1,0,0,0", "--acc", "0,0,200", "--json"});
  EXPECT_EQ(infeasible.exit_code, 1);
  EXPECT_TRUE(parsed(infeasible)["stiffness"].is_null());
  const auto pushed = run_cablecell({"tensions", "--example", "paper-2014", "--pose", "0,-1,1,0,0,0",
                                     "--wrench", "300,0,-400,0,0,0", "--json"});
  ASSERT_EQ(pushed.exit_code, 0) << pushed.err;
  EXPECT_DOUBLE_EQ(parsed(pushed)["stiffness"]["reference_force_N"].get<double>(), 500.0);
  EXPECT_EQ(parsed(pushed)["stiffness"]["reference_moment_Nm"].get<double>(), 1000.0);

  const auto text =
      run_cablecell({"tensions", "--example", "paper-2014", "--r", "3,3,3,3", "--pose", "0,-1,1,0,-5,30"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("stiffness (rotations scaled by L_c = 2.455 m)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" mm under 1000 N, rotation "), std::string::npos) << text.out;
}

// The worst over the performance set is the worst of the per-pose figures `tensions` prints.
TEST(FeasibilityCommand, StiffnessIsTheWorstOverThePoses) {
  const auto r = run_cablecell({"feasibility", "--example", "paper-2014", "--r", "3,3,3,3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = parsed(r)["stiffness"];
  ASSERT_TRUE(s.is_object()) << s;
  EXPECT_EQ(s["poses_evaluated"], 144);
  EXPECT_EQ(s["unstable_poses"], 0);
  auto at = [](const nlohmann::json& pose) {
    const auto& p = pose["position_m"];
    const auto& a = pose["angles_deg"];
    auto number = [](const nlohmann::json& v) { return std::to_string(v.get<double>()); };
    const auto one = run_cablecell({"tensions", "--example", "paper-2014", "--r", "3,3,3,3",
                                    "--pose=" + number(p[0]) + "," + number(p[1]) + "," + number(p[2]) + "," +
                                        number(a[0]) + "," + number(a[1]) + "," + number(a[2]),
                                    "--json"});
    EXPECT_EQ(one.exit_code, 0) << one.err;
    return parsed(one)["stiffness"];
  };
  const double smallest = s["min_eigenvalue_N_per_m"].get<double>();
  EXPECT_NEAR(at(s["min_eigenvalue_pose"])["min_eigenvalue_N_per_m"].get<double>(), smallest,
              1e-6 * smallest);
  const double displacement = s["max_displacement_m"].get<double>();
  EXPECT_NEAR(at(s["max_displacement_pose"])["displacement_m"].get<double>(), displacement,
              1e-6 * displacement);
  const double rotation = s["max_rotation_rad"].get<double>();
  EXPECT_NEAR(at(s["max_rotation_pose"])["rotation_rad"].get<double>(), rotation, 1e-6 * rotation);
  // No pose is softer than the worst: the example pose of the tensions test is stiffer.
  const auto example =
      at(nlohmann::json{{"position_m", {0.0, -1.0, 1.0}}, {"angles_deg", {0.0, -5.0, 30.0}}});
  EXPECT_GT(example["min_eigenvalue_N_per_m"].get<double>(), smallest);
  EXPECT_LT(example["displacement_m"].get<double>(), displacement);

  const auto text = run_cablecell({"feasibility", "--example", "paper-2014", "--r", "3,3,3,3"});
  EXPECT_NE(text.out.find("stiffness at rest over 144 of 144 poses"), std::string::npos) << text.out;
}

TEST(FeasibilityCommand, CountsCasesAndFailures) {
  auto r = run_cablecell({"feasibility", "--example", "paper-2014", "--r", "3,3,3,3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parsed(r);
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_EQ(j["cases"], 9216);
  EXPECT_EQ(j["poses"], 144);
  EXPECT_GT(j["tension_margin_N"].get<double>(), 0.0);

  r = run_cablecell({"feasibility", "--example", "paper-2014", "--r", "7.5,7.5,7.5,7.5", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  j = parsed(r);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_GT(j["tension_failures"].get<int>() + j["interference_failures"].get<int>(), 0);
  ASSERT_FALSE(j["failures"].empty());
  const auto& worst = j["failures"][0];
  EXPECT_LT(worst.contains("margin_N") ? worst["margin_N"].get<double>() : worst["clearance_m"].get<double>(),
            0.0);
}

// The summary counts every failure; the list holds the N worst of each kind, worst first.
TEST(FeasibilityCommand, ListsTheWorstFailuresOfEachKind) {
  const std::vector<std::string> base{"feasibility", "--example", "paper-2014", "--r", "7.5,7.5,7.5,7.5"};
  auto with = [&base](std::vector<std::string> extra) {
    auto args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_cablecell(args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    return r;
  };
  const auto all = parsed(with({"--max-failures", "0", "--json"}));
  const auto listed_default = parsed(with({"--json"}));
  const auto three = parsed(with({"--max-failures=3", "--json"}));
  const std::size_t total = all["failures_total"].get<std::size_t>();
  ASSERT_EQ(all["failures"].size(), total);
  EXPECT_EQ(all["failures_listed"], total);
  EXPECT_EQ(all["max_failures"], 0);
  EXPECT_EQ(listed_default["max_failures"], 20);
  EXPECT_EQ(listed_default["failures_total"], total);
  EXPECT_EQ(three["failures_total"], total);
  // Count each kind in the full list; it holds one entry per failing case and per contact.
  std::vector<double> tension, clearance;
  for (const auto& f : all["failures"]) {
    if (f["kind"] == "interference") {
      clearance.push_back(f["clearance_m"].get<double>());
    } else {
      tension.push_back(f["margin_N"].is_null() ? -1e300 : f["margin_N"].get<double>());
    }
  }
  EXPECT_EQ(tension.size(), all["tension_failures"].get<std::size_t>());
  ASSERT_GT(tension.size(), 20U);
  ASSERT_GT(clearance.size(), 3U);
  EXPECT_GE(clearance.size(), all["interference_failures"].get<std::size_t>());  // a pose may have several
  EXPECT_EQ(clearance.size(), all["interference_contacts"].get<std::size_t>());
  EXPECT_EQ(three["interference_contacts"], all["interference_contacts"]);
  std::sort(tension.begin(), tension.end());
  std::sort(clearance.begin(), clearance.end());
  // Three of each kind: the three least margins, then the three least clearances, in that order.
  ASSERT_EQ(three["failures"].size(), 6U);
  EXPECT_EQ(three["failures_listed"], 6);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NE(three["failures"][k]["kind"], "interference") << k;
    EXPECT_EQ(three["failures"][k]["margin_N"].get<double>(), tension[k]) << k;
    EXPECT_EQ(three["failures"][3 + k]["kind"], "interference") << k;
    EXPECT_EQ(three["failures"][3 + k]["clearance_m"].get<double>(), clearance[k]) << k;
  }
  EXPECT_EQ(listed_default["failures"].size(), 20U + std::min<std::size_t>(20U, clearance.size()));

  const auto text = with({"--max-failures", "3"});
  EXPECT_NE(text.out.find("the worst 3 of " + std::to_string(tension.size()) +
                          " failing cases (least margin first), then the worst 3 of " +
                          std::to_string(clearance.size()) + " contacts (least clearance first):"),
            std::string::npos)
      << text.out;
  std::size_t lines = 0;
  for (std::size_t at = text.out.find("\n  tension"); at != std::string::npos;
       at = text.out.find("\n  tension", at + 1))
    ++lines;
  EXPECT_EQ(lines, 3U) << text.out;

  for (const char* bad : {"-1", "x", "", "2.5"}) {
    const auto r = run_cablecell({"feasibility", "--example", "paper-2014", "--max-failures", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--max-failures: '" + std::string(bad) + "' is not a whole number"),
              std::string::npos)
        << r.err;
  }
}

TEST(BoundsAndOfflineCommands, PaperCellBoxIsCertifiedAndROptIsRMax) {
  const auto r = run_cablecell({"offline", "--example", "paper-2014", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\n  \"format\": \"cablecell-offline\",\n  \"version\": 1,\n", 0), 0U);
  const auto j = parsed(r);
  EXPECT_GE(j["distance_to_upper_m"].get<double>(), 0.0);
  EXPECT_LT(j["distance_to_upper_m"].get<double>(), 1e-3);
  // The sum over the poses of each pose's sum of tensions.
  double sum = 0;
  for (const auto& pose : j["poses"]) sum += pose["f_opt_N"].get<double>();
  EXPECT_NEAR(j["sum_of_tensions_N"].get<double>(), sum, 1e-9 * sum);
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

  const auto bounds = run_cablecell({"bounds", "--example", "paper-2014", "--json"});
  ASSERT_EQ(bounds.exit_code, 0) << bounds.err;
  EXPECT_EQ(bounds.out.rfind("{\n  \"format\": \"cablecell-bounds\",\n  \"version\": 1,\n", 0), 0U);
  EXPECT_EQ(parsed(bounds)["r_max"], j["bounds"]["r_max"]);
  const auto text = run_cablecell({"bounds", "--example", "paper-2014"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("certified"), std::string::npos);
  EXPECT_NE(text.out.find("r4"), std::string::npos);
}

TEST(OfflineCommand, TheTrajectoryOptimumIsAtMostRMinAndROpt) {
  for (const char* criterion : {"energy", "tensions"}) {
    const auto r = run_cablecell({"offline", "--example", "paper-2014", "--trajectory", "paper-trajectory",
                                  "--criterion", criterion, "--energy", "motoring", "--json"});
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
      {"offline", "--example", "paper-2014", "--trajectory", "paper-trajectory", "--energy", "fast"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--energy: 'fast'"), std::string::npos) << r.err;
  r = run_cablecell({"offline", "--example", "paper-2014", "--criterion", "energy"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--criterion: 'energy' is not tensions or compliance (energy needs --trajectory ID)"),
            std::string::npos)
      << r.err;
  r = run_cablecell({"offline", "--example", "paper-2014", "--energy", "motoring"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--energy: applies to the optimum along a trajectory"), std::string::npos) << r.err;
  r = run_cablecell({"offline", "--example", "paper-2014", "--trajectory", "paper-trajectory", "--criterion",
                     "compliance"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--criterion: 'compliance' is not energy or tensions"), std::string::npos) << r.err;
}

// The stiffness as the offline criterion: inside the box, not on r_max as the tensions' optimum,
// the same from the option and from the cell's analysis.offline_criterion.
TEST(OfflineCommand, ComplianceCriterionLeavesTheUpperBounds) {
  const auto r = run_cablecell({"offline", "--example", "paper-2014", "--criterion", "compliance", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parsed(r);
  ASSERT_TRUE(j["ok"].get<bool>()) << r.out;
  EXPECT_EQ(j["pose_criterion"], "compliance");
  EXPECT_FALSE(j["on_upper_bounds"].get<bool>());
  EXPECT_GT(j["distance_to_upper_m"].get<double>(), 0.1);
  EXPECT_FALSE(j.contains("sum_of_tensions_N"));
  // 144 poses at a few 1e-6 m/N each (λ_min of some 1e5 N/m).
  const double total = j["compliance_m_per_N"];
  EXPECT_GT(total, 144 * 1e-7);
  EXPECT_LT(total, 144 * 1e-4);
  double sum = 0;
  for (const auto& pose : j["poses"]) {
    EXPECT_LE(pose["f_star_m_per_N"].get<double>(), pose["f_opt_m_per_N"].get<double>() * (1 + 1e-9));
    sum += pose["f_opt_m_per_N"].get<double>();
  }
  EXPECT_NEAR(sum, total, 1e-12 * total);
  for (const char* id : {"r1", "r2", "r3", "r4"}) {
    EXPECT_GE(j["r_opt"][id].get<double>(), j["bounds"]["r_min"][id].get<double>()) << id;
    EXPECT_LE(j["r_opt"][id].get<double>(), j["bounds"]["r_max"][id].get<double>()) << id;
  }

  cablecell::testing::TestFolder folder("offline-compliance");
  const auto example = run_cablecell({"example", "paper-2014"});
  ASSERT_EQ(example.exit_code, 0);
  auto cell = nlohmann::json::parse(example.out);
  EXPECT_EQ(cell["analysis"]["offline_criterion"], "tensions");
  cell["analysis"]["offline_criterion"] = "compliance";
  const auto path = folder.path() / "cell.json";
  std::ofstream(path) << cell.dump(2);
  const auto from_cell = run_cablecell({"offline", path.string(), "--json"});
  ASSERT_EQ(from_cell.exit_code, 0) << from_cell.err;
  EXPECT_EQ(parsed(from_cell)["r_opt"], j["r_opt"]);
  const auto text = run_cablecell({"offline", path.string()});
  EXPECT_NE(text.out.find("compliance in the softest direction per pose"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("compliance summed over the poses at r_opt"), std::string::npos) << text.out;

  cell["analysis"]["offline_criterion"] = "stiffest";
  std::ofstream(path) << cell.dump(2);
  const auto bad = run_cablecell({"offline", path.string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("/analysis/offline_criterion"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("compliance"), std::string::npos) << bad.err;
}

}  // namespace
