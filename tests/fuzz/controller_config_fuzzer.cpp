// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: reading a controller package's config.json back, from a file
// (read_controller_config) and from parsed JSON (controller_config_from_json). Either a config
// whose lists agree in length (one value per parameter, one exit point per cable) and whose version
// is the file's, or problems and no config; never a crash. Both ways of reading agree.
#include "cablecell/analysis/controller_export.hpp"
#include "cablecell/model/cell_io.hpp"
#include "fuzz_support.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "controller_config_fuzzer: %s %s\n", what, detail.c_str());
  std::abort();
}

void check(const cablecell::model::Loaded<cablecell::analysis::ControllerConfig>& read) {
  if (!read.ok()) {
    if (read.problems.empty()) fail("a refusal must say why");
    if (read.value) fail("a refused config must not be returned");
    return;
  }
  const auto& c = *read.value;
  if (c.version < 1 || c.version > cablecell::analysis::kControllerConfigVersion) {
    fail("version accepted:", std::to_string(c.version));
  }
  const std::size_t p = c.parameter_ids.size();
  if (c.r.size() != p || c.r_min.size() != p || c.r_max.size() != p || c.r_opt.size() != p) {
    fail("parameter lists of different lengths accepted");
  }
  if (c.exit_points.size() != c.cables.size()) fail("exit points and cables of different counts accepted");
  for (std::size_t i = 0; i < c.cables.size(); ++i) (void)c.exit_point_at(i, c.r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cablecell::fuzz::private_folder() / "config.json";
  cablecell::fuzz::write_file(file, data, size);
  const auto from_file = cablecell::analysis::read_controller_config(file);
  check(from_file);

  // read_controller_config refuses a NUL byte (the parser would take it for the end of the input)
  // and deep nesting before parsing; without either, both ways of reading must agree.
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (text.find('\0') != std::string_view::npos) {
    if (from_file.ok()) fail("a file with a NUL byte accepted");
    return 0;
  }
  if (cablecell::model::json_nesting_depth(text) > cablecell::model::kMaxJsonNesting) {
    if (from_file.ok()) fail("deeply nested JSON accepted");
    return 0;
  }
  const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    if (from_file.ok()) fail("invalid JSON accepted");
    return 0;
  }
  const auto from_json = cablecell::analysis::controller_config_from_json(j);
  check(from_json);
  if (from_json.ok() != from_file.ok() || from_json.problems.size() != from_file.problems.size()) {
    fail("the file and the parsed JSON are read differently");
  }
  if (from_json.ok()) {
    // The version is read as an int: a larger integer must not wrap round to a supported one.
    if (j.at("version").get<double>() != static_cast<double>(from_json.value->version)) {
      fail("version read as another number:", j.at("version").dump());
    }
    // The sample count is a whole number; a fraction or a sign must not be dropped silently.
    const auto& samples = j.at("trajectory").at("samples");
    if (samples.get<double>() != static_cast<double>(from_json.value->samples)) {
      fail("trajectory/samples read as another number:", samples.dump());
    }
  }
  return 0;
}
