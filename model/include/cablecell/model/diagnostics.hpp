// SPDX-License-Identifier: GPL-3.0-or-later
// Problems found in user input: each names where (a JSON pointer), what was found and what
// was expected, so a message can always point at the field to fix.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cablecell::model {

struct Problem {
  std::string pointer;                          // JSON pointer, e.g. "/platform/mass"
  std::string value;                            // the offending value as text ("" when missing)
  std::string message;                          // what was expected, in words
  [[nodiscard]] std::string to_string() const;  // "/platform/mass: -3 — must be > 0"
};

using Problems = std::vector<Problem>;

// `text` as a JSON string, quotes included: a Problem's value for a string from a file, so that
// a newline or a control character in it cannot split or garble the problem's line.
std::string json_quoted(std::string_view text);

// A value or the full list of problems that prevented it. Never half a value.
template <typename T>
struct Loaded {
  std::optional<T> value;
  Problems problems;
  [[nodiscard]] bool ok() const { return value.has_value() && problems.empty(); }
};

}  // namespace cablecell::model
