// SPDX-License-Identifier: GPL-3.0-or-later
// Every field of a cell the designer edits: its key, label, unit, limits and JSON pointer. The
// property editor offers and checks values by this table and validation enforces its limits, so
// a value the editor takes is one the file may hold, and the other way round.
#pragma once

#include "cablecell/model/limits.hpp"

#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cablecell::model {

// The element a field belongs to; obstacles and the platform shape by the kind of shape, which
// decides their fields.
enum class FieldGroup {
  Cell,
  Building,
  BoxObstacle,
  CylinderObstacle,
  MeshObstacle,
  Crane,
  Base,
  ExitPoint,
  Parameter,
  Platform,
  PlatformBox,
  Anchor,
  CableType,
  Cable,
  Performance,
  Trajectory,
  Analysis,
};

enum class FieldType { Real, Integer, Text, Choice, Bool };

// The values a number may take, in SI units (radians for angles): min..max, each end included
// unless marked exclusive. Unlimited ends are infinite.
struct FieldLimits {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  [[nodiscard]] constexpr bool admits(double v) const {
    return (min_exclusive ? v > min : v >= min) && (max_exclusive ? v < max : v <= max);
  }
};

// The limits validation applies to each kind of quantity.
inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();
inline constexpr FieldLimits kCoordinateLimits{-kMaxLength, kMaxLength};
inline constexpr FieldLimits kLengthLimits{0.0, kMaxLength, true};
inline constexpr FieldLimits kClearanceLimits{0.0, kMaxLength};
// In radians, as radians_from_degrees() gives them: ±1e5 degrees.
inline constexpr FieldLimits kAngleLimits{-kMaxAngleDegrees * std::numbers::pi / 180.0,
                                          kMaxAngleDegrees* std::numbers::pi / 180.0};
inline constexpr FieldLimits kPositiveLimits{0.0, kUnlimited, true};
inline constexpr FieldLimits kTrajectoryTimeLimits{kMinTrajectoryTime, kMaxTrajectoryTime};
inline constexpr FieldLimits kNonNegativeLimits{0.0, kUnlimited};
// Counts held in an int: the file reader refuses larger numbers.
inline constexpr double kMaxIntegerField = std::numeric_limits<int>::max();

struct FieldSpec {
  FieldGroup group = FieldGroup::Cell;
  std::string key;    // "mass", "center_of_mass.x", "x.samples"
  std::string label;  // "Mass" (UTF-8)
  FieldType type = FieldType::Real;
  std::string unit;      // as shown: "kg", "m", "°" (UTF-8)
  bool degrees = false;  // stored in radians, shown and typed (and written to the file) in degrees
  FieldLimits limits;    // for Real and Integer
  // The field in the cell file; "%1" stands for the element's index in its list and "%2" for an
  // exit point's index on its base ("/bases/%1/exit_points/%2/offset/0").
  std::string pointer;
  std::vector<std::string> choices;  // for a Choice of fixed names (enumerations); else empty
};

// Every field, grouped by element, each group in the order the editor shows it.
const std::vector<FieldSpec>& field_table();
// The field of `group` named `key`; nullptr when there is none.
const FieldSpec* find_field(FieldGroup group, std::string_view key);
// The same, for fields the code knows exist: std::logic_error when absent.
const FieldSpec& field_spec(FieldGroup group, std::string_view key);
// The field's pointer for the element at `index` (and the exit point at `sub`).
std::string field_pointer(const FieldSpec& field, std::size_t index = 0, std::size_t sub = 0);

}  // namespace cablecell::model
