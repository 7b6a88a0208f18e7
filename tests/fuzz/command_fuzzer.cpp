// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: whole commands, run in-process as `cablecell ...` would run them, on a cell
// file made of the input: validate and info always; tensions on a cell that loads; feasibility and
// bounds when the cell's performance set (and bound search) are small enough for a run to stay
// well under a second: bounds needs at most 64 cases. Every command exits 0, 1 or 2 as documented (validate
// and info: 0 exactly when the cell loads; the analyses on a loaded cell with valid options: 0 or 1), never
// with an internal error (an exception: a broken invariant), and what --json prints is JSON.
//
// Input: a flags byte, then the cell file. Flags: bit 0 --json; bits 1-2 --model (none, straight,
// hefty, catenary); bit 3 --no-interference (feasibility); bit 4 --general (bounds); bits 5-6 the
// configuration (no --r, --r at the initial values, at the lower limits, at the upper limits); bit 7
// the pose of tensions at the performance set's lowest corner instead of its middle.
#include "cablecell/model/cell_io.hpp"
#include "cli/cli.hpp"
#include "fuzz_support.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using cablecell::model::Cell;

// What one check of the whole performance set costs in this build, at most, as measured on the
// seed cells: the tension distribution of every case, the interference of every pose (meshes
// included). feasibility makes one check, bounds up to bound_checks().
constexpr double kSecondsPerCase = 3e-6;
constexpr double kSecondsPerPose = 250e-6;
constexpr double kFeasibilitySecondsAtMost = 0.25;
constexpr double kBoundCasesAtMost = 64;
constexpr double kBoundSecondsAtMost = 2.0;  // bound_checks() is about four times the real count

std::string joined(const std::vector<double>& values) {
  std::string text;
  for (const double v : values) {
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", v);
    if (!text.empty()) text += ',';
    text += number;
  }
  return text;
}

// The product of the samples of `ranges` (the performance set's).
double product_of_samples(std::initializer_list<const cablecell::model::Range*> ranges) {
  double n = 1;
  for (const auto* r : ranges) n *= r->samples;
  return n;
}

// An upper bound on the full feasibility checks of `bounds` (compute/src/bounds.cpp): the start
// search, the walk and bisection of every parameter both ways, and the certification of the box's
// corners and samples with its bisection.
double bound_checks(const Cell& cell) {
  const auto& a = cell.analysis;
  double span = 0;
  for (const auto& p : cell.parameters) span = std::max(span, p.upper - p.lower);
  const double parameters = static_cast<double>(cell.parameters.size());
  const double walk = std::ceil(span / a.bound_step) + 1;
  const double bisection = std::ceil(std::log2(std::max(a.bound_step / a.bound_tolerance, 1.0))) + 1;
  const double corners = std::exp2(parameters);
  return 9 + 512 + 2 * parameters * (walk + bisection) + 9 * (corners + a.certification_samples) + 5;
}

[[noreturn]] void fail(const std::vector<std::string>& args, const std::string& why, const std::string& out,
                       const std::string& err) {
  std::string line;
  for (const auto& a : args) line += " " + a;
  std::fprintf(stderr, "command_fuzzer:%s: %s\n--- stdout\n%s\n--- stderr\n%s\n", line.c_str(), why.c_str(),
               out.c_str(), err.c_str());
  std::abort();
}

// cli::run's last line when a command threw. Only the last line counts: the cell's own names
// and values are echoed in messages, and may say anything.
bool ends_in_internal_error(const std::string& err, const std::string& command) {
  const std::string prefix = "cablecell " + command + ": internal error: ";
  std::size_t end = err.size();
  if (end > 0 && err[end - 1] == '\n') --end;
  const std::size_t newline = end == 0 ? std::string::npos : err.rfind('\n', end - 1);
  const std::size_t line = newline == std::string::npos ? 0 : newline + 1;
  return err.compare(line, prefix.size(), prefix) == 0;
}

// Runs one command and checks its exit status is one of `allowed` (a bit per status).
void run(std::vector<std::string> args, bool json, unsigned allowed) {
  args.insert(args.begin(), "cablecell");
  if (json) args.emplace_back("--json");
  std::ostringstream out, err;
  const int code = cablecell::cli::run(args, out, err, false);
  if (code < 0 || code > 2 || ((allowed >> code) & 1U) == 0) {
    fail(args, "exit status " + std::to_string(code), out.str(), err.str());
  }
  if (ends_in_internal_error(err.str(), args[1])) fail(args, "internal error", out.str(), err.str());
  if (json && !out.str().empty() && !nlohmann::json::accept(out.str())) {
    fail(args, "--json printed something else than JSON", out.str(), err.str());
  }
}

