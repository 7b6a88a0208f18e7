// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell report`: the paper's section V end to end (bounds, offline optimum, energies at
// r_min, at r_opt and at the trajectory's own optimum, online reconfiguration) printed beside the
// paper's numbers.
#include "cablecell/analysis/report.hpp"
#include "cablecell/analysis/trajectory_study.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/plot_images.hpp"
#include "cli/terminal_progress.hpp"
#include "cli/terminal_text.hpp"

#include <cstdio>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

namespace cablecell::cli {
namespace {

using analysis::PaperNumbers;

std::string scientific(double v, int precision = 4) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(precision) << v;
  return s.str();
}

std::string percent(double fraction, int precision = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << 100.0 * fraction << " %";
  return s.str();
}

std::string seconds_text(double s) {
  std::ostringstream o;
  o << std::fixed;
  if (s < 1e-3) {
    o << std::setprecision(1) << s * 1e6 << " µs";
  } else if (s < 1) {
    o << std::setprecision(2) << s * 1e3 << " ms";
  } else if (s < 120) {
    o << std::setprecision(2) << s << " s";
  } else {
    o << std::setprecision(1) << s / 60 << " min";
  }
  return o.str();
}

// A case's energy, or "n/a" when the study did not reach it or it stopped at an infeasible
// sample (report.json writes null).
std::string energy_text(const compute::TrajectoryEnergy& e) {
  return analysis::computed(e) ? scientific(e.total) + " J" : std::string("n/a");
}

std::string known_percent(bool known, double fraction, int precision = 2) {
  return known ? percent(fraction, precision) : std::string("n/a");
}

std::string known_seconds(bool known, double s) { return known ? seconds_text(s) : std::string("n/a"); }

// A row of the table: columns padded by display width (Σ, µ and Δ take one column each).
std::string row(const std::string& what, const std::string& ours, const std::string& paper) {
  const std::string line = pad_to_width("  " + what, 40);
  const std::size_t width = display_width(ours);
  const std::string right = std::string(width < 18 ? 18 - width : 0, ' ') + ours;
  return line + right + (paper.empty() ? "" : "    " + paper) + "\n";
}

void print_report(std::ostream& o, const analysis::TrajectoryStudy& r, const std::string& source,
                  const std::vector<std::filesystem::path>& files) {
  o << "Paper report (Nguyen et al. 2014, section V): cell " << source << ", trajectory " << r.trajectory_id;
  if (!r.trajectory.samples.empty()) {
    o << " (" << r.trajectory.samples.size() << " samples, " << std::fixed << std::setprecision(2)
      << r.trajectory.duration() << " s)";
  }
  o << "\n  cable model " << to_string(r.options.cable_model) << ", energy counted "
    << compute::to_string(r.options.mode) << ", online Δr = " << std::setprecision(1)
    << r.options.online_step * 1000 << " mm, " << r.options.online_iterations
    << " LBFGS iterations per sample\n\n";

  if (r.bounds.lower.size() > 0) {
    o << "  parameter      r_min      r_max      r_opt\n";
    for (std::size_t k = 0; k < r.parameter_ids.size(); ++k) {
      const auto ki = static_cast<Eigen::Index>(k);
      o << "  " << std::left << std::setw(10) << r.parameter_ids[k] << std::right << std::fixed
        << std::setprecision(4) << std::setw(10) << r.bounds.lower[ki] << std::setw(11) << r.bounds.upper[ki];
      if (r.offline.ok) o << std::setw(11) << r.offline.r_opt[ki];
      o << " m\n";
    }
    if (r.offline.ok) {
      o << "  r_opt " << (r.offline.on_upper_bounds ? "lies on" : "does not lie on")
        << " the upper bounds (paper eq. 20: r_opt = r_max)\n";
      if (r.offline.pose_criterion != model::OfflineCriterion::Tensions) {
        o << "  r_opt minimises the " << model::to_string(r.offline.pose_criterion)
          << " at the boundary poses (/analysis/offline_criterion), not the paper's sum of tensions\n";
      }
    }
    if (r.trajectory_optimum.ok) {
      o << "  the trajectory's own optimum, fixed in B_r: r = " << format_vector(r.trajectory_optimum.r, 4)
        << " m\n";
    }
    o << '\n';
  }
  const analysis::ReportSteps ran = analysis::report_steps(r);

  o << row("", "ours", "paper (section V.B)");
  o << row("E_ΣOffM    (fixed at r_min)", energy_text(r.at_r_min),
           scientific(PaperNumbers::energy_r_min) + " J");
  o << row("E_ΣOffline (fixed at r_opt)", energy_text(r.at_r_opt),
           scientific(PaperNumbers::energy_r_opt) + " J");
  if (r.trajectory_optimum.ok || !r.trajectory_optimum.message.empty()) {
    o << row("E_Σ at the trajectory's own optimum",
             r.trajectory_optimum.ok ? scientific(r.trajectory_optimum.energy.total) + " J"
                                     : std::string("not found"),
             "- (the paper's conclusion)");
  }
  o << row("E_ΣOnline  (online from r_opt)", energy_text(r.online.energy),
           scientific(PaperNumbers::energy_online) + " J");
  o << row("saving r_min -> r_opt", known_percent(ran.saving_offline, r.saving_offline),
           percent(PaperNumbers::saving_offline));
  if (r.trajectory_optimum.ok) {
    o << row("saving r_opt -> trajectory optimum",
             known_percent(ran.saving_trajectory_optimum, r.saving_trajectory_optimum, 4), "");
  }
  if (!r.at_search_r_min.samples.empty()) {
    const double e = r.at_search_r_min.total;
    o << row("E_Σ at the search's r_min (not in B_r)",
             r.at_search_r_min.feasible ? scientific(e) + " J" : std::string("infeasible"), "");
    if (r.at_search_r_min.feasible && e > 0) {
      o << row("saving search r_min -> r_opt",
               known_percent(analysis::computed(r.at_r_opt), (e - r.at_r_opt.total) / e), "");
    }
  }
  o << row("saving offline -> online", known_percent(ran.saving_online, r.saving_online, 4),
           percent(PaperNumbers::saving_online, 4));
  o << "  E_OffM > E_Offline > E_Online: "
    << (!ran.ordering      ? "n/a"
        : r.ordering_holds ? "holds"
                           : "DOES NOT HOLD")
    << "\n\n";

  o << row("time", "ours", "paper (section VI, MATLAB, i7 2.7 GHz)");
  o << row("upper bounds r_max", known_seconds(ran.bounds, r.seconds.upper_bounds), "~2 min");
  o << row("bounds with every check", known_seconds(ran.bounds, r.seconds.bounds), "40-50 min");
  o << row("offline optimum", known_seconds(ran.offline, r.seconds.offline), "-");
  o << row("energies at r_min and r_opt", known_seconds(ran.fixed_energies, r.seconds.fixed_energies), "-");
  o << row("the trajectory's own optimum",
           known_seconds(ran.trajectory_optimum, r.seconds.trajectory_optimum), "-");
  o << row("online, per sample (median)", known_seconds(ran.online, r.seconds.online_sample_median),
           "30-40 ms per iteration");
  o << row("online, per sample (max)", known_seconds(ran.online, r.seconds.online_sample_max), "-");
  o << row("online, whole trajectory", known_seconds(ran.online, r.seconds.online), "-");
  o << row("whole report", seconds_text(r.seconds.total), "-");

  if (!r.complete()) o << "\nreport " << analysis::to_string(r.status) << ": " << r.message << '\n';
  if (!files.empty()) {
    o << "\nwritten:";
    for (const auto& f : files) o << ' ' << f.string();
    o << '\n';
  }
}

int run_report(const Arguments& args, Context& ctx) {
  const auto loaded = cell_from_arguments(args, ctx);
  if (!loaded || !has_parameters(*loaded, ctx, "report")) return kBadInput;
  const auto& cell = loaded->cell;
  const auto options = analysis_options_from_arguments(args, cell, ctx, "report", "--energy");
  if (!options) return kBadInput;
  const auto trajectory = trajectory_from_arguments(args, cell, ctx, "report");
  if (!trajectory) return kBadInput;
  const auto out = args.value("--out");
  if (std::string error; out && !model::replaceable_folder(*out, analysis::report_folder_kind(), &error)) {
    ctx.err << "cablecell report: --out: " << error << '\n';
    return kBadInput;
  }

  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const analysis::TrajectoryStudy report =
      analysis::study_trajectory(cell, loaded->base_dir, *trajectory, *options, progress);
  progress.finish();

  std::vector<std::filesystem::path> files;
  if (out && report.status != analysis::StudyStatus::BadInput) {
    std::string error;
    std::map<std::string, std::string> plots = analysis::report_plots(report);
    if (const SvgToPng& to_png = svg_to_png()) {
      std::map<std::string, std::string> images;
      for (const auto& [name, svg] : plots) {
        const std::string png_name = std::filesystem::path(name).replace_extension(".png").string();
        if (!to_png(svg, images[png_name], &error)) {
          ctx.err << "cablecell report: " << png_name << ": " << error << '\n';
          return kBadInput;
        }
      }
      plots.merge(images);
    }
    const auto contents = analysis::report_files(report, std::move(plots));
    if (!analysis::write_report_folder(contents, *out, &error)) {
      ctx.err << "cablecell report: --out: " << error << '\n';
      return kBadInput;
    }
    for (const auto& entry : contents) files.push_back(std::filesystem::path(*out) / entry.first);
  }

  if (report.status == analysis::StudyStatus::BadInput && !args.has("--json")) {
    ctx.err << "cablecell report: " << report.message << '\n';
    return kBadInput;
  }
  if (args.has("--json")) {
    nlohmann::json j = analysis::report_json(report);
    j["source"] = loaded->source;
    auto written = nlohmann::json::array();
    for (const auto& f : files) written.push_back(f.string());
    j["files"] = written;
    ctx.out << json_text(j) << '\n';
  } else {
    print_report(ctx.out, report, loaded->source, files);
  }
  switch (report.status) {
    case analysis::StudyStatus::Complete:
      return kOk;
    case analysis::StudyStatus::BadInput:
      if (args.has("--json")) ctx.err << "cablecell report: " << report.message << '\n';
      return kBadInput;
    case analysis::StudyStatus::Infeasible:
    case analysis::StudyStatus::Cancelled:
      return kInfeasible;
  }
  return kInfeasible;
}

}  // namespace

