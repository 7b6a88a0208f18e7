// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/cell.hpp"
#include "cablecell/model/names.hpp"

#include <algorithm>

namespace cablecell::model {
namespace {
template <typename Container>
auto find_by_id(const Container& items, std::string_view id) -> const typename Container::value_type* {
  const auto it = std::find_if(items.begin(), items.end(), [&](const auto& item) { return item.id == id; });
  return it == items.end() ? nullptr : &*it;
}
std::size_t count(const Range& r) { return r.samples > 0 ? static_cast<std::size_t>(r.samples) : 0; }
}  // namespace

const Crane* Cell::find_crane(std::string_view key) const { return find_by_id(cranes, key); }
const MobileBase* Cell::find_base(std::string_view key) const { return find_by_id(bases, key); }
const Parameter* Cell::find_parameter(std::string_view key) const { return find_by_id(parameters, key); }
const Anchor* Cell::find_anchor(std::string_view key) const { return find_by_id(platform.anchors, key); }
const CableType* Cell::find_cable_type(std::string_view key) const { return find_by_id(cable_types, key); }
const Trajectory* Cell::find_trajectory(std::string_view key) const { return find_by_id(trajectories, key); }

std::pair<const MobileBase*, const ExitPoint*> Cell::find_exit_point(std::string_view key) const {
  for (const auto& base : bases) {
    if (const auto* exit = find_by_id(base.exit_points, key)) return {&base, exit};
  }
  return {nullptr, nullptr};
}

// The table's names are string literals, so their data() ends in a '\0'. A stray value gets the
// default's name, as the reader would assume for a missing field.
const char* to_string(CableModel model) {
  const std::string_view name = name_of(model);
  return name.empty() ? name_of(AnalysisSettings{}.cable_model).data() : name.data();
}

const char* to_string(EnergyMode mode) {
  const std::string_view name = name_of(mode);
  return name.empty() ? name_of(AnalysisSettings{}.energy_mode).data() : name.data();
}

const char* to_string(OfflineCriterion criterion) {
  const std::string_view name = name_of(criterion);
  return name.empty() ? name_of(AnalysisSettings{}.offline_criterion).data() : name.data();
}

std::size_t Cell::performance_case_count() const {
  const auto& p = performance;
  std::size_t n = 1;
  for (const Range* r : {&p.x, &p.y, &p.z, &p.theta_x, &p.theta_y, &p.theta_z, &p.acc_x, &p.acc_y, &p.acc_z,
                         &p.alpha_x, &p.alpha_y, &p.alpha_z}) {
    n *= count(*r);
  }
  return n;
}

std::vector<double> Cell::initial_parameters() const {
  std::vector<double> r;
  r.reserve(parameters.size());
  for (const auto& p : parameters) r.push_back(p.initial);
  return r;
}

}  // namespace cablecell::model
