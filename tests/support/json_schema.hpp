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
#include <vector>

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

// Every value of `hostile` at every leaf of `document`, then `document` without each object
// field in turn (array elements stay: an array one shorter is another document), each given to
// visit(mutated, what) with what naming the change ("/a/b = 1", "without /a/b").
template <class Visit>
void for_each_mutation(const nlohmann::json& document, const std::vector<nlohmann::json>& hostile,
                       Visit&& visit) {
  using json = nlohmann::json;
  const json leaves = document.flatten();
  for (const auto& [pointer, original] : leaves.items()) {
    for (const auto& value : hostile) {
      json mutated = document;
      mutated[json::json_pointer(pointer)] = value;
      visit(mutated, pointer + " = " + value.dump());
    }
  }
  std::vector<std::string> fields;
  const auto collect = [&](const auto& self, const json& j, const std::string& at) -> void {
    if (j.is_object()) {
      for (const auto& [key, child] : j.items()) {
        fields.push_back(at + "/" + key);
        self(self, child, at + "/" + key);
      }
    } else if (j.is_array()) {
      for (std::size_t i = 0; i < j.size(); ++i) self(self, j[i], at + "/" + std::to_string(i));
    }
  };
  collect(collect, document, "");
  for (const auto& field : fields) {
    json mutated = document;
    const json::json_pointer at(field);
    mutated[at.parent_pointer()].erase(at.back());
    visit(mutated, "without " + field);
  }
}

}  // namespace cablecell::testing
