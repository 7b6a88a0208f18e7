// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/feasibility_map.hpp"

#include "cablecell/analysis/csv.hpp"
#include "cablecell/analysis/svg_plot.hpp"
#include "cablecell/model/names.hpp"

#include "svg_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

namespace cablecell::analysis {

const char* to_string(FixedSource source) {
  switch (source) {
    case FixedSource::Given:
      return "given";
    case FixedSource::CertifiedBox:
      return "certified-box-centre";
    case FixedSource::SearchBox:
      return "search-box-centre";
    case FixedSource::ParameterRange:
      return "parameter-range-centre";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

compute::MapOptions map_options(const MapSettings& s) {
  compute::MapOptions o;
  o.cable_model = s.cable_model;
  o.check_interference = s.check_interference;
  return o;
}

}  // namespace

MapContext map_context(const Workcell& workcell, const MapSettings& settings, compute::ProgressSink& progress,
                       std::stop_token stop) {
  MapContext c;
  c.cable_model = settings.cable_model;
  c.check_interference = settings.check_interference;
  const compute::CellGeometry& g = workcell.geometry();
  const int p = g.parameter_count();
  if (settings.with_bounds) {
    AnalysisOptions options = workcell.options();
    options.set_cable_model(settings.cable_model);
    options.bounds = settings.bounds;
    options.bounds.cable_model = settings.cable_model;
    options.offline = settings.offline;
    options.offline.cable_model = settings.cable_model;
    const OfflineStudy study = find_offline_optimum(workcell, options, progress, stop);
    c.searched = true;
    c.bounds = study.bounds;
    c.offline = study.offline;
  }
  c.fixed = compute::ParameterVector(p);
  c.fixed_source.resize(static_cast<std::size_t>(p));
  const bool certified = c.searched && c.bounds.certified();
  const bool reached = c.searched && c.bounds.status != compute::BoundsStatus::NoFeasiblePoint &&
                       c.bounds.search_lower.size() == p && c.bounds.search_upper.size() == p;
  for (int k = 0; k < p; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    if (ku < settings.fixed.size() && settings.fixed[ku]) {
      c.fixed[k] = *settings.fixed[ku];
      c.fixed_source[ku] = FixedSource::Given;
    } else if (certified) {
      c.fixed[k] = 0.5 * (c.bounds.lower[k] + c.bounds.upper[k]);
      c.fixed_source[ku] = FixedSource::CertifiedBox;
    } else if (reached) {
      c.fixed[k] = 0.5 * (c.bounds.search_lower[k] + c.bounds.search_upper[k]);
      c.fixed_source[ku] = FixedSource::SearchBox;
    } else {
      c.fixed[k] = 0.5 * (g.lower()[k] + g.upper()[k]);
      c.fixed_source[ku] = FixedSource::ParameterRange;
    }
  }
  return c;
}

MapStudy map_feasible_region(const Workcell& workcell, const MapSettings& settings, compute::MapAxis x,
                             compute::MapAxis y, compute::ProgressSink& progress, std::stop_token stop) {
  MapStudy study;
  study.context = map_context(workcell, settings, progress, stop);
  const compute::CellGeometry& g = workcell.geometry();
  for (compute::MapAxis* a : {&x, &y}) {
    if (a->lower > a->upper && a->parameter >= 0 && a->parameter < g.parameter_count()) {
      a->lower = g.lower()[a->parameter];
      a->upper = g.upper()[a->parameter];
    }
  }
  const auto t0 = Clock::now();
  study.map = compute::feasibility_map(workcell.evaluator(), study.context.fixed, x, y, map_options(settings),
                                       progress, stop);
  study.seconds = seconds_since(t0);
  return study;
}

ProfileStudy profile_feasible_region(const Workcell& workcell, const MapSettings& settings,
                                     const std::vector<std::optional<double>>& from,
                                     const compute::ParameterVector& direction, double t_lower,
                                     double t_upper, int samples, compute::ProgressSink& progress,
                                     std::stop_token stop) {
  ProfileStudy study;
  MapSettings s = settings;
  s.fixed = from;
  study.context = map_context(workcell, s, progress, stop);
  const compute::CellGeometry& g = workcell.geometry();
  if (t_lower > t_upper) {
    const auto [lo, hi] = compute::line_span_in_box(study.context.fixed, direction, g.lower(), g.upper());
    t_lower = lo;
    t_upper = hi;
  }
  const auto t0 = Clock::now();
  study.profile = compute::feasibility_profile(workcell.evaluator(), study.context.fixed, direction, t_lower,
                                               t_upper, samples, map_options(settings), progress, stop);
  study.seconds = seconds_since(t0);
  return study;
}

// ------------------------------------------------------------------------------------ writers

namespace {

const std::string& parameter_id(const model::Cell& cell, int k) {
  return cell.parameters[static_cast<std::size_t>(k)].id;
}

std::string cable_id(const model::Cell& cell, int i) {
  if (i < 0 || static_cast<std::size_t>(i) >= cell.cables.size()) return "";
  return cell.cables[static_cast<std::size_t>(i)].id;
}

std::string obstacle_id(const model::Cell& cell, int k) {
  if (k < 0 || static_cast<std::size_t>(k) >= cell.building.obstacles.size()) return "";
  return cell.building.obstacles[static_cast<std::size_t>(k)].id;
}

// The two sides of a contact in words: the cable or platform, then the other cable, obstacle,
// platform or building.
std::pair<std::string, std::string> contact_sides(const model::Cell& cell, const compute::Contact& c) {
  switch (c.kind) {
    case compute::ContactKind::CableCable:
      return {cable_id(cell, c.first), cable_id(cell, c.second)};
    case compute::ContactKind::CablePlatform:
      return {cable_id(cell, c.first), "platform"};
    case compute::ContactKind::CableObstacle:
      return {cable_id(cell, c.first), obstacle_id(cell, c.second)};
    case compute::ContactKind::PlatformObstacle:
      return {"platform", obstacle_id(cell, c.second)};
    case compute::ContactKind::PlatformOutside:
      return {"platform", "building"};
  }
  return {"", ""};
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

nlohmann::json parameters_json(const model::Cell& cell, const compute::ParameterVector& r) {
  auto j = nlohmann::json::object();
  for (Eigen::Index k = 0; k < r.size(); ++k) j[parameter_id(cell, static_cast<int>(k))] = r[k];
  return j;
}

nlohmann::json binding_json(const model::Cell& cell, const compute::WorstCase& w) {
  nlohmann::json b;
  b["kind"] = compute::to_string(w.binding);
  switch (w.binding) {
    case compute::BindingKind::TensionLower:
    case compute::BindingKind::TensionUpper:
      b["cable"] = cable_id(cell, w.cable);
      b["pose"] = w.tension_pose;
      b["motion"] = w.tension_motion;
      break;
    case compute::BindingKind::RankDeficient:
      b["pose"] = w.tension_pose;
      break;
    case compute::BindingKind::Interference: {
      const auto [first, second] = contact_sides(cell, w.closest);
      b["contact"] = compute::to_string(w.closest.kind);
      b["first"] = first;
      b["second"] = second;
      b["pose"] = w.clearance_pose;
      break;
    }
    case compute::BindingKind::None:
      break;
  }
  return b;
}

nlohmann::json context_json(const model::Cell& cell, const MapContext& c) {
  nlohmann::json j;
  j["model"] = model::to_string(c.cable_model);
  j["interference_checked"] = c.check_interference;
  j["fixed"] = parameters_json(cell, c.fixed);
  auto sources = nlohmann::json::object();
  for (std::size_t k = 0; k < c.fixed_source.size(); ++k)
    sources[parameter_id(cell, static_cast<int>(k))] = to_string(c.fixed_source[k]);
  j["fixed_source"] = sources;
  if (c.searched) {
    nlohmann::json b;
    b["status"] = compute::to_string(c.bounds.status);
    b["certified"] = c.bounds.certified();
    if (c.bounds.status != compute::BoundsStatus::NoFeasiblePoint) {
      b["r_min"] = parameters_json(cell, c.bounds.lower);
      b["r_max"] = parameters_json(cell, c.bounds.upper);
      b["search_r_min"] = parameters_json(cell, c.bounds.search_lower);
      b["search_r_max"] = parameters_json(cell, c.bounds.search_upper);
    }
    j["bounds"] = b;
    if (c.offline.ok) j["r_opt"] = parameters_json(cell, c.offline.r_opt);
  }
  return j;
}

nlohmann::json cases_json(const compute::PerformanceCases& cases) {
  const double deg = 180.0 / std::numbers::pi;
  auto poses = nlohmann::json::array();
  for (const compute::Pose& p : cases.poses) {
    poses.push_back({{"position", {p.position.x(), p.position.y(), p.position.z()}},
                     {"angles_deg", {p.angles.x() * deg, p.angles.y() * deg, p.angles.z() * deg}}});
  }
  auto motions = nlohmann::json::array();
  for (const compute::Motion& m : cases.motions) {
    motions.push_back(
        {{"acceleration", {m.acceleration.x(), m.acceleration.y(), m.acceleration.z()}},
         {"angular_acceleration",
          {m.angular_acceleration.x(), m.angular_acceleration.y(), m.angular_acceleration.z()}}});
  }
  return {{"poses", poses}, {"motions", motions}};
}

std::size_t feasible_count(const std::vector<compute::WorstCase>& points) {
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const compute::WorstCase& w) { return w.feasible(); }));
}

// The columns every map and profile row ends with.
constexpr const char* kCsvTail =
    "tension_margin_N,clearance_m,feasible,binding,cable,tension_pose,tension_motion,contact,contact_first,"
    "contact_second,contact_pose,tension_failures,interference_failures\n";

void csv_tail(std::ostringstream& o, const model::Cell& cell, const compute::WorstCase& w) {
  const bool tension = w.tension_pose >= 0 && std::isfinite(w.tension_margin);
  const bool contact = std::isfinite(w.clearance) && w.clearance_pose >= 0;
  const auto [first, second] =
      contact ? contact_sides(cell, w.closest) : std::pair<std::string, std::string>{};
  o << csv_number(w.evaluated ? w.tension_margin : std::nan("")) << ','
    << csv_number(w.evaluated && std::isfinite(w.clearance) ? w.clearance : std::nan("")) << ','
    << (w.feasible() ? 1 : 0) << ',' << compute::to_string(w.binding) << ','
    << csv_field(tension ? cable_id(cell, w.cable) : std::string()) << ','
    << (w.tension_pose >= 0 ? std::to_string(w.tension_pose) : "") << ','
    << (w.tension_motion >= 0 ? std::to_string(w.tension_motion) : "") << ','
    << (contact ? compute::to_string(w.closest.kind) : "") << ',' << csv_field(first) << ','
    << csv_field(second) << ',' << (contact ? std::to_string(w.clearance_pose) : "") << ','
    << w.tension_failures << ',' << w.interference_failures << '\n';
}

}  // namespace

