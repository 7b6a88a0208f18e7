// SPDX-License-Identifier: GPL-3.0-or-later
// Every enumeration's names, both ways, as the file format writes them.
#include "cablecell/model/names.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cablecell::model {
namespace {

template <class E>
void expect_round_trip(const std::vector<std::string_view>& expected) {
  EXPECT_EQ(names_of<E>(), expected);
  for (const auto& entry : enum_names<E>()) {
    EXPECT_EQ(name_of(entry.value), entry.name);
    EXPECT_EQ(value_of<E>(entry.name), entry.value);
  }
  EXPECT_FALSE(value_of<E>("").has_value());
  EXPECT_FALSE(value_of<E>(std::string(expected.front()) + " ").has_value());
}

TEST(Names, EveryEnumerationReadsBothWays) {
  expect_round_trip<CableModel>({"straight", "hefty", "catenary"});
  expect_round_trip<EnergyMode>({"absolute", "motoring", "regenerative"});
  expect_round_trip<Drive::Target>({"base", "crane"});
  expect_round_trip<ShapeType>({"box", "cylinder", "mesh"});
}

TEST(Names, ToStringGivesTheTablesNames) {
  EXPECT_STREQ(to_string(CableModel::Catenary), "catenary");
  EXPECT_STREQ(to_string(EnergyMode::Regenerative), "regenerative");
  // A value outside the enumeration reads as the default, as a missing field does.
  EXPECT_STREQ(to_string(static_cast<CableModel>(7)), "hefty");
  EXPECT_STREQ(to_string(static_cast<EnergyMode>(7)), "absolute");
  EXPECT_TRUE(name_of(static_cast<CableModel>(7)).empty());
}

}  // namespace
}  // namespace cablecell::model
