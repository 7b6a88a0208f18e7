// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/mesh.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;

const fs::path kMeshes = fs::path(CABLECELL_TEST_DATA_DIR) / "meshes";

// A fresh folder per test for generated files.
class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("cablecell-mesh-io-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path path = dir_ / name;
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
  }

  fs::path dir_;
};

void put_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFFU));
}
void put_float(std::string& out, float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  put_u32(out, bits);
}

// Binary STL of the tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) with the given 80-byte header.
std::string binary_tetrahedron(const std::string& header, int declared_count = 4) {
  const std::array<std::array<float, 3>, 4> v{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const std::array<std::array<int, 3>, 4> f{{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  std::string out = header;
  out.resize(80, ' ');
  put_u32(out, static_cast<std::uint32_t>(declared_count));
  for (const auto& t : f) {
    for (int k = 0; k < 3; ++k) put_float(out, 0.0F);  // normals are recomputed, not read
    for (int k : t) {
      for (float c : v[static_cast<std::size_t>(k)]) put_float(out, c);
    }
    out.push_back('\0');
    out.push_back('\0');
  }
  return out;
}

void expect_tetrahedron(const TriangleMesh& mesh) {
  ASSERT_EQ(mesh.triangles.size(), 4U);
  // Shared corners are merged: 4 distinct vertices.
  ASSERT_EQ(mesh.vertices.size(), 4U);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) sum += v;
  EXPECT_EQ(sum, Eigen::Vector3d(1, 1, 1));
  // The first facet is (0,0,0), (0,1,0), (1,0,0).
  EXPECT_EQ(mesh.vertices[static_cast<std::size_t>(mesh.triangles[0][1])], Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(mesh.vertices[static_cast<std::size_t>(mesh.triangles[0][2])], Eigen::Vector3d(1, 0, 0));
}

// The single problem's message, checked to name the file.
std::string single_problem(const Loaded<TriangleMesh>& loaded, const fs::path& path) {
  EXPECT_FALSE(loaded.ok());
  EXPECT_FALSE(loaded.value.has_value());
  if (loaded.problems.size() != 1) {
    ADD_FAILURE() << "expected one problem, got " << loaded.problems.size();
    return {};
  }
  const Problem& p = loaded.problems.front();
  EXPECT_EQ(p.value, path.string());
  EXPECT_NE(p.message.find(path.filename().string()), std::string::npos) << p.message;
  return p.message;
}

TEST_F(MeshIo, ReadsAsciiStl) {
  const auto loaded = read_mesh(kMeshes / "tetrahedron.stl");
  ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
  expect_tetrahedron(*loaded.value);
}

TEST_F(MeshIo, ReadsBinaryStl) {
  const auto loaded = read_mesh(write("tet.stl", binary_tetrahedron("exported by a CAD tool")));
  ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
  expect_tetrahedron(*loaded.value);
}

TEST_F(MeshIo, ReadsBinaryStlWhoseHeaderStartsWithSolid) {
  const auto loaded = read_mesh(write("tet.STL", binary_tetrahedron("solid tetrahedron")));
  ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
  expect_tetrahedron(*loaded.value);
}

TEST_F(MeshIo, ReadsAsciiStlWithSeveralSolidsAndOddSpacing) {
  const std::string text =
      "solid a\r\n facet normal 0 0 1\r\n\touter   loop\r\n vertex 0 0 0\r\n VERTEX 1e0 0 0\r\n vertex 0 +1 "
      "0\r\n"
      " endloop\r\n endfacet\r\nendsolid a\r\nsolid b\n facet normal 0 0 1\n outer loop\n vertex 0 0 1\n"
      " vertex 1 0 1\n vertex 0 1 1\n endloop\n endfacet\nendsolid\n";
  const auto loaded = read_mesh(write("two.stl", text));
  ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
  EXPECT_EQ(loaded.value->triangles.size(), 2U);
  EXPECT_EQ(loaded.value->vertices.size(), 6U);
  EXPECT_EQ(loaded.value->vertices[2], Eigen::Vector3d(0, 1, 0));
}

TEST_F(MeshIo, ReadsObjWithQuadsNegativeAndSlashedIndices) {
  const auto loaded = read_mesh(kMeshes / "unit_cube.obj");
  ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
  const auto& mesh = *loaded.value;
  EXPECT_EQ(mesh.vertices.size(), 8U);
  ASSERT_EQ(mesh.triangles.size(), 12U);  // 6 quads, 2 triangles each
  // The first quad "1/1/1 4/1/1 3/1/1 2/1/1" fans into (1,4,3) and (1,3,2), zero-based.
  EXPECT_EQ(mesh.triangles[0], (std::array<int, 3>{0, 3, 2}));
  EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{0, 2, 1}));
  // "f -5 -1 -2 -6" after 8 vertices is the face 4 8 7 3.
  EXPECT_EQ(mesh.triangles[8], (std::array<int, 3>{3, 7, 6}));
  EXPECT_EQ(mesh.triangles[9], (std::array<int, 3>{3, 6, 2}));
  // Every triangle's normal points away from the cube's centre (the file is outward-wound).
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const auto& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const auto& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    EXPECT_GT((b - a).cross(c - a).dot(centroid - Eigen::Vector3d(0.5, 0.5, 0.5)), 0.0);
  }
}