std::string binding_text(const model::Cell& cell, const compute::WorstCase& w) {
  switch (w.binding) {
    case compute::BindingKind::TensionLower:
      return cable_id(cell, w.cable) + " lower limit";
    case compute::BindingKind::TensionUpper:
      return cable_id(cell, w.cable) + " upper limit";
    case compute::BindingKind::RankDeficient:
      return "rank-deficient wrench matrix";
    case compute::BindingKind::Interference: {
      const auto [first, second] = contact_sides(cell, w.closest);
      return first + " / " + second + " (" + compute::to_string(w.closest.kind) + ")";
    }
    case compute::BindingKind::None:
      return "not evaluated";
  }
  return "?";
}

nlohmann::json map_json(const model::Cell& cell, const MapStudy& study) {
  const compute::FeasibilityMap& m = study.map;
  nlohmann::json j;
  j["format"] = kMapFormat;
  j["version"] = kMapVersion;
  j["kind"] = "grid";
  j["parameters"] = {parameter_id(cell, m.x.parameter), parameter_id(cell, m.y.parameter)};
  auto axes = nlohmann::json::array();
  for (const compute::MapAxis* a : {&m.x, &m.y}) {
    std::vector<double> values;
    for (int i = 0; i < a->samples; ++i) values.push_back(a->value(i));
    axes.push_back({{"parameter", parameter_id(cell, a->parameter)},
                    {"lower_m", a->lower},
                    {"upper_m", a->upper},
                    {"samples", a->samples},
                    {"values_m", values}});
  }
  j["axes"] = axes;
  j.update(context_json(cell, study.context));
  j["fixed"].erase(parameter_id(cell, m.x.parameter));
  j["fixed"].erase(parameter_id(cell, m.y.parameter));
  j["fixed_source"].erase(parameter_id(cell, m.x.parameter));
  j["fixed_source"].erase(parameter_id(cell, m.y.parameter));
  auto margin = nlohmann::json::array();
  auto clearance = nlohmann::json::array();
  auto feasible = nlohmann::json::array();
  auto binding = nlohmann::json::array();
  for (int row = 0; row < m.y.samples; ++row) {
    auto mr = nlohmann::json::array(), cr = nlohmann::json::array(), fr = nlohmann::json::array(),
         br = nlohmann::json::array();
    for (int i = 0; i < m.x.samples; ++i) {
      const compute::WorstCase& w = m.at(i, row);
      mr.push_back(w.evaluated ? number_or_null(w.tension_margin) : nlohmann::json());
      cr.push_back(w.evaluated ? number_or_null(w.clearance) : nlohmann::json());
      fr.push_back(w.feasible());
      br.push_back(binding_json(cell, w));
    }
    margin.push_back(mr);
    clearance.push_back(cr);
    feasible.push_back(fr);
    binding.push_back(br);
  }
  j["grid_order"] = "rows along the second parameter, columns along the first: [j][i]";
  j["tension_margin_N"] = margin;
  j["clearance_m"] = clearance;
  j["feasible"] = feasible;
  j["binding"] = binding;
  j["points"] = m.points.size();
  j["feasible_points"] = feasible_count(m.points);
  j["complete"] = m.complete;
  j["seconds"] = study.seconds;
  j["performance_set"] = cases_json(compute::discretise(cell.performance));
  return j;
}

