// `cablecell report`: the paper's section V end to end (bounds, offline optimum, energies at
// r_min and r_opt, online reconfiguration) printed beside the paper's numbers.
#include "cablecell/compute/report.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_progress.hpp"

#include <charconv>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace cablecell::cli {
namespace {

using compute::PaperNumbers;

std::optional<compute::EnergyMode> energy_mode_from_arguments(const Arguments& args, const model::Cell& cell,
                                                              Context& ctx) {
  const auto text = args.value("--mode");
  if (!text) return cell.analysis.energy_mode;
  if (*text == "absolute") return compute::EnergyMode::Absolute;
  if (*text == "motoring") return compute::EnergyMode::Motoring;
  if (*text == "regenerative") return compute::EnergyMode::Regenerative;
  ctx.err << "cablecell report: --mode: '" << *text << "' is not absolute, motoring or regenerative\n";
  return std::nullopt;
}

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

std::string row(const std::string& what, const std::string& ours, const std::string& paper) {
  std::string line = "  " + what;
  if (line.size() < 40) line.resize(40, ' ');
  std::string o = ours;
  if (o.size() < 18) o.insert(0, 18 - o.size(), ' ');
  return line + o + "    " + paper + "\n";
}

void print_report(std::ostream& o, const compute::PaperReport& r, const std::string& source,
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
    }
    o << '\n';
  }

  o << row("", "ours", "paper (section V.B)");
  o << row("E_ΣOffM    (fixed at r_min)", scientific(r.at_r_min.total) + " J",
           scientific(PaperNumbers::energy_r_min) + " J");
  o << row("E_ΣOffline (fixed at r_opt)", scientific(r.at_r_opt.total) + " J",
           scientific(PaperNumbers::energy_r_opt) + " J");
  o << row("E_ΣOnline  (online from r_opt)", scientific(r.online.energy.total) + " J",
           scientific(PaperNumbers::energy_online) + " J");
  o << row("saving r_min -> r_opt", percent(r.saving_offline), percent(PaperNumbers::saving_offline));
  if (!r.at_search_r_min.samples.empty()) {
    const double e = r.at_search_r_min.total;
    o << row("E_Σ at the search's r_min (not in B_r)",
             r.at_search_r_min.feasible ? scientific(e) + " J" : std::string("infeasible"), "");
    if (r.at_search_r_min.feasible && e > 0) {
      o << row("saving search r_min -> r_opt", percent((e - r.at_r_opt.total) / e), "");
    }
  }
  o << row("saving offline -> online", percent(r.saving_online, 4), percent(PaperNumbers::saving_online, 4));
  o << "  E_OffM > E_Offline > E_Online: " << (r.ordering_holds ? "holds" : "DOES NOT HOLD") << "\n\n";

  o << row("time", "ours", "paper (section VI, MATLAB, i7 2.7 GHz)");
  o << row("upper bounds r_max", seconds_text(r.seconds.upper_bounds), "~2 min");
  o << row("bounds with every check", seconds_text(r.seconds.bounds), "40-50 min");
  o << row("offline optimum", seconds_text(r.seconds.offline), "-");
  o << row("energies at r_min and r_opt", seconds_text(r.seconds.fixed_energies), "-");
  o << row("online, per sample (median)", seconds_text(r.seconds.online_sample_median),
           "30-40 ms per iteration");
  o << row("online, per sample (max)", seconds_text(r.seconds.online_sample_max), "-");
  o << row("online, whole trajectory", seconds_text(r.seconds.online), "-");
  o << row("whole report", seconds_text(r.seconds.total), "-");

  if (!r.complete()) o << "\nreport " << compute::to_string(r.status) << ": " << r.message << '\n';
  if (!files.empty()) {
    o << "\nwritten:";
    for (const auto& f : files) o << ' ' << f.string();
    o << '\n';
  }
}

