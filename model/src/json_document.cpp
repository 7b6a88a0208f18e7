// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/json_document.hpp"

namespace cablecell::model {

std::string json_document_text(const nlohmann::json& body, int indent) {
  if (!body.is_object() || !body.contains("format") || !body.contains("version"))
    return body.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
  nlohmann::ordered_json ordered;
  ordered["format"] = nlohmann::ordered_json(body["format"]);
  ordered["version"] = nlohmann::ordered_json(body["version"]);
  for (const auto& [key, value] : body.items()) {
    if (key != "format" && key != "version") ordered[key] = nlohmann::ordered_json(value);
  }
  return ordered.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace cablecell::model