std::string map_csv(const model::Cell& cell, const MapStudy& study) {
  const compute::FeasibilityMap& m = study.map;
  std::ostringstream o;
  o << csv_field(parameter_id(cell, m.x.parameter) + "_m") << ','
    << csv_field(parameter_id(cell, m.y.parameter) + "_m") << ',' << kCsvTail;
  for (int j = 0; j < m.y.samples; ++j) {
    for (int i = 0; i < m.x.samples; ++i) {
      o << csv_number(m.x.value(i)) << ',' << csv_number(m.y.value(j)) << ',';
      csv_tail(o, cell, m.at(i, j));
    }
  }
  return o.str();
}

nlohmann::json profile_json(const model::Cell& cell, const ProfileStudy& study) {
  const compute::FeasibilityProfile& p = study.profile;
  nlohmann::json j;
  j["format"] = kMapFormat;
  j["version"] = kMapVersion;
  j["kind"] = "profile";
  j.update(context_json(cell, study.context));
  j["from"] = parameters_json(cell, p.from);
  j.erase("fixed");
  j["from_source"] = j["fixed_source"];
  j.erase("fixed_source");
  j["direction"] = parameters_json(cell, p.direction);
  j["t_m"] = p.t;
  auto margin = nlohmann::json::array(), clearance = nlohmann::json::array(),
       feasible = nlohmann::json::array(), binding = nlohmann::json::array(), r = nlohmann::json::array();
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    const compute::WorstCase& w = p.points[k];
    r.push_back(parameters_json(cell, p.configuration(k)));
    margin.push_back(w.evaluated ? number_or_null(w.tension_margin) : nlohmann::json());
    clearance.push_back(w.evaluated ? number_or_null(w.clearance) : nlohmann::json());
    feasible.push_back(w.feasible());
    binding.push_back(binding_json(cell, w));
  }
  j["r_m"] = r;
  j["tension_margin_N"] = margin;
  j["clearance_m"] = clearance;
  j["feasible"] = feasible;
  j["binding"] = binding;
  j["points"] = p.points.size();
  j["feasible_points"] = feasible_count(p.points);
  j["complete"] = p.complete;
  j["seconds"] = study.seconds;
  j["performance_set"] = cases_json(compute::discretise(cell.performance));
  return j;
}

