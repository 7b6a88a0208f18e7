// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/diagnostics.hpp"

#include <array>
#include <cstdio>

namespace cablecell::model {

std::string json_quoted(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      std::array<char, 8> escaped{};
      std::snprintf(escaped.data(), escaped.size(), "\\u%04x", static_cast<unsigned>(c));
      out += escaped.data();
    } else {
      out += ch;
    }
  }
  out += '"';
  return out;
}

std::string Problem::to_string() const {
  std::string text = pointer.empty() ? std::string("/") : pointer;
  text += ": ";
  if (!value.empty()) {
    text += value;
    text += " — ";
  }
  text += message;
  return text;
}

}  // namespace cablecell::model