TEST_F(MeshIo, MissingFileNamesTheFile) {
  const fs::path path = dir_ / "nowhere.stl";
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(MeshIo, UnknownExtension) {
  const fs::path path = write("cube.ply", "ply\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find(".ply"), std::string::npos) << message;
}

TEST_F(MeshIo, EmptyFile) {
  const fs::path path = write("empty.obj", "");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("empty"), std::string::npos) << message;
}

TEST_F(MeshIo, TruncatedBinaryStlGivesTheDeclaredAndActualSizes) {
  std::string bytes = binary_tetrahedron("binary");
  bytes.resize(bytes.size() - 30);
  const fs::path path = write("cut.stl", bytes);
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("declares 4 triangles (284 bytes)"), std::string::npos) << message;
  EXPECT_NE(message.find("254 bytes"), std::string::npos) << message;
}

TEST_F(MeshIo, HugeDeclaredTriangleCountDoesNotAllocate) {
  const fs::path path = write("liar.stl", binary_tetrahedron("binary", 0x7FFFFFFF));
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("declares 2147483647 triangles"), std::string::npos) << message;
}

TEST_F(MeshIo, MoreTrianglesThanTheLimitAreRefusedBeforeTheyAreStored) {
  // A binary STL one triangle over the limit: the count follows from the file size.
  std::string bytes = binary_tetrahedron("binary", static_cast<int>(kMaxMeshTriangles + 1));
  const std::string record = bytes.substr(84, 50);
  bytes.reserve(84 + 50 * (kMaxMeshTriangles + 1));
  for (std::size_t t = 4; t < kMaxMeshTriangles + 1; ++t) bytes += record;
  const fs::path stl = write("dense.stl", bytes);
  std::string message = single_problem(read_mesh(stl), stl);
  EXPECT_NE(message.find("more than 1000000 triangles"), std::string::npos) << message;

  // An OBJ whose last face is the one too many, named by its line.
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  obj.reserve(obj.size() + 8 * (kMaxMeshTriangles + 1));
  for (std::size_t t = 0; t < kMaxMeshTriangles + 1; ++t) obj += "f 1 2 3\n";
  const fs::path dense_obj = write("dense.obj", obj);
  message = single_problem(read_mesh(dense_obj), dense_obj);
  EXPECT_NE(message.find("line " + std::to_string(3 + kMaxMeshTriangles + 1) + ": the mesh has more than"),
            std::string::npos)
      << message;
  // One quad fewer than the limit allows becomes two triangles: at the limit, accepted.
  std::string at_limit = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  for (std::size_t t = 0; t < kMaxMeshTriangles / 2; ++t) at_limit += "f 1 2 4 3\n";
  const auto read = read_mesh(write("at-limit.obj", at_limit));
  ASSERT_TRUE(read.ok()) << read.problems.front().message;
  EXPECT_EQ(read.value->triangles.size(), kMaxMeshTriangles);
}

TEST_F(MeshIo, BinaryStlWithNonFiniteCoordinate) {
  std::string bytes = binary_tetrahedron("binary");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 84 + 50 + 12 + 4, &nan, sizeof nan);  // second triangle, first vertex y
  const fs::path path = write("nan.stl", bytes);
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("triangle 2"), std::string::npos) << message;
}

