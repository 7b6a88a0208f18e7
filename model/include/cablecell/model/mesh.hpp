// SPDX-License-Identifier: GPL-3.0-or-later
// Triangle meshes for obstacles and platform collision shapes, read from STL (ASCII or binary)
// and Wavefront OBJ files. Coordinates are taken as written (metres in the cell's frame before
// the MeshShape placement is applied).
#pragma once

#include "cablecell/model/diagnostics.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <filesystem>
#include <vector>

namespace cablecell::model {

// The largest vertex coordinate read, in the file's unit (a mesh in mm with scale 0.001 is fine).
inline constexpr double kMaxMeshCoordinate = 1e9;
// The most triangles read from one mesh file. Collision geometry of a hall needs far fewer; the
// limit keeps loading and the interference checker's build to seconds and under a gigabyte
// (docs/performance.md) where a 256 MiB STL (5.4 million triangles) took minutes and 4.7 GB.
inline constexpr std::size_t kMaxMeshTriangles = 1'000'000;

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise outward
};

// Reads an STL (.stl, ASCII or binary, told apart by content, not by the "solid" prefix) or an
// OBJ (.obj: v and f lines; polygons fan-triangulated; negative and v/vt/vn indices) file.
// On failure, value is empty and each Problem has: pointer "" (the caller knows which field
// named the file and sets it), value = the path as given, message = "<file>[, line N]: what is
// wrong". A mesh without triangles or with more than kMaxMeshTriangles, a non-finite coordinate,
// one beyond kMaxMeshCoordinate or an out-of-range index is a Problem. Never throws for bad content;
// allocation is bounded by the file size.
Loaded<TriangleMesh> read_mesh(const std::filesystem::path& path);

}  // namespace cablecell::model