std::string profile_csv(const model::Cell& cell, const ProfileStudy& study) {
  const compute::FeasibilityProfile& p = study.profile;
  std::ostringstream o;
  o << "t_m";
  for (const auto& parameter : cell.parameters) o << ',' << csv_field(parameter.id + "_m");
  o << ',' << kCsvTail;
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    o << csv_number(p.t[k]);
    const compute::ParameterVector r = p.configuration(k);
    for (Eigen::Index i = 0; i < r.size(); ++i) o << ',' << csv_number(r[i]);
    o << ',';
    csv_tail(o, cell, p.points[k]);
  }
  return o.str();
}

// ---------------------------------------------------------------------------------- heat map

namespace {

using detail::xml_escape;
std::string px(double v) { return detail::svg_number(v); }

std::string rgb(double r, double g, double b) {
  char buffer[16];
  auto c = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c(r), c(g), c(b));
  return buffer;
}

// Feasible margins from pale to deep green, infeasible ones from pale to deep red, each on its
// own scale so that both sides keep their gradient.
std::string margin_colour(double margin, double best, double worst) {
  if (margin >= 0) {
    const double t = best > 0 ? std::clamp(margin / best, 0.0, 1.0) : 0.0;
    return rgb(0.85 - 0.75 * t, 0.95 - 0.55 * t, 0.85 - 0.70 * t);
  }
  const double t = worst < 0 ? std::clamp(margin / worst, 0.0, 1.0) : 1.0;
  return rgb(0.99 - 0.35 * t, 0.85 - 0.80 * t, 0.82 - 0.78 * t);
}

}  // namespace

