// SPDX-License-Identifier: GPL-3.0-or-later
// The three ways of driving one trajectory that the method compares: the configuration fixed at
// r_min, fixed at the offline optimum r_opt, or changed at every sample (online reconfiguration).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace cablecell::analysis {

enum class Strategy { FixedAtRMin, FixedAtROpt, Online };

struct StrategyName {
  Strategy strategy;
  std::string_view name;
};
// The names files and the command line use (controller config.json "mode", `--mode`), in the
// order the studies list the cases.
inline constexpr std::array<StrategyName, 3> kStrategyNames = {
    {{Strategy::FixedAtRMin, "rmin"}, {Strategy::FixedAtROpt, "offline"}, {Strategy::Online, "online"}}};
inline constexpr std::array<Strategy, 3> kStrategies = {Strategy::FixedAtRMin, Strategy::FixedAtROpt,
                                                        Strategy::Online};

constexpr std::string_view name_of(Strategy strategy) {
  for (const auto& entry : kStrategyNames) {
    if (entry.strategy == strategy) return entry.name;
  }
  return {};
}
constexpr std::optional<Strategy> strategy_from_name(std::string_view name) {
  for (const auto& entry : kStrategyNames) {
    if (entry.name == name) return entry.strategy;
  }
  return std::nullopt;
}
inline const char* to_string(Strategy strategy) {
  const std::string_view name = name_of(strategy);
  return name.empty() ? "" : name.data();
}
// Position in kStrategies (and in per-strategy arrays).
constexpr std::size_t index_of(Strategy strategy) { return static_cast<std::size_t>(strategy); }

}  // namespace cablecell::analysis