int run_report(const Arguments& args, Context& ctx) {
  const auto loaded = cell_from_arguments(args, ctx);
  if (!loaded) return kBadInput;
  const auto& cell = loaded->cell;
  const auto cable_model = cable_model_from_arguments(args, cell, ctx);
  if (!cable_model) return kBadInput;
  const auto mode = energy_mode_from_arguments(args, cell, ctx);
  if (!mode) return kBadInput;

  compute::ReportOptions options = compute::report_options(cell);
  options.cable_model = *cable_model;
  options.bounds.cable_model = *cable_model;
  options.offline.cable_model = *cable_model;
  options.mode = *mode;
  if (const auto text = args.value("--iterations")) {
    int n = 0;
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), n);
    if (ec != std::errc() || ptr != text->data() + text->size() || n < 1 || n > 1000) {
      ctx.err << "cablecell report: --iterations: '" << *text << "' is not a whole number in 1..1000\n";
      return kBadInput;
    }
    options.online_iterations = n;
  }
  if (const auto text = args.value("--step")) {
    const auto v = parse_numbers("--step", *text, 1, ctx);
    if (!v) return kBadInput;
    if (!((*v)[0] > 0)) {
      ctx.err << "cablecell report: --step: '" << *text << "' must be > 0 (m)\n";
      return kBadInput;
    }
    options.online_step = (*v)[0];
  }
  const std::string trajectory = args.value("--trajectory").value_or("");
  if (!trajectory.empty() && cell.find_trajectory(trajectory) == nullptr) {
    ctx.err << "cablecell report: --trajectory: no trajectory '" << trajectory << "' in the cell; it has:";
    for (const auto& t : cell.trajectories) ctx.err << ' ' << t.id;
    ctx.err << '\n';
    return kBadInput;
  }

  TerminalProgress progress(ctx.err, args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const compute::PaperReport report =
      compute::run_report(cell, loaded->base_dir, trajectory, options, progress);
  progress.finish();

  std::vector<std::filesystem::path> files;
  if (const auto out = args.value("--out"); out && report.status != compute::ReportStatus::BadInput) {
    std::string error;
    files = compute::write_report_files(report, *out, &error);
    if (!error.empty()) {
      ctx.err << "cablecell report: --out: " << error << '\n';
      return kBadInput;
    }
  }

  if (args.has("--json")) {
    nlohmann::json j = compute::report_json(report);
    j["source"] = loaded->source;
    auto written = nlohmann::json::array();
    for (const auto& f : files) written.push_back(f.string());
    j["files"] = written;
    ctx.out << j.dump(2) << '\n';
  } else {
    print_report(ctx.out, report, loaded->source, files);
  }
  switch (report.status) {
    case compute::ReportStatus::Complete:
      return kOk;
    case compute::ReportStatus::BadInput:
      if (args.has("--json")) ctx.err << "cablecell report: " << report.message << '\n';
      return kBadInput;
    case compute::ReportStatus::Infeasible:
    case compute::ReportStatus::Cancelled:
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
      "with the configuration fixed at r_min and at r_opt and with online reconfiguration from r_opt, the "
      "two "
      "saving rates and the time of each step, beside the paper's numbers. With --out it writes report.json, "
      "samples.csv (one row per sample) and SVG plots (trajectory, r(t), cumulative energy, power).",
      {example_option(),
       {"--trajectory", "ID", "the trajectory to follow; default: the cell's first"},
       {"--model", "straight|hefty|catenary", "cable model; default: the cell's"},
       {"--mode", "absolute|motoring|regenerative", "how energy is counted; default: the cell's"},
       {"--iterations", "N", "LBFGS iterations per online sample; default: the cell's"},
       {"--step", "DR", "online step Δr per sample (m); default: the cell's"},
       {"--out", "DIR", "write report.json, samples.csv and the SVG plots into DIR"},
       {"--progress", "", "draw a progress bar on stderr"},
       {"--json", "", "print JSON (fields in docs/cli.md)"}},
      0,
      1,
      run_report};
}

}  // namespace cablecell::cli