std::string map_svg(const model::Cell& cell, const MapStudy& study) {
  const compute::FeasibilityMap& m = study.map;
  const MapContext& c = study.context;
  const int width = 900, height = 760;
  const double left = 80, right = 200, top = 50, bottom = 110;
  const double x0 = left, x1 = width - right, y0 = top, y1 = height - bottom;
  const auto xt = nice_ticks(std::min(m.x.lower, m.x.upper), std::max(m.x.lower, m.x.upper));
  const auto yt = nice_ticks(std::min(m.y.lower, m.y.upper), std::max(m.y.lower, m.y.upper));
  const double xa = xt.front(), xb = xt.back(), ya = yt.front(), yb = yt.back();
  auto sx = [&](double v) { return x0 + (v - xa) / (xb - xa) * (x1 - x0); };
  auto sy = [&](double v) { return y1 - (v - ya) / (yb - ya) * (y1 - y0); };
  const double dx = (m.x.upper - m.x.lower) / (m.x.samples - 1);
  const double dy = (m.y.upper - m.y.lower) / (m.y.samples - 1);

  double best = 0, worst = 0;
  for (const compute::WorstCase& w : m.points) {
    if (!w.evaluated || !std::isfinite(w.tension_margin)) continue;
    best = std::max(best, w.tension_margin);
    worst = std::min(worst, w.tension_margin);
  }

  const std::string& xid = parameter_id(cell, m.x.parameter);
  const std::string& yid = parameter_id(cell, m.y.parameter);
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << ' ' << height
    << "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << px((x0 + x1) / 2) << "\" y=\"28\" font-size=\"16\" text-anchor=\"middle\">"
    << xml_escape("Worst-case tension margin over the performance set, " + xid + " × " + yid) << "</text>\n";
  s << "<defs><clipPath id=\"plot\"><rect x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\""
    << px(x1 - x0) << "\" height=\"" << px(y1 - y0) << "\"/></clipPath>\n"
    << "<pattern id=\"interference\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
       "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#555555\"/>"
       "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#bbbbbb\" stroke-width=\"2\"/></pattern></defs>\n";
  s << "<g clip-path=\"url(#plot)\">\n";
  for (int j = 0; j < m.y.samples; ++j) {
    for (int i = 0; i < m.x.samples; ++i) {
      const compute::WorstCase& w = m.at(i, j);
      std::string fill;
      if (!w.evaluated) {
        fill = "#ffffff";
      } else if (w.interference_failures > 0) {
        fill = "url(#interference)";
      } else if (!std::isfinite(w.tension_margin)) {
        fill = "#000000";
      } else {
        fill = margin_colour(w.tension_margin, best, worst);
      }
      const double cx = m.x.value(i), cy = m.y.value(j);
      const double ax = sx(cx - dx / 2), bx = sx(cx + dx / 2), ay = sy(cy + dy / 2), by = sy(cy - dy / 2);
      s << "<rect x=\"" << px(ax) << "\" y=\"" << px(ay) << "\" width=\"" << px(bx - ax + 0.3)
        << "\" height=\"" << px(by - ay + 0.3) << "\" fill=\"" << fill << "\"/>\n";
    }
  }
  auto box = [&](const compute::ParameterVector& lo, const compute::ParameterVector& hi, const char* stroke,
                 const char* dash, const char* name) {
    const double ax = sx(lo[m.x.parameter]), bx = sx(hi[m.x.parameter]);
    const double ay = sy(hi[m.y.parameter]), by = sy(lo[m.y.parameter]);
    s << "<rect class=\"" << name << "\" x=\"" << px(ax) << "\" y=\"" << px(ay) << "\" width=\""
      << px(bx - ax) << "\" height=\"" << px(by - ay) << "\" fill=\"none\" stroke=\"" << stroke
      << "\" stroke-width=\"2.5\""
      << (dash[0] != '\0' ? std::string(" stroke-dasharray=\"") + dash + "\"" : std::string()) << "/>\n";
  };
  const bool reached = c.searched && c.bounds.status != compute::BoundsStatus::NoFeasiblePoint &&
                       c.bounds.search_lower.size() == m.fixed.size();
  if (reached) box(c.bounds.search_lower, c.bounds.search_upper, "#1f3fbf", "8 5", "search-box");
  if (c.searched && c.bounds.certified()) box(c.bounds.lower, c.bounds.upper, "#000000", "", "certified-box");
  if (c.searched && c.offline.ok) {
    const double ox = sx(c.offline.r_opt[m.x.parameter]), oy = sy(c.offline.r_opt[m.y.parameter]);
    s << "<g class=\"r-opt\" stroke=\"#ff7f0e\" stroke-width=\"3\"><line x1=\"" << px(ox - 8) << "\" y1=\""
      << px(oy - 8) << "\" x2=\"" << px(ox + 8) << "\" y2=\"" << px(oy + 8) << "\"/><line x1=\"" << px(ox - 8)
      << "\" y1=\"" << px(oy + 8) << "\" x2=\"" << px(ox + 8) << "\" y2=\"" << px(oy - 8) << "\"/></g>\n";
  }
  s << "</g>\n";

  // Axes and ticks.
  s << "<rect x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\"" << px(x1 - x0) << "\" height=\""
    << px(y1 - y0) << "\" fill=\"none\" stroke=\"#333333\"/>\n";
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1, ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (const double t : xt) {
    s << "<line x1=\"" << px(sx(t)) << "\" y1=\"" << px(y1) << "\" x2=\"" << px(sx(t)) << "\" y2=\""
      << px(y1 + 5) << "\" stroke=\"#333333\"/><text x=\"" << px(sx(t)) << "\" y=\"" << px(y1 + 20)
      << "\" font-size=\"12\" text-anchor=\"middle\">" << tick_label(t, xs) << "</text>\n";
  }
  for (const double t : yt) {
    s << "<line x1=\"" << px(x0 - 5) << "\" y1=\"" << px(sy(t)) << "\" x2=\"" << px(x0) << "\" y2=\""
      << px(sy(t)) << "\" stroke=\"#333333\"/><text x=\"" << px(x0 - 8) << "\" y=\"" << px(sy(t) + 4)
      << "\" font-size=\"12\" text-anchor=\"end\">" << tick_label(t, ys) << "</text>\n";
  }
  s << "<text x=\"" << px((x0 + x1) / 2) << "\" y=\"" << px(y1 + 42)
    << "\" font-size=\"14\" text-anchor=\"middle\">" << xml_escape(xid + " (m)") << "</text>\n";
  s << "<text transform=\"translate(24," << px((y0 + y1) / 2) << ") rotate(-90)\" font-size=\"14\" "
    << "text-anchor=\"middle\">" << xml_escape(yid + " (m)") << "</text>\n";

  // The fixed values.
  std::ostringstream fixed;
  fixed << "other parameters:";
  bool any = false;
  for (Eigen::Index k = 0; k < m.fixed.size(); ++k) {
    if (k == m.x.parameter || k == m.y.parameter) continue;
    char value[32];
    std::snprintf(value, sizeof value, "%.4g", m.fixed[k]);
    fixed << ' ' << parameter_id(cell, static_cast<int>(k)) << " = " << value << " m";
    any = true;
  }
  if (!any) fixed << " none";
  s << "<text x=\"" << px(x0) << "\" y=\"" << px(y1 + 70) << "\" font-size=\"12\">" << xml_escape(fixed.str())
    << "</text>\n";
  s << "<text x=\"" << px(x0) << "\" y=\"" << px(y1 + 88) << "\" font-size=\"12\">"
    << xml_escape(std::to_string(feasible_count(m.points)) + " of " + std::to_string(m.points.size()) +
                  " points feasible; cable model " + model::to_string(c.cable_model) +
                  (c.check_interference ? "" : "; interference not checked"))
    << "</text>\n";

  // Colour bar and legend.
  const double bx0 = x1 + 30, bw = 22, bar_top = y0 + 10, bar_bottom = y0 + 290;
  // Two halves of equal height, feasible above and infeasible below: each side has its own scale.
  const int steps = 40;
  const double hi = best > 0 ? best : 1, lo = worst < 0 ? worst : -1;
  const double middle = 0.5 * (bar_top + bar_bottom), half = 0.5 * (bar_bottom - bar_top);
  for (int k = 0; k < steps; ++k) {
    const double u = (k + 0.5) / (steps / 2);  // 0 at the top, 1 in the middle, 2 at the bottom
    const double v = u < 1 ? hi * (1 - u) : lo * (u - 1);
    const double ya0 = bar_top + (bar_bottom - bar_top) * k / steps;
    s << "<rect x=\"" << px(bx0) << "\" y=\"" << px(ya0) << "\" width=\"" << px(bw) << "\" height=\""
      << px((bar_bottom - bar_top) / steps + 0.3) << "\" fill=\"" << margin_colour(v, best, worst)
      << "\"/>\n";
  }
  for (const auto& [v, y] : {std::pair{hi, bar_top}, std::pair{0.0, middle}, std::pair{lo, middle + half}}) {
    char label[32];
    std::snprintf(label, sizeof label, "%.3g kN", v / 1000);
    s << "<text x=\"" << px(bx0 + bw + 6) << "\" y=\"" << px(y + 4) << "\" font-size=\"12\">" << label
      << "</text>\n";
  }
  s << "<text x=\"" << px(bx0) << "\" y=\"" << px(bar_top - 8)
    << "\" font-size=\"12\">tension margin</text>\n";
  double ly = bar_bottom + 30;
  auto legend = [&](const std::string& swatch, const std::string& text) {
    s << swatch << "<text x=\"" << px(bx0 + 30) << "\" y=\"" << px(ly + 4) << "\" font-size=\"12\">"
      << xml_escape(text) << "</text>\n";
    ly += 22;
  };
  legend("<rect x=\"" + px(bx0) + "\" y=\"" + px(ly - 7) +
             "\" width=\"22\" height=\"14\" fill=\"url(#interference)\"/>",
         "interference");
  if (reached)
    legend("<line x1=\"" + px(bx0) + "\" y1=\"" + px(ly) + "\" x2=\"" + px(bx0 + 22) + "\" y2=\"" + px(ly) +
               "\" stroke=\"#1f3fbf\" stroke-width=\"2.5\" stroke-dasharray=\"8 5\"/>",
           "search box (eq. 8)");
  if (c.searched && c.bounds.certified())
    legend("<line x1=\"" + px(bx0) + "\" y1=\"" + px(ly) + "\" x2=\"" + px(bx0 + 22) + "\" y2=\"" + px(ly) +
               "\" stroke=\"#000000\" stroke-width=\"2.5\"/>",
           "certified box");
  if (c.searched && c.offline.ok)
    legend("<line x1=\"" + px(bx0 + 5) + "\" y1=\"" + px(ly - 6) + "\" x2=\"" + px(bx0 + 17) + "\" y2=\"" +
               px(ly + 6) + "\" stroke=\"#ff7f0e\" stroke-width=\"3\"/><line x1=\"" + px(bx0 + 5) +
               "\" y1=\"" + px(ly + 6) + "\" x2=\"" + px(bx0 + 17) + "\" y2=\"" + px(ly - 6) +
               "\" stroke=\"#ff7f0e\" stroke-width=\"3\"/>",
           "r_opt");
  s << "</svg>\n";
  return s.str();
}

