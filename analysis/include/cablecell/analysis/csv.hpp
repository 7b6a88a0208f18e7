// SPDX-License-Identifier: GPL-3.0-or-later
// One field of a CSV file as RFC 4180 writes it: as is, or in double quotes (inner quotes
// doubled) when it holds a comma, a quote or a line break. Ids are restricted to letters, digits,
// '.', '_' and '-' by validation, so headers need no quotes today; this keeps a header one column
// whatever a name holds.
#pragma once

#include <string>
#include <string_view>

namespace cablecell::analysis {

inline std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace cablecell::analysis
