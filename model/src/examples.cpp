// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/examples.hpp"

#include "cablecell/model/cell_io.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace cablecell::model {
namespace detail {
// Generated from resources/cells/*.json by cmake/EmbedFiles.cmake.
extern const std::pair<std::string_view, std::string_view> kEmbeddedExamples[];
extern const int kEmbeddedExampleCount;
}  // namespace detail

std::vector<std::string> example_names() {
  std::vector<std::string> names;
  for (int i = 0; i < detail::kEmbeddedExampleCount; ++i) {
    names.emplace_back(detail::kEmbeddedExamples[i].first);
  }
  // Alphabetical, so the plain paper cell comes before its variants.
  std::sort(names.begin(), names.end());
  return names;
}

std::string_view example_json(std::string_view name) {
  for (int i = 0; i < detail::kEmbeddedExampleCount; ++i) {
    if (detail::kEmbeddedExamples[i].first == name) return detail::kEmbeddedExamples[i].second;
  }
  return {};
}

Cell example_cell(std::string_view name) {
  const auto text = example_json(name);
  if (text.empty()) throw std::logic_error("no example cell named '" + std::string(name) + "'");
  auto loaded = cell_from_json_text(text);
  if (!loaded.ok()) {
    std::string message = "the embedded example '" + std::string(name) + "' is invalid:";
    for (const auto& p : loaded.problems) message += "\n  " + p.to_string();
    throw std::logic_error(message);
  }
  return std::move(*loaded.value);
}

}  // namespace cablecell::model