std::string profile_svg(const model::Cell& cell, const ProfileStudy& study) {
  const compute::FeasibilityProfile& p = study.profile;
  LinePlot margin, clearance;
  std::ostringstream direction;
  direction << "t along (";
  for (Eigen::Index k = 0; k < p.direction.size(); ++k) {
    char v[32];
    std::snprintf(v, sizeof v, "%.3g", p.direction[k]);
    direction << (k ? ", " : "") << parameter_id(cell, static_cast<int>(k)) << " " << v;
  }
  direction << ") (m)";
  margin.title = "Worst-case tension margin along the profile";
  margin.x_label = direction.str();
  margin.y_label = "tension margin (kN)";
  clearance.title = "Smallest clearance along the profile";
  clearance.x_label = direction.str();
  clearance.y_label = "clearance (mm)";
  PlotSeries m{"tension margin", {}, {}, "#2ca02c", false};
  PlotSeries c{"clearance", {}, {}, "#1f77b4", false};
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    const compute::WorstCase& w = p.points[k];
    m.x.push_back(p.t[k]);
    m.y.push_back(w.evaluated && std::isfinite(w.tension_margin) ? w.tension_margin / 1000
                                                                 : std::numeric_limits<double>::quiet_NaN());
    c.x.push_back(p.t[k]);
    c.y.push_back(w.evaluated && std::isfinite(w.clearance) ? w.clearance * 1000
                                                            : std::numeric_limits<double>::quiet_NaN());
  }
  const std::vector<double> ends = {p.t.empty() ? 0.0 : p.t.front(), p.t.empty() ? 1.0 : p.t.back()};
  margin.series = {m, PlotSeries{"feasibility limit", ends, {0, 0}, "#d62728", true}};
  clearance.series = {c, PlotSeries{"feasibility limit", ends, {0, 0}, "#d62728", true}};
  return render_svg(std::vector<LinePlot>{margin, clearance}, 900, 420);
}

const model::OutputFolderKind& map_folder_kind() {
  static const model::OutputFolderKind kind{
      "feasibility map", {"map.json", "map.csv", "map.svg"}, "map.json", kMapFormat};
  return kind;
}

bool write_map_folder(const std::map<std::string, std::string>& files, const std::filesystem::path& directory,
                      std::string* error) {
  const std::vector<std::pair<std::string, std::string>> list(files.begin(), files.end());
  return model::write_folder_atomically(directory, list, map_folder_kind(), error);
}

}  // namespace cablecell::analysis