TEST_F(MeshIo, TruncatedAsciiStlNamesTheLastLine) {
  const fs::path path =
      write("cut.stl",
            "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
            "endloop\nendfacet\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("line 8"), std::string::npos) << message;
  EXPECT_NE(message.find("endsolid"), std::string::npos) << message;
}

TEST_F(MeshIo, AsciiStlBadCoordinateNamesTheLine) {
  const fs::path path =
      write("bad.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zero 0\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("line 5"), std::string::npos) << message;
  EXPECT_NE(message.find("'zero'"), std::string::npos) << message;
}

TEST_F(MeshIo, AsciiStlFacetWithFourVertices) {
  const fs::path path =
      write("quad.stl",
            "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
            "vertex 1 1 0\nendloop\nendfacet\nendsolid a\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("line 7"), std::string::npos) << message;
}

TEST_F(MeshIo, TextThatIsNeitherStlNorBinary) {
  const fs::path path = write("notes.stl", std::string(200, 'x'));
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("200 bytes"), std::string::npos) << message;
}

TEST_F(MeshIo, ObjIndexOutOfRangeNamesTheLine) {
  const fs::path path = write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("line 5"), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
}

TEST_F(MeshIo, ACoordinateBeyondAnyHallIsRefusedWithItsVertex) {
  // 3e38 is a finite float: a binary STL can hold it, and the world box would overflow.
  const fs::path path = write("huge.obj", "v 0 0 0\nv 1 0 0\nv 0 3e38 0\nf 1 2 3\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("vertex 3 has a coordinate of 3e+38 in size; at most 1e9 is read"),
            std::string::npos)
      << message;
  // At the limit, in mm for a 1000 km hall: read.
  EXPECT_TRUE(read_mesh(write("large.obj", "v 0 0 0\nv 1e9 0 0\nv 0 -1e9 0\nf 1 2 3\n")).ok());
}

TEST_F(MeshIo, ObjNegativeIndexBeforeTheFirstVertex) {
  const fs::path path = write("bad.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
}

TEST_F(MeshIo, ObjZeroIndexAndShortFaceAndBadVertex) {
  for (const auto& [text, line] :
       {std::pair<std::string, std::string>{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4"},
        {"v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3"},
        {"v 0 0\n", "line 1"},
        {"v 0 0 inf\n", "line 1"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3a\n", "line 4"}}) {
    const fs::path path = write("bad.obj", text);
    const std::string message = single_problem(read_mesh(path), path);
    EXPECT_NE(message.find(line), std::string::npos) << text << " -> " << message;
  }
}

TEST_F(MeshIo, ObjWithoutFaces) {
  const fs::path path = write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  const std::string message = single_problem(read_mesh(path), path);
  EXPECT_NE(message.find("no triangles"), std::string::npos) << message;
}

TEST_F(MeshIo, RandomBytesNeverCrash) {
  std::mt19937 rng(20260101);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 400);
  int ok = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::string bytes(static_cast<std::size_t>(length(rng)), '\0');
    for (char& c : bytes) c = static_cast<char>(byte(rng));
    if (trial % 3 == 0) bytes.insert(0, "solid x\nfacet normal 0 0 1\n");
    if (trial % 3 == 1) bytes.insert(0, "v 1 2 3\nf 1 1 1\n");
    const std::string name = trial % 2 == 0 ? "random.stl" : "random.obj";
    const auto loaded = read_mesh(write(name, bytes));
    if (loaded.ok()) {
      ++ok;
      for (const auto& t : loaded.value->triangles) {
        for (int k : t) {
          EXPECT_GE(k, 0);
          EXPECT_LT(static_cast<std::size_t>(k), loaded.value->vertices.size());
        }
      }
    } else {
      ASSERT_FALSE(loaded.problems.empty());
      EXPECT_NE(loaded.problems.front().message.find(name), std::string::npos);
    }
  }
  // Garbage after a valid OBJ face is ignored unless it is a broken v or f line.
  EXPECT_GT(ok, 0);
}

}  // namespace
}  // namespace cablecell::model
