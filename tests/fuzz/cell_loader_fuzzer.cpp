// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: any bytes given to the cell loader give a cell or problems, never a crash
// nor half a value, and a cell that loads is saved to text that loads again and saves to the
// same text (what the designer writes, it reads back unchanged).
#include "cablecell/model/cell_io.hpp"
#include "fuzz_support.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "cell_loader_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

std::string problems_text(const cablecell::model::Problems& problems) {
  std::string text;
  for (const auto& p : problems) text += "  " + p.to_string() + "\n";
  return text;
}

// The first line where two texts differ, with its number.
std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] != b[i]) break;
    if (a[i] == '\n') {
      ++line;
      start = i + 1;
    }
  }
  const auto line_of = [&](const std::string& s) { return s.substr(start, s.find('\n', start) - start); };
  return "line " + std::to_string(line) + ":\n  first:  " + line_of(a) + "\n  second: " + line_of(b);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cablecell::model;
  // Seed cells name meshes by paths relative to their own folder: the copies are found here.
  static const std::filesystem::path base = [] {
    const auto& folder = cablecell::fuzz::private_folder();
    cablecell::fuzz::copy_seed_meshes(folder);
    return folder;
  }();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto loaded = cell_from_json_text(text, base);
  if (!loaded.ok()) {
    if (loaded.problems.empty()) fail("a refusal must say why", "");
    if (loaded.value) fail("a refused cell must not be returned", problems_text(loaded.problems));
    return 0;
  }
  const std::string saved = cell_to_json_text(*loaded.value);
  const auto again = cell_from_json_text(saved, base);
  if (!again.ok()) fail("a saved cell does not load again:", problems_text(again.problems) + saved);
  const std::string resaved = cell_to_json_text(*again.value);
  if (resaved != saved) fail("save, load, save changes the text at", first_difference(saved, resaved));
  return 0;
}
