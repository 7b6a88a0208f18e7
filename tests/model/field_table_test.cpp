// SPDX-License-Identifier: GPL-3.0-or-later
// The field table's limits are the loader's and validation's: each number field's extremes load,
// and a value just beyond either end is refused on the field's own pointer.
#include "cablecell/model/field_table.hpp"
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/names.hpp"
#include "cablecell/model/units.hpp"
#include "cablecell/model/validation.hpp"
#include "obstacle_cell.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace cablecell::model {
namespace {

using nlohmann::json;

Cell cell_with_obstacles() { return testing::paper_cell_with_obstacles(); }

// The obstacles of paper_cell_with_obstacles(): box, cylinder, mesh.
std::size_t element_index(FieldGroup group) {
  switch (group) {
    case FieldGroup::CylinderObstacle:
      return 1;
    case FieldGroup::MeshObstacle:
      return 2;
    default:
      return 0;
  }
}

bool is_number(const FieldSpec& f) { return f.type == FieldType::Real || f.type == FieldType::Integer; }

// The file's value of an SI value.
json file_value(const FieldSpec& field, double si) {
  if (field.type == FieldType::Integer) return static_cast<long long>(si);
  return field.degrees ? degrees_from_radians(si) : si;
}

// Moves the fields a value is compared with out of the way, so that only the field's own limits
// judge it: an interval's other end and value follow it, a drive that would push its target
// past an end stop is removed, and so on.
void make_room(json& j, const FieldSpec& field, double si) {
  const auto key = std::string_view(field.key);
  const auto set = [&](const std::string& pointer, json value) { j[json::json_pointer(pointer)] = value; };
  const json v = file_value(field, si);
  // A partner goes as far as its own limits allow: beyond them it would be refused first.
  const auto follow = [&](const std::string& pointer, const std::string& partner) {
    const FieldLimits& l = field_spec(field.group, partner).limits;
    set(pointer, file_value(field, std::clamp(si, l.min, l.max)));
  };
  switch (field.group) {
    case FieldGroup::Crane:
      if (key.starts_with("rail_")) {
        for (const char* k : {"rail_position", "rail_min", "rail_max"})
          follow("/cranes/0/" + std::string(k), k);
      }
      break;
    case FieldGroup::Base: {
      if (key == "position" || key.starts_with("travel_")) {
        for (const char* k : {"position", "travel_min", "travel_max"})
          follow("/bases/0/" + std::string(k), k);
        // The travel must not end before it starts (travel_min stops at 0).
        json& travel_max = j[json::json_pointer("/bases/0/travel_max")];
        travel_max =
            std::max(travel_max.get<double>(), j[json::json_pointer("/bases/0/travel_min")].get<double>());
        for (auto& crane : j["cranes"]) crane["bridge_length"] = kMaxLength;
      }
      break;
    }
    case FieldGroup::Parameter:
      if (key == "initial" || key == "lower" || key == "upper") {
        for (const char* k : {"initial", "lower", "upper"}) follow("/parameters/0/" + std::string(k), k);
        set("/parameters/0/drives", json::array());
      }
      break;
    case FieldGroup::Trajectory:
      // The smoothing may not exceed the time to maximum velocity.
      if (key == "smoothing_time") follow("/trajectories/0/time_to_max_velocity", "time_to_max_velocity");
      break;
    case FieldGroup::CableType:
      if (key == "tension_min") set("/cable_types/0/tension_max", kMaxTension);
      if (key == "tension_max") set("/cable_types/0/tension_min", 0.0);
      break;
    case FieldGroup::Performance: {
      const auto dot = key.find('.');
      if (dot == std::string_view::npos || key.starts_with("external_wrench") ||
          key.starts_with("angular_velocity"))
        break;
      const std::string range = "/performance/" + std::string(key.substr(0, dot));
      if (key.ends_with(".samples")) {
        set(range + "/max", j[json::json_pointer(range + "/min")]);
      } else {
        const std::string name(key.substr(0, dot));
        follow(range + "/min", name + ".min");
        follow(range + "/max", name + ".max");
        set(range + "/samples", 1);
      }
      break;
    }
    case FieldGroup::Analysis:
      // Walking a parameter's range in the finest step would take too many steps.
      if (key == "bound_step") {
        for (auto& p : j["parameters"]) p["lower"] = p["upper"] = p["initial"];
      }
      break;
    default:
      break;
  }
}

struct Outcome {
  bool loaded = false;
  std::vector<Problem> at_field;  // problems on the field's pointer
  std::vector<Problem> around;    // problems on the element holding the field
};

Outcome load_with(const FieldSpec& field, double si) {
  const Cell base = cell_with_obstacles();
  json j = json::parse(cell_to_json_text(base));
  const std::string pointer = field_pointer(field, element_index(field.group));
  make_room(j, field, si);
  j[json::json_pointer(pointer)] = file_value(field, si);
  const auto loaded = cell_from_json_text(j.dump());
  Outcome out;
  out.loaded = loaded.ok();
  // Where the rule behind a limit reports, when not on the field: a sample count beyond the case
  // limit on the performance set, a non-positive principal moment on the whole inertia matrix, a
  // travel ending before the bridge starts on the travel's start.
  std::string holder;
  if (field.key.ends_with(".samples")) holder = "/performance";
  if (field.key.starts_with("inertia.")) holder = "/platform/inertia";
  if (field.group == FieldGroup::Base && field.key == "travel_max") holder = "/bases/0/travel_min";
  for (const auto& p : loaded.problems) {
    if (p.pointer == pointer) out.at_field.push_back(p);
    if (!holder.empty() && p.pointer == holder) out.around.push_back(p);
  }
  return out;
}

std::string listing(const std::vector<Problem>& problems) {
  std::string s;
  for (const auto& p : problems) s += "\n  " + p.to_string();
  return s;
}

// A value just inside or outside a limit: a millionth of it further (one for integers).
double step(const FieldSpec& field, double limit) {
  if (field.type == FieldType::Integer) return 1.0;
  return limit == 0 ? 1e-6 : std::abs(limit) * 1e-6;
}

TEST(FieldTable, KeysArePlainAndUniqueInTheirGroup) {
  std::set<std::pair<int, std::string>> seen;
  for (const auto& field : field_table()) {
    EXPECT_TRUE(seen.insert({static_cast<int>(field.group), field.key}).second) << field.key;
    EXPECT_FALSE(field.label.empty()) << field.key;
    EXPECT_TRUE(field.pointer.starts_with("/")) << field.key;
    if (field.type == FieldType::Integer) {
      EXPECT_EQ(field.limits.min, std::floor(field.limits.min)) << field.key;
      EXPECT_LE(field.limits.max, kMaxIntegerField) << field.key;
    }
  }
  EXPECT_EQ(find_field(FieldGroup::Platform, "mass")->pointer, "/platform/mass");
  EXPECT_EQ(field_pointer(field_spec(FieldGroup::ExitPoint, "offset.z"), 3, 1),
            "/bases/3/exit_points/1/offset/2");
  EXPECT_EQ(find_field(FieldGroup::Platform, "no such field"), nullptr);
  EXPECT_THROW((void)field_spec(FieldGroup::Platform, "no such field"), std::logic_error);
}

TEST(FieldTable, EnumerationChoicesAreTheFileFormatNames) {
  EXPECT_EQ(field_spec(FieldGroup::Analysis, "cable_model").choices,
            (std::vector<std::string>{"straight", "hefty", "catenary"}));
  EXPECT_EQ(field_spec(FieldGroup::Analysis, "energy_mode").choices,
            (std::vector<std::string>{"absolute", "motoring", "regenerative"}));
}

TEST(FieldTable, LimitsComeFromTheValidationConstants) {
  EXPECT_EQ(field_spec(FieldGroup::Crane, "bridge_length").limits.max, kMaxLength);
  EXPECT_EQ(field_spec(FieldGroup::Platform, "mass").limits.max, kMaxMass);
  EXPECT_EQ(field_spec(FieldGroup::Performance, "x.samples").limits.max, kMaxPerformanceCases);
  EXPECT_EQ(field_spec(FieldGroup::Analysis, "bound_step").limits.min, kMinBoundStep);
  EXPECT_EQ(field_spec(FieldGroup::Analysis, "certification_samples").limits.max, kMaxCertificationSamples);
  EXPECT_EQ(field_spec(FieldGroup::CableType, "tension_max").limits.max, kMaxTension);
}

TEST(FieldTable, TheTestCellLoadsAsItIs) {
  const auto loaded = cell_from_json_text(cell_to_json_text(cell_with_obstacles()));
  ASSERT_TRUE(loaded.ok()) << listing(loaded.problems);
}

TEST(FieldTable, ValidationAcceptsEachLimitAndRefusesJustBeyond) {
  int numbers = 0;
  for (const auto& field : field_table()) {
    if (!is_number(field)) continue;
    ++numbers;
    SCOPED_TRACE(field.pointer + " (" + field.key + ")");
    const FieldLimits& l = field.limits;
    // Within: the limit itself, or a step inside an exclusive one; 1e300 for an open end.
    const double low = std::isinf(l.min) ? -1e300 : l.min_exclusive ? l.min + step(field, l.min) : l.min;
    const double high = std::isinf(l.max) ? 1e300 : l.max_exclusive ? l.max - step(field, l.max) : l.max;
    ASSERT_TRUE(l.admits(low) && l.admits(high));
    for (const double v : {low, high}) {
      const Outcome o = load_with(field, v);
      EXPECT_TRUE(o.at_field.empty()) << "at " << v << listing(o.at_field);
    }
    if (std::isfinite(l.min)) {
      const double beyond = l.min_exclusive ? l.min : l.min - step(field, l.min);
      ASSERT_FALSE(l.admits(beyond));
      const Outcome o = load_with(field, beyond);
      EXPECT_FALSE(o.loaded);
      EXPECT_FALSE(o.at_field.empty() && o.around.empty()) << "at " << beyond << " not refused";
    }
    if (std::isfinite(l.max)) {
      const double beyond = l.max_exclusive ? l.max : l.max + step(field, l.max);
      ASSERT_FALSE(l.admits(beyond));
      const Outcome o = load_with(field, beyond);
      EXPECT_FALSE(o.loaded);
      EXPECT_FALSE(o.at_field.empty() && o.around.empty()) << "at " << beyond << " not refused";
    }
  }
  EXPECT_GT(numbers, 100);
}

}  // namespace
}  // namespace cablecell::model
