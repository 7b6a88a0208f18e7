// SPDX-License-Identifier: GPL-3.0-or-later
// What the fuzz targets that read files share: a folder of the process's own for the files they
// write (the readers take paths), and the mesh files the seed cells name, copied into it so that a
// cell loaded with that folder as its base finds them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace cablecell::fuzz {

namespace detail {
inline std::filesystem::path& folder_path() {
  static std::filesystem::path path;
  return path;
}
inline void remove_private_folder() {
  std::error_code ignored;
  std::filesystem::remove_all(folder_path(), ignored);
}
}  // namespace detail

// Made on first use (mode 0700, so no other user can swap a file in between a write and a read)
// and removed at a normal exit; each process of `-jobs` or `-fork` gets its own.
inline const std::filesystem::path& private_folder() {
  auto& path = detail::folder_path();
  if (path.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "cablecell-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("cablecell fuzz: mkdtemp");
      std::abort();
    }
    path = pattern;
    std::atexit(detail::remove_private_folder);
  }
  return path;
}

// Replaces `file` with exactly these bytes; a failure to write is the machine's, not a finding,
// but it would make every later run meaningless, so it stops the fuzzer.
inline void write_file(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "cablecell fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

// The meshes of tests/data/meshes and tests/data/bad, which seed cells name by relative paths.
inline void copy_seed_meshes(const std::filesystem::path& folder) {
#ifdef CABLECELL_SOURCE_DIR
  const std::filesystem::path data = std::filesystem::path(CABLECELL_SOURCE_DIR) / "tests" / "data";
  for (const auto* sub : {"meshes", "bad"}) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(data / sub, ec)) {
      const auto extension = entry.path().extension();
      if (!entry.is_regular_file() || (extension != ".stl" && extension != ".obj")) continue;
      std::filesystem::copy_file(entry.path(), folder / entry.path().filename(),
                                 std::filesystem::copy_options::overwrite_existing, ec);
    }
  }
#else
  (void)folder;
#endif
}

}  // namespace cablecell::fuzz