constexpr unsigned kOk = 1U << 0;
constexpr unsigned kDecided = 1U << 0 | 1U << 1;  // feasible or not
constexpr unsigned kBadInput = 1U << 2;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The cell file sits beside copies of the seed cells' meshes, so their relative paths resolve.
  static const std::filesystem::path file = [] {
    const auto& folder = cablecell::fuzz::private_folder();
    cablecell::fuzz::copy_seed_meshes(folder);
    return folder / "cell.json";
  }();
  const unsigned flags = data[0];
  cablecell::fuzz::write_file(file, data + 1, size - 1);
  const bool json = (flags & 1U) != 0;
  const auto loaded = cablecell::model::load_cell(file);
  run({"validate", file.string()}, json, loaded.ok() ? kOk : kBadInput);
  run({"info", file.string()}, json, loaded.ok() ? kOk : kBadInput);
  if (!loaded.ok()) return 0;
  const Cell& cell = *loaded.value;

  std::vector<std::string> common;
  static const char* const kModels[] = {nullptr, "straight", "hefty", "catenary"};
  if (const char* model = kModels[(flags >> 1U) & 3U]) common.insert(common.end(), {"--model", model});
  std::vector<double> r;
  for (const auto& p : cell.parameters) {
    switch ((flags >> 5U) & 3U) {
      case 2:
        r.push_back(p.lower);
        break;
      case 3:
        r.push_back(p.upper);
        break;
      default:
        r.push_back(p.initial);
    }
  }
  std::vector<std::string> configuration;
  if (((flags >> 5U) & 3U) != 0 && !r.empty()) configuration = {"--r", joined(r)};

  const auto& s = cell.performance;
  const bool lowest = (flags & 0x80U) != 0;
  const auto at = [&](const cablecell::model::Range& range, double scale) {
    return (lowest ? range.min : 0.5 * (range.min + range.max)) * scale;
  };
  const double degrees = 180.0 / std::numbers::pi;
  const std::vector<double> pose{at(s.x, 1),
                                 at(s.y, 1),
                                 at(s.z, 1),
                                 at(s.theta_x, degrees),
                                 at(s.theta_y, degrees),
                                 at(s.theta_z, degrees)};
  std::vector<std::string> tensions{"tensions", file.string(), "--pose", joined(pose)};
  tensions.insert(tensions.end(), configuration.begin(), configuration.end());
  tensions.insert(tensions.end(), common.begin(), common.end());
  // The performance set's angles need only be finite; --pose takes at most 1e6 degrees.
  const bool pose_taken =
      std::all_of(pose.begin() + 3, pose.end(), [](double a) { return std::abs(a) < 1e6; });
  run(tensions, json, pose_taken ? kDecided : kDecided | kBadInput);

  const double poses = product_of_samples({&s.x, &s.y, &s.z, &s.theta_x, &s.theta_y, &s.theta_z});
  const double cases =
      poses * product_of_samples({&s.acc_x, &s.acc_y, &s.acc_z, &s.alpha_x, &s.alpha_y, &s.alpha_z});
  const double check_seconds = cases * kSecondsPerCase + poses * kSecondsPerPose;
  if (check_seconds <= kFeasibilitySecondsAtMost) {
    std::vector<std::string> feasibility{"feasibility", file.string()};
    feasibility.insert(feasibility.end(), configuration.begin(), configuration.end());
    feasibility.insert(feasibility.end(), common.begin(), common.end());
    if ((flags & 8U) != 0) feasibility.emplace_back("--no-interference");
    run(feasibility, json, kDecided);
  }
  if (!cell.parameters.empty() && cases <= kBoundCasesAtMost &&
      bound_checks(cell) * check_seconds <= kBoundSecondsAtMost) {
    std::vector<std::string> bounds{"bounds", file.string()};
    bounds.insert(bounds.end(), common.begin(), common.end());
    if ((flags & 16U) != 0) bounds.emplace_back("--general");
    run(bounds, json, kDecided);
  }
  return 0;
}
