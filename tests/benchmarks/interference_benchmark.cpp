// SPDX-License-Identifier: GPL-3.0-or-later
// One interference check at one pose: the paper cell (8 cables, cube, no obstacles: closed forms
// only) and the same cell with mesh, cylinder and box obstacles (FCL on the path).
#include "cablecell/compute/interference.hpp"

#include "../support/paper_cell.hpp"
#include "../support/performance_poses.hpp"

#include <benchmark/benchmark.h>

#include "cablecell/model/mesh.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

void run(benchmark::State& state, const model::Cell& cell, bool first_only) {
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const ParameterVector r = ParameterVector::Constant(4, 2.0);  // interference free in the paper cell
  std::vector<Pose> poses = testing::performance_poses(cell);
  std::vector<CableChords> chords;
  for (const Pose& pose : poses) chords.push_back(cable_chords(geometry, r, pose));
  std::size_t k = 0;
  std::int64_t contacts = 0;
  for (auto _ : state) {
    const auto result = checker.check(chords[k], poses[k], first_only);
    contacts += static_cast<std::int64_t>(result.contacts.size());
    benchmark::DoNotOptimize(result.margin);
    k = k + 1 == poses.size() ? 0 : k + 1;
  }
  state.counters["contacts_per_check"] =
      benchmark::Counter(static_cast<double>(contacts), benchmark::Counter::kAvgIterations);
}

void BM_PaperCellCheck(benchmark::State& state) { run(state, testing::paper_cell(), false); }
void BM_PaperCellCheckFirstOnly(benchmark::State& state) { run(state, testing::paper_cell(), true); }

model::Cell cell_with_obstacles() {
  auto cell = testing::paper_cell();
  const std::string cube =
      (std::filesystem::path(CABLECELL_SOURCE_DIR) / "tests/data/meshes/unit_cube.obj").string();
  // A duct (12-triangle mesh) under the ceiling above the workspace, a column and a crate
  // beside it: the cables pass within a few metres, so the bounding-box test does not skip them.
  cell.building.obstacles = {
      model::Obstacle{"duct", "duct", model::MeshShape{cube, Vec3(-8, -7.5, 5.4), Vec3::Zero(), 0.6}},
      model::Obstacle{"column", "column", model::CylinderShape{Vec3(7.5, -6.5, 3.1), 0.3, 6.4, Vec3::Zero()}},
      model::Obstacle{"crate", "crate", model::BoxShape{Vec3(0, 5, 0.4), Vec3(1.5, 1, 1), Vec3::Zero()}}};
  return cell;
}

void BM_WithMeshCylinderAndBoxObstacles(benchmark::State& state) { run(state, cell_with_obstacles(), false); }

model::Cell cell_with_mesh_only() {
  auto cell = testing::paper_cell();
  const std::string cube =
      (std::filesystem::path(CABLECELL_SOURCE_DIR) / "tests/data/meshes/unit_cube.obj").string();
  cell.building.obstacles = {
      model::Obstacle{"duct", "duct", model::MeshShape{cube, Vec3(-8, -7.5, 5.4), Vec3::Zero(), 0.6}}};
  return cell;
}

void BM_WithOneMeshObstacle(benchmark::State& state) { run(state, cell_with_mesh_only(), false); }

// The feasibility target's share: all 144 poses of the performance set, one check each.
void BM_PaperCellAll144Poses(benchmark::State& state) {
  const auto cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const ParameterVector r = ParameterVector::Constant(4, 2.0);
  const std::vector<Pose> poses = testing::performance_poses(cell);
  std::vector<CableChords> chords;
  for (const Pose& pose : poses) chords.push_back(cable_chords(geometry, r, pose));
  for (auto _ : state) {
    double margin = 1e9;
    for (std::size_t k = 0; k < poses.size(); ++k)
      margin = std::min(margin, checker.check(chords[k], poses[k], true).margin);
    benchmark::DoNotOptimize(margin);
  }
}

// A mesh at the most triangles read (model::kMaxMeshTriangles), a binary STL of a crumpled sheet
// under the ceiling: reading it and building the checker's bounding-volume tree, as every command
// and the designer do once per cell.
std::filesystem::path mesh_at_the_triangle_limit() {
  const auto path = std::filesystem::temp_directory_path() / "cablecell-benchmark-1M-triangles.stl";
  std::string bytes(80, ' ');
  auto put_u32 = [&bytes](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xFFU));
  };
  auto put_float = [&put_u32](float f) { put_u32(std::bit_cast<std::uint32_t>(f)); };
  const auto count = static_cast<std::uint32_t>(model::kMaxMeshTriangles);
  put_u32(count);
  const auto side = static_cast<std::uint32_t>(std::ceil(std::sqrt(static_cast<double>(count))));
  for (std::uint32_t t = 0; t < count; ++t) {
    const float x = -4.0F + 8.0F * static_cast<float>(t % side) / static_cast<float>(side);
    const float y = -4.0F + 8.0F * static_cast<float>(t / side) / static_cast<float>(side);
    const float z = 5.5F + 0.01F * static_cast<float>((t * 7919U) % 13U);
    for (int k = 0; k < 3; ++k) put_float(0.0F);
    for (const float c : {x, y, z, x + 0.008F, y, z, x, y + 0.008F, z + 0.004F}) put_float(c);
    bytes.append(2, '\0');
  }
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

void BM_ReadAndBuildMeshAtTheTriangleLimit(benchmark::State& state) {
  const auto path = mesh_at_the_triangle_limit();
  auto cell = testing::paper_cell();
  cell.building.obstacles = {
      model::Obstacle{"sheet", "sheet", model::MeshShape{path.string(), Vec3::Zero(), Vec3::Zero(), 1.0}}};
  const CellGeometry geometry(cell);
  for (auto _ : state) {
    const InterferenceChecker checker(cell, geometry);
    benchmark::DoNotOptimize(&checker);
  }
  std::filesystem::remove(path);
  state.counters["triangles"] = static_cast<double>(model::kMaxMeshTriangles);
}

void BM_SegmentSegmentDistance(benchmark::State& state) {
  const Vec3 p0(-0.96, 1.29, -0.01), p1(-7, -8, 6.3), q0(0.28, -1.29, 2.07), q1(-5, -8, 6.3);
  Vec3 a, b;
  for (auto _ : state) benchmark::DoNotOptimize(segment_segment_distance(p0, p1, q0, q1, &a, &b));
}

void BM_SegmentBoxDistance(benchmark::State& state) {
  const Vec3 p0(-0.96, 1.29, -0.01), p1(-7, -8, 6.3), center(0, 0, 1), half(1, 1, 1);
  const Mat3 rot = Mat3::Identity();
  Vec3 on;
  for (auto _ : state) benchmark::DoNotOptimize(segment_box_distance(p0, p1, center, half, rot, &on));
}

}  // namespace

BENCHMARK(BM_PaperCellCheck);
BENCHMARK(BM_PaperCellCheckFirstOnly);
BENCHMARK(BM_PaperCellAll144Poses)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WithOneMeshObstacle);
BENCHMARK(BM_WithMeshCylinderAndBoxObstacles);
BENCHMARK(BM_ReadAndBuildMeshAtTheTriangleLimit)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SegmentSegmentDistance);
BENCHMARK(BM_SegmentBoxDistance);
