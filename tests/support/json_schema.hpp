// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON Schemas of docs/schema/, loaded with valijson (draft 7, the newest draft valijson 1.0
// reads), for tests that check files against them.
#pragma once

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace cablecell::testing {

class JsonSchema {
 public:
  // name: "cell" or "config", the file docs/schema/NAME.schema.json.
  explicit JsonSchema(const std::string& name)
      : path_(std::filesystem::path(CABLECELL_SOURCE_DIR) / "docs" / "schema" / (name + ".schema.json")) {
    std::ifstream in(path_);
    if (!in) throw std::runtime_error("cannot read " + path_.string());
    document_ = nlohmann::json::parse(in);
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    const valijson::adapters::NlohmannJsonAdapter adapter(document_);
    parser.populateSchema(adapter, schema_);
  }

  [[nodiscard]] const nlohmann::json& document() const { return document_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  // "" when the document conforms; otherwise every error, one a line, with where it is.
  [[nodiscard]] std::string errors(const nlohmann::json& value) const {
    valijson::Validator validator;  // strict types: 1.5 is no integer, "1" no number
    valijson::ValidationResults results;
    const valijson::adapters::NlohmannJsonAdapter target(value);
    if (validator.validate(schema_, target, &results)) return {};
    std::string text;
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
      std::string where;
      for (const auto& step : error.context) where += step;
      text += where + ": " + error.description + "\n";
    }
    return text.empty() ? std::string("refused without a message\n") : text;
  }
  [[nodiscard]] bool accepts(const nlohmann::json& value) const { return errors(value).empty(); }

 private:
  std::filesystem::path path_;
  nlohmann::json document_;
  valijson::Schema schema_;
};

}  // namespace cablecell::testing
