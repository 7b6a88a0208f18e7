// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the mesh reader (STL binary and ASCII, OBJ) on any file. The first byte picks
// the extension (even: .stl, odd: .obj), the rest is the file. A mesh that reads has triangles whose
// indices name its vertices, finite vertices, and no more vertices or triangles than the file has
// bytes (allocation bounded by the file size); a refusal says why, names the file and returns no
// mesh.
#include "cablecell/model/mesh.hpp"
#include "fuzz_support.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "mesh_reader_fuzzer: %s %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto& folder = cablecell::fuzz::private_folder();
  const auto file = folder / ((data[0] & 1U) == 0 ? "mesh.stl" : "mesh.obj");
  const std::size_t bytes = size - 1;
  cablecell::fuzz::write_file(file, data + 1, bytes);
  const auto mesh = cablecell::model::read_mesh(file);
  if (!mesh.ok()) {
    if (mesh.problems.empty()) fail("a refusal must say why");
    if (mesh.value) fail("a refused mesh must not be returned");
    for (const auto& p : mesh.problems) {
      if (!p.pointer.empty()) fail("the pointer is the caller's to set, found", p.pointer);
      if (p.value != file.string()) fail("the value must be the path, found", p.value);
      if (p.message.rfind(file.filename().string(), 0) != 0)
        fail("the message must name the file:", p.message);
    }
    return 0;
  }
  const auto& m = *mesh.value;
  if (m.triangles.empty()) fail("a mesh without triangles was accepted");
  if (m.vertices.size() > bytes || m.triangles.size() > bytes) {
    fail("more vertices or triangles than the file has bytes:",
         std::to_string(m.vertices.size()) + " vertices, " + std::to_string(m.triangles.size()) +
             " triangles from " + std::to_string(bytes) + " bytes");
  }
  for (const auto& v : m.vertices) {
    if (!v.allFinite()) fail("a non-finite vertex was accepted");
  }
  for (const auto& t : m.triangles) {
    for (const int i : t) {
      if (i < 0 || static_cast<std::size_t>(i) >= m.vertices.size()) {
        fail("a triangle index is out of range:", std::to_string(i));
      }
    }
  }
  return 0;
}