Command make_report_command() {
  return Command{
      "report",
      "CELL.json [--trajectory ID] [options]",
      "Reproduces the paper's section V: bounds B_r, the offline optimum r_opt, the energy along a "
      "trajectory "
      "with the configuration fixed at r_min, at r_opt and at the trajectory's own optimum in B_r and with "
      "online reconfiguration from r_opt, the "
      "saving rates and the time of each step, beside the paper's numbers. With --out it writes report.json, "
      "samples.csv (one row per sample) and the plots (trajectory, r(t), cumulative energy, power) as SVG, "
      "and as PNG in builds with the designer.",
      [] {
        std::vector<OptionSpec> options{example_option()};
        for (auto& o : report_option_specs("--energy")) options.push_back(std::move(o));
        options.push_back(
            {"--out", "DIR",
             "write report.json, samples.csv and the plots (SVG; PNG too with the designer) into DIR"});
        options.push_back({"--progress", "", "draw a progress bar on stderr"});
        options.push_back({"--json", "", "print JSON (fields in docs/cli.md)"});
        return options;
      }(),
      0,
      1,
      run_report,
      {{"--mode", "--energy"}},
      {{kOk, "every step ran and every sample is feasible in all three cases"},
       {kInfeasible, "no certified bounds or optimum, or a trajectory sample is infeasible"},
       {kBadInput, "a bad cell, trajectory or option value, a folder that cannot be written, or bad usage"}}};
}

}  // namespace cablecell::cli
