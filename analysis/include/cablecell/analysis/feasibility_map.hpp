// SPDX-License-Identifier: GPL-3.0-or-later
// Maps of the feasible region in the reconfiguration parameters (docs/method.md, "Maps of the
// feasible region"): the job that runs a grid over two parameters or a profile along a line, with
// the bound search's boxes and r_opt beside it, and its writers (CSV, JSON "cablecell-map", SVG).
#pragma once

#include "cablecell/analysis/jobs.hpp"
#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/feasibility_map.hpp"
#include "cablecell/model/file_access.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::analysis {

// The largest grid a map accepts per axis (262 144 points: about 4 min on two cores for the paper
// cell), and the most samples of a profile.
inline constexpr int kMaxMapSamples = 512;
inline constexpr int kMaxProfileSamples = 10001;

struct MapSettings {
  model::CableModel cable_model = model::CableModel::Hefty;
  bool check_interference = true;
  // Run the bound search and the offline optimum first: their boxes and r_opt are drawn on the
  // map, and the fixed values default to the centre of the certified box.
  bool with_bounds = true;
  compute::BoundsOptions bounds;  // as the cell's analysis settings ask
  compute::OfflineOptions offline;
  // Per parameter, a value given for it; the others take the default (fixed_source()).
  std::vector<std::optional<double>> fixed;
};

// Where the values of the parameters not mapped come from, in this order: given, the centre of
// the certified box [r_min, r_max], the centre of the search's extreme box (not certified), the
// centre of each parameter's range in the cell.
enum class FixedSource { Given, CertifiedBox, SearchBox, ParameterRange };
const char* to_string(FixedSource source);

// The search's boxes and r_opt, when MapSettings::with_bounds.
struct MapContext {
  model::CableModel cable_model = model::CableModel::Hefty;
  bool check_interference = true;
  bool searched = false;
  compute::BoundsResult bounds;
  compute::OfflineResult offline;
  compute::ParameterVector fixed;         // every parameter's value where it is not mapped
  std::vector<FixedSource> fixed_source;  // per parameter
};

struct MapStudy {
  MapContext context;
  compute::FeasibilityMap map;
  double seconds = 0;  // the map alone
};

struct ProfileStudy {
  MapContext context;
  compute::FeasibilityProfile profile;
  double seconds = 0;
};

// The bound search and r_opt (when asked) and the fixed values.
MapContext map_context(const Workcell& workcell, const MapSettings& settings, compute::ProgressSink& progress,
                       std::stop_token stop = {});

// x.parameter and y.parameter name the two mapped parameters; an axis with lower > upper takes
// the parameter's range in the cell.
MapStudy map_feasible_region(const Workcell& workcell, const MapSettings& settings, compute::MapAxis x,
                             compute::MapAxis y, compute::ProgressSink& progress, std::stop_token stop = {});

// from: every parameter given or nullopt (the fixed default); the span t_lower > t_upper takes the
// part of the line inside the cell's parameter ranges.
ProfileStudy profile_feasible_region(const Workcell& workcell, const MapSettings& settings,
                                     const std::vector<std::optional<double>>& from,
                                     const compute::ParameterVector& direction, double t_lower,
                                     double t_upper, int samples, compute::ProgressSink& progress,
                                     std::stop_token stop = {});

// Writers. `cell` names the parameters and cables.
inline constexpr const char* kMapFormat = "cablecell-map";
inline constexpr int kMapVersion = 1;
nlohmann::json map_json(const model::Cell& cell, const MapStudy& study);
std::string map_csv(const model::Cell& cell, const MapStudy& study);
std::string map_svg(const model::Cell& cell, const MapStudy& study);
nlohmann::json profile_json(const model::Cell& cell, const ProfileStudy& study);
std::string profile_csv(const model::Cell& cell, const ProfileStudy& study);
std::string profile_svg(const model::Cell& cell, const ProfileStudy& study);

// What a map folder may hold: map.json (the marker; "kind" grid or profile), map.csv, map.svg.
const model::OutputFolderKind& map_folder_kind();
// Replaces `directory` with `files` as a whole (model::write_folder_atomically): a folder that
// holds anything the map writer did not write is refused untouched.
bool write_map_folder(const std::map<std::string, std::string>& files, const std::filesystem::path& directory,
                      std::string* error = nullptr);

// The binding constraint in words: "cable-3 upper", "cable-1 / cable-5 (cable-cable)", ...
std::string binding_text(const model::Cell& cell, const compute::WorstCase& w);

}  // namespace cablecell::analysis
