// SPDX-License-Identifier: GPL-3.0-or-later
// The names of the model's enumerations as the file format, the command line and the designer
// write them: one table per enumeration, read both ways, so a name cannot be spelt twice.
#pragma once

#include "cablecell/model/cell.hpp"

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace cablecell::model {

// The kind of an obstacle's or the platform's shape, as the file's "type" names it.
enum class ShapeType { Box, Cylinder, Mesh };

template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

// In the order the value list, error messages and combo boxes show them.
inline constexpr std::array<EnumName<CableModel>, 3> kCableModelNames{
    {{"straight", CableModel::Straight}, {"hefty", CableModel::Hefty}, {"catenary", CableModel::Catenary}}};
inline constexpr std::array<EnumName<EnergyMode>, 3> kEnergyModeNames{
    {{"absolute", EnergyMode::Absolute},
     {"motoring", EnergyMode::Motoring},
     {"regenerative", EnergyMode::Regenerative}}};
inline constexpr std::array<EnumName<OfflineCriterion>, 2> kOfflineCriterionNames{
    {{"tensions", OfflineCriterion::Tensions}, {"compliance", OfflineCriterion::Compliance}}};
inline constexpr std::array<EnumName<Drive::Target>, 2> kDriveTargetNames{
    {{"base", Drive::Target::Base}, {"crane", Drive::Target::Crane}}};
inline constexpr std::array<EnumName<ShapeType>, 3> kShapeTypeNames{
    {{"box", ShapeType::Box}, {"cylinder", ShapeType::Cylinder}, {"mesh", ShapeType::Mesh}}};

template <class E>
constexpr std::span<const EnumName<E>> enum_names();
template <>
constexpr std::span<const EnumName<CableModel>> enum_names<CableModel>() {
  return kCableModelNames;
}
template <>
constexpr std::span<const EnumName<EnergyMode>> enum_names<EnergyMode>() {
  return kEnergyModeNames;
}
template <>
constexpr std::span<const EnumName<OfflineCriterion>> enum_names<OfflineCriterion>() {
  return kOfflineCriterionNames;
}
template <>
constexpr std::span<const EnumName<Drive::Target>> enum_names<Drive::Target>() {
  return kDriveTargetNames;
}
template <>
constexpr std::span<const EnumName<ShapeType>> enum_names<ShapeType>() {
  return kShapeTypeNames;
}

// The value's name; empty for a value outside the enumeration (a cast from a stray integer).
template <class E>
constexpr std::string_view name_of(E value) {
  for (const auto& entry : enum_names<E>()) {
    if (entry.value == value) return entry.name;
  }
  return {};
}

// The value a name stands for; none for a name the table does not hold.
template <class E>
constexpr std::optional<E> value_of(std::string_view name) {
  for (const auto& entry : enum_names<E>()) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

// Every name, in table order.
template <class E>
std::vector<std::string_view> names_of() {
  std::vector<std::string_view> out;
  for (const auto& entry : enum_names<E>()) out.push_back(entry.name);
  return out;
}

const char* to_string(CableModel model);            // "straight", "hefty", "catenary"
const char* to_string(EnergyMode mode);             // "absolute", "motoring", "regenerative"
const char* to_string(OfflineCriterion criterion);  // "tensions", "compliance"

}  // namespace cablecell::model
