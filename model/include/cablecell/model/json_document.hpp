// SPDX-License-Identifier: GPL-3.0-or-later
// JSON documents as Cablecell writes them: every one is an object whose first two keys are
// "format" ("cablecell-<kind>") and "version", so a reader can tell what it holds before reading
// the rest (docs/cli.md, "JSON output").
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace cablecell::model {

// `body` is an object with "format" and "version"; the text lists those two first, then the
// other keys in the order nlohmann::json keeps them (sorted). `indent` as nlohmann's dump (-1:
// one line). Invalid UTF-8 in a string becomes U+FFFD instead of an exception.
std::string json_document_text(const nlohmann::json& body, int indent = 2);

}  // namespace cablecell::model
