// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end test of `cablecell report` on the paper cell: exit code, JSON fields checked
// against each other, the files written, and the paper's ordering of the three energies.
#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/model/examples.hpp"
#include "run_process.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using cablecell::testing::run_cablecell;

namespace fs = std::filesystem;
using cablecell::testing::read_text_file;
using nlohmann::json;

// E_Σ(r) = Σ_{s≥1} Σ_i τ_i(s) |l_i(s) − l_i(s−1)| with r fixed, sample by sample from the tension
// distribution of each sample's motion: the report's "absolute" count, computed without its
// energy code. NaN when a sample is infeasible.
double energy_by_hand(const json& r_json) {
  using namespace cablecell;
  const model::Cell cell = model::example_cell("paper-2014");
  const compute::CellGeometry geometry(cell);
  const auto sampled = compute::sample_trajectory(cell.trajectories.front());
  compute::ParameterVector r(static_cast<Eigen::Index>(r_json.size()));
  for (std::size_t k = 0; k < r_json.size(); ++k) r[static_cast<Eigen::Index>(k)] = r_json[k].get<double>();
  double sum = 0;
  compute::CableVector previous;
  for (std::size_t s = 0; s < sampled.value->samples.size(); ++s) {
    const auto& x = sampled.value->samples[s];
    const auto solved = compute::solve_pose(geometry, r, x.platform_pose(), compute::sample_motion(x),
                                            cell.analysis.cable_model);
    if (!solved.distribution.feasible()) return std::nan("");
    if (s > 0) {
      for (Eigen::Index i = 0; i < previous.size(); ++i)
        sum += solved.distribution.tension[i] * std::abs(solved.chords.lengths[i] - previous[i]);
    }
    previous = solved.chords.lengths;
  }
  return sum;
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cablecell-report-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Report, PaperExampleJsonFilesAndOrdering) {
  const fs::path out = dir_ / "out";
  // As from cron or a container: Qt, drawing the PNG plots, would remark on the missing session.
  ::unsetenv("XDG_RUNTIME_DIR");
  const auto r = run_cablecell({"report", "--example", "paper-2014", "--json", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(r.err, "");  // standard error holds problems only
  EXPECT_EQ(r.out.rfind("{\n  \"format\": \"cablecell-report\",\n  \"version\": 2,\n", 0), 0U) << r.out;
  EXPECT_EQ(read_text_file(out / "report.json")
                .rfind("{\n  \"format\": \"cablecell-report\",\n  \"version\": 2,\n", 0),
            0U);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "complete");
  EXPECT_EQ(j["trajectory"], "paper-trajectory");
  EXPECT_EQ(j["parameters"].size(), 4U);
  EXPECT_GT(j["trajectory_samples"].get<int>(), 1000);

  const double e_min = j["E_OffM_J"], e_opt = j["E_Offline_J"], e_on = j["E_Online_J"];
  EXPECT_EQ(j["energy"]["r_min"]["total_J"].get<double>(), e_min);
  EXPECT_EQ(j["energy"]["online"]["total_J"].get<double>(), e_on);
  // The energies at r_min and r_opt, counted again sample by sample outside the energy code.
  EXPECT_EQ(j["energy_mode"], "absolute");
  EXPECT_NEAR(e_min, energy_by_hand(j["bounds"]["r_min"]), 1e-9 * e_min);
  EXPECT_NEAR(e_opt, energy_by_hand(j["offline"]["r_opt"]), 1e-9 * e_opt);
  EXPECT_NEAR(j["saving_offline"].get<double>(), (e_min - e_opt) / e_min, 1e-12);
  EXPECT_NEAR(j["saving_online"].get<double>(), (e_opt - e_on) / e_opt, 1e-12);
  EXPECT_EQ(j["paper"]["E_OffM_J"].get<double>(), 4.5556e5);
  EXPECT_EQ(j["paper"]["saving_online"].get<double>(), 0.017187);

  // E_OffM >= E_Offline >= E_Online always; strictly when B_r has room to move in.
  EXPECT_GE(e_min, e_opt);
  EXPECT_GE(e_opt, e_on);
  const auto& lower = j["bounds"]["r_min"];
  const auto& upper = j["bounds"]["r_max"];
  bool box_has_interior = true;
  for (std::size_t k = 0; k < lower.size(); ++k)
    box_has_interior &= upper[k].get<double>() > lower[k].get<double>();
  if (box_has_interior) {
    EXPECT_TRUE(j["ordering_holds"].get<bool>());
    EXPECT_GT(e_min, e_opt);
    EXPECT_GT(e_opt, e_on);
  }
  EXPECT_GT(j["seconds"]["total"].get<double>(), 0.0);

  // The trajectory's own optimum in B_r: at most the energies at r_opt and at r_min, inside the
  // box, every sample feasible.
  const auto& t = j["trajectory_optimum"];
  ASSERT_TRUE(t["ok"].get<bool>()) << t.dump();
  EXPECT_EQ(t["criterion"], "energy");
  EXPECT_EQ(t["energy_mode"], j["energy_mode"]);
  const double e_traj = j["E_TrajectoryOptimum_J"];
  EXPECT_EQ(t["energy_J"].get<double>(), e_traj);
  EXPECT_EQ(j["energy"]["trajectory_optimum"]["total_J"].get<double>(), e_traj);
  EXPECT_TRUE(j["energy"]["trajectory_optimum"]["feasible"].get<bool>());
  EXPECT_EQ(j["energy"]["trajectory_optimum"]["samples"], j["trajectory_samples"]);
  EXPECT_LE(e_traj, e_opt);
  EXPECT_LE(e_traj, e_min);
  EXPECT_NEAR(j["saving_trajectory_optimum"].get<double>(), (e_opt - e_traj) / e_opt, 1e-12);
  ASSERT_EQ(t["r"].size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_GE(t["r"][k].get<double>(), lower[k].get<double>()) << k;
    EXPECT_LE(t["r"][k].get<double>(), upper[k].get<double>()) << k;
  }
  EXPECT_GE(t["tension_margin_N"].get<double>(), 0.0);
  EXPECT_EQ(t["cross_check"]["method"], "LN_COBYLA");
  EXPECT_GT(j["seconds"]["trajectory_optimum"].get<double>(), 0.0);

  // Files: report.json equals the printed report (but for the files list), the CSV has one row
  // per sample, the plots are SVG with axes and a legend.
  // A build with the designer also rasterises every plot (Qt's SVG renderer) at twice its size.
  const std::size_t plot_copies = CABLECELL_BINARY_HAS_GUI ? 2 : 1;
  ASSERT_EQ(j["files"].size(), 2 + 4 * plot_copies);
  for (const char* name :
       {"report.json", "samples.csv", "trajectory.svg", "parameters.svg", "energy.svg", "power.svg"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  for (const char* plot : {"trajectory", "parameters", "energy", "power"}) {
    const fs::path png = out / (std::string(plot) + ".png");
    if (!CABLECELL_BINARY_HAS_GUI) {
      EXPECT_FALSE(fs::exists(png)) << png;
      continue;
    }
    const std::string bytes = read_text_file(png);
    ASSERT_GT(bytes.size(), 24U) << png;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
    auto big_endian = [&](std::size_t at) {
      return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24U) |
             (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16U) |
             (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8U) |
             static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
    };
    const std::string svg_text = read_text_file(out / (std::string(plot) + ".svg"));
    const auto width_at = svg_text.find("width=\"") + 7;
    const unsigned svg_width = static_cast<unsigned>(std::stoul(svg_text.substr(width_at)));
    EXPECT_EQ(big_endian(16), 2 * svg_width) << png;  // IHDR width
    EXPECT_GT(big_endian(20), 200U) << png;           // IHDR height
    // Curves, axes and text compress far worse than a blank page (~10 kB at this size).
    EXPECT_GT(bytes.size(), 30'000U) << png;
  }
  const json written = json::parse(read_text_file(out / "report.json"));
  EXPECT_EQ(written["E_Online_J"].get<double>(), e_on);
  std::istringstream csv(read_text_file(out / "samples.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,z_m,theta_x_deg,theta_y_deg,theta_z_deg,r_min_r1_m", 0), 0U) << header;
  EXPECT_NE(header.find("online_E_cumulative_J"), std::string::npos);
  int rows = 0;
  std::string last;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, j["trajectory_samples"].get<int>());
  // The last cell of the last row is the online cumulative energy.
  EXPECT_NEAR(std::stod(last.substr(last.rfind(',') + 1)), e_on, 1e-6 * e_on);
  const std::string svg = read_text_file(out / "energy.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_NE(svg.find("E_Online"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("energy (J)"), std::string::npos);
}

TEST_F(Report, HumanTableBesideThePaper) {
  const auto r = run_cablecell({"report", "--example", "paper-2014"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("E_ΣOffM"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4.5556e+05 J"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("15.23 %"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1.7187 %"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("40-50 min"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("E_OffM > E_Offline > E_Online:"), std::string::npos) << r.out;
}

TEST_F(Report, BadInputExitsTwo) {
  auto r = run_cablecell({"report", "--example", "paper-2014", "--trajectory", "nowhere"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'nowhere'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paper-trajectory"), std::string::npos) << r.err;
  r = run_cablecell({"report", "--example", "paper-2014", "--energy", "sideways"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--energy: 'sideways'"), std::string::npos) << r.err;
  // The energy count was --mode in report; --mode now means only what export plays.
  r = run_cablecell({"report", "--example", "paper-2014", "--mode", "motoring"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("option '--mode' is now '--energy'"), std::string::npos) << r.err;
  r = run_cablecell({"report", "--example", "paper-2014", "--iterations", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--iterations: '0'"), std::string::npos) << r.err;
  r = run_cablecell({"report", (dir_ / "missing.json").string()});
  EXPECT_EQ(r.exit_code, 2);
}

// A trajectory inside the performance set that the cables cannot follow: exit 1, with the first
// bad sample named.
TEST_F(Report, InfeasibleTrajectoryExitsOne) {
  json cell = json::parse(cablecell::model::example_json("paper-2014"));
  auto& traj = cell["trajectories"][0];
  // Inside the performance set, but accelerating at 10 m/s² (the set asks for 0.7): the cables
  // cannot push a 2-tonne platform sideways that hard, so the first fast sample is infeasible.
  traj["max_acceleration"] = json::array({10.0, 10.0, 10.0, 40.0, 40.0, 40.0});
  const fs::path file = dir_ / "fast.json";
  std::ofstream(file) << cell.dump(2);
  const auto r = run_cablecell({"report", file.string(), "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_NE(j["message"].get<std::string>().find("sample"), std::string::npos) << j["message"];
  EXPECT_FALSE(j["energy"]["r_min"]["feasible"].get<bool>());
  EXPECT_GT(j["energy"]["r_min"]["first_infeasible"].get<int>(), 0);
  // What could not be computed is null, never a sum up to the bad sample or a 0.
  EXPECT_TRUE(j["E_OffM_J"].is_null()) << j["E_OffM_J"];
  EXPECT_TRUE(j["energy"]["r_min"]["total_J"].is_null());
  EXPECT_TRUE(j["saving_offline"].is_null());
  EXPECT_TRUE(j["ordering_holds"].is_null());
  EXPECT_GT(j["seconds"]["bounds"].get<double>(), 0.0);  // the bounds did run
  for (const char* e : {"E_OffM_J", "E_Offline_J", "E_Online_J"}) {
    if (!j[e].is_null()) {
      EXPECT_GT(j[e].get<double>(), 0.0) << e;
    }
  }
  // The table says n/a where the JSON says null.
  const auto text = run_cablecell({"report", file.string()});
  EXPECT_EQ(text.exit_code, 1);
  const auto row = text.out.find("E_ΣOffM");
  ASSERT_NE(row, std::string::npos) << text.out;
  const std::string line = text.out.substr(row, text.out.find('\n', row) - row);
  EXPECT_NE(line.find(" n/a "), std::string::npos) << line;
  EXPECT_EQ(line.find("0.0000e+00"), std::string::npos) << line;
  EXPECT_NE(text.out.find("E_OffM > E_Offline > E_Online: n/a"), std::string::npos) << text.out;
}

// Bad input stops the study before any step: every number but the inputs is null.
TEST_F(Report, BadInputReportsNullNotZero) {
  json cell = json::parse(cablecell::model::example_json("paper-2014"));
  cell["trajectories"][0]["via_points"][1] = json::array({9.0, -5.0, 2.0, 0, 0, 0});
  const fs::path file = dir_ / "far.json";
  std::ofstream(file) << cell.dump(2);
  const auto r = run_cablecell({"report", file.string(), "--json"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const json j = json::parse(r.out);
  for (const char* key :
       {"E_OffM_J", "E_Offline_J", "E_Online_J", "saving_offline", "saving_online", "ordering_holds"})
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
  for (const char* step : {"upper_bounds", "bounds", "offline", "fixed_energies", "trajectory_optimum",
                           "online", "online_sample_median", "online_sample_max"})
    EXPECT_TRUE(j["seconds"][step].is_null()) << step << " = " << j["seconds"][step];
  EXPECT_GT(j["seconds"]["total"].get<double>(), 0.0);
  EXPECT_TRUE(j["energy"]["r_min"].is_null());
  EXPECT_FALSE(j.contains("bounds"));
  EXPECT_EQ(j["online_step_m"], 0.005);  // an input: known whatever happened
}

TEST_F(Report, TrajectoryOutsideThePerformanceSetIsRefusedWithItsFirstSample) {
  json cell = json::parse(cablecell::model::example_json("paper-2014"));
  // Out to x = 9 m: the bounds say nothing there (the set ends at x = 4 m).
  cell["trajectories"][0]["via_points"][1] = json::array({9.0, -5.0, 2.0, 0, 0, 0});
  const fs::path file = dir_ / "far.json";
  std::ofstream(file) << cell.dump(2);
  const auto r = run_cablecell({"report", file.string(), "--json"});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "bad input");
  const std::string message = j["message"];
  EXPECT_NE(message.find("outside the performance set"), std::string::npos) << message;
  EXPECT_NE(message.find("sample "), std::string::npos) << message;
  EXPECT_NE(message.find("/performance/x"), std::string::npos) << message;
}

TEST_F(Report, TrajectoryThroughAnObstacleIsRefusedWithItsFirstSample) {
  json cell = json::parse(cablecell::model::example_json("paper-2014"));
  // A crate on the way from X1 to X2, at the height of the platform's middle.
  cell["building"]["obstacles"] = json::array({{{"id", "crate"},
                                                {"name", "crate"},
                                                {"shape",
                                                 {{"type", "box"},
                                                  {"center", {-1.5, -2.0, 2.0}},
                                                  {"size", {0.3, 0.3, 0.3}},
                                                  {"rotation", {0, 0, 0}}}}}});
  const fs::path file = dir_ / "crate.json";
  std::ofstream(file) << cell.dump(2);
  const auto r = run_cablecell({"report", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("obstacle 'crate'"), std::string::npos) << r.err << r.out;
  EXPECT_NE(r.err.find("sample "), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // no table of zeros for a report that never ran
}

}  // namespace
