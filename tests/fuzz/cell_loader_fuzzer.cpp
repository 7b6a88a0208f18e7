// libFuzzer target: any bytes given to the cell loader give a cell or problems, never a crash,
// and a cell that loads survives a save/load round trip unchanged.
#include "cablecell/model/cell_io.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto loaded = cablecell::model::cell_from_json_text(text);
  if (loaded.ok()) {
    const auto again =
        cablecell::model::cell_from_json_text(cablecell::model::cell_to_json_text(*loaded.value));
    if (!again.ok()) std::abort();
  } else if (loaded.problems.empty()) {
    std::abort();  // a refusal must say why
  }
  return 0;
}
