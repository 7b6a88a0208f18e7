// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/file_access.hpp"
#include "cablecell/model/mesh.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <system_error>

namespace cablecell::model {
namespace {

constexpr std::size_t kStlHeaderBytes = 80;
constexpr std::size_t kStlPreambleBytes = 84;  // header + triangle count
constexpr std::size_t kStlTriangleBytes = 50;  // normal, 3 vertices (12 floats) + attribute

// Collects problems for one file; every message starts with the file name (and the line).
class Report {
 public:
  explicit Report(const std::filesystem::path& path) : path_(path) {}
  void fail(const std::string& what, std::size_t line = 0) {
    std::string message = path_.filename().string();
    if (message.empty()) message = path_.string();
    if (line > 0) message += ", line " + std::to_string(line);
    message += ": " + what;
    problems_.push_back(Problem{"", path_.string(), std::move(message)});
  }
  [[nodiscard]] bool failed() const { return !problems_.empty(); }
  Problems take() { return std::move(problems_); }

 private:
  std::filesystem::path path_;
  Problems problems_;
};

// Merges bit-identical vertices: STL repeats every vertex per facet, and shared vertices let
// later stages see which triangles are neighbours.
class VertexPool {
 public:
  explicit VertexPool(std::vector<Eigen::Vector3d>& vertices) : vertices_(vertices) {}
  int add(const Eigen::Vector3d& v) {
    const Key key{std::bit_cast<std::uint64_t>(v.x() + 0.0), std::bit_cast<std::uint64_t>(v.y() + 0.0),
                  std::bit_cast<std::uint64_t>(v.z() + 0.0)};
    const auto [it, inserted] = index_.try_emplace(key, static_cast<int>(vertices_.size()));
    if (inserted) vertices_.push_back(v);
    return it->second;
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  std::vector<Eigen::Vector3d>& vertices_;
  std::map<Key, int> index_;
};

bool read_file(const std::filesystem::path& path, std::string& bytes, Report& report) {
  std::string why;
  if (!read_regular_file(path, kMaxMeshFileBytes, bytes, &why)) {
    report.fail(why == std::strerror(ENOENT) ? std::string("the mesh file does not exist") : why);
    return false;
  }
  if (bytes.empty()) {
    report.fail("the file is empty");
    return false;
  }
  return true;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Splits one line into whitespace-separated tokens (views into the line).
void tokenize(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

bool parse_double(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool parse_int(std::string_view text, long long& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

std::string in_quotes(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  out += text.size() > kMax ? std::string(text.substr(0, kMax)) + "..." : std::string(text);
  out += "'";
  return out;
}

// Reads three coordinates from tokens[first..first+2].
bool parse_point(const std::vector<std::string_view>& tokens, std::size_t first, Eigen::Vector3d& p,
                 std::string& error) {
  if (tokens.size() < first + 3) {
    error = "expected 3 coordinates, found " + std::to_string(tokens.size() - std::min(first, tokens.size()));
    return false;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    double v = 0;
    if (!parse_double(tokens[first + k], v)) {
      error = "coordinate " + in_quotes(tokens[first + k]) + " is not a number";
      return false;
    }
    if (!std::isfinite(v)) {
      error = "coordinate " + in_quotes(tokens[first + k]) + " is not finite";
      return false;
    }
    p[static_cast<Eigen::Index>(k)] = v;
  }
  return true;
}

// Calls f(line_number, line) for each line of the text.
template <typename F>
void for_each_line(std::string_view text, F&& f) {
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    if (!f(line_number, text.substr(start, end - start))) return;
    start = end + 1;
  }
}

// ---------------------------------------------------------------- STL

// STL stores little-endian numbers whatever the machine.
std::uint32_t read_u32(const char* p) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) value = (value << 8U) | static_cast<unsigned char>(p[k]);
  return value;
}

// A binary STL may begin with "solid" too (many exporters write it into the header), so the
// size formula decides; a file that fits it but is plain text after the header is ASCII.
bool looks_binary_stl(const std::string& bytes) {
  if (bytes.size() < kStlPreambleBytes) return false;
  const std::uint32_t count = read_u32(bytes.data() + kStlHeaderBytes);
  const std::uint64_t expected = kStlPreambleBytes + std::uint64_t{kStlTriangleBytes} * count;
  if (expected != bytes.size()) return false;
  const bool says_solid = lower(bytes.substr(0, 5)) == "solid";
  if (!says_solid) return true;
  return std::any_of(bytes.begin() + static_cast<std::ptrdiff_t>(kStlPreambleBytes), bytes.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u >= 0x80 || (u < 0x20 && !is_space(c));
  });
}

bool starts_with_solid(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i])) ++i;
  return lower(bytes.substr(i, 5)) == "solid";
}

float read_float(const char* p) { return std::bit_cast<float>(read_u32(p)); }

// Checked as triangles are read, before they are stored, so that a huge file costs no more.
bool too_many_triangles(std::size_t count, Report& report, std::size_t line = 0) {
  if (count <= kMaxMeshTriangles) return false;
  const std::string message = "the mesh has more than " + std::to_string(kMaxMeshTriangles) +
                              " triangles, the most Cablecell reads from one mesh; collision geometry "
                              "needs far fewer: simplify it (a quadric decimation, for example)";
  report.fail(message, line);
  return true;
}

void read_binary_stl(const std::string& bytes, TriangleMesh& mesh, Report& report) {
  const std::size_t count = (bytes.size() - kStlPreambleBytes) / kStlTriangleBytes;
  if (too_many_triangles(count, report)) return;
  mesh.triangles.reserve(count);
  VertexPool pool(mesh.vertices);
  for (std::size_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + kStlPreambleBytes + t * kStlTriangleBytes;
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d v;
      for (int c = 0; c < 3; ++c) {
        v[c] = static_cast<double>(read_float(record + 12 + 12 * k + 4 * c));
      }
      if (!v.allFinite()) {
        report.fail("triangle " + std::to_string(t + 1) + " has a non-finite vertex coordinate");
        return;
      }
      triangle[static_cast<std::size_t>(k)] = pool.add(v);
    }
    mesh.triangles.push_back(triangle);
  }
}

void read_ascii_stl(std::string_view text, TriangleMesh& mesh, Report& report) {
  // The grammar: solid [name] { facet normal n n n  outer loop  vertex x y z (x3)  endloop  endfacet }
  // endsolid
  enum class State { BeforeSolid, InSolid, InFacet, InLoop, AfterLoop, Done };
  State state = State::BeforeSolid;
  VertexPool pool(mesh.vertices);
  std::array<int, 3> triangle{};
  int vertices_in_loop = 0;
  std::vector<std::string_view> tokens;
  std::size_t last_line = 0;
  for_each_line(text, [&](std::size_t line_number, std::string_view line) {
    last_line = line_number;
    tokenize(line, tokens);
    if (tokens.empty()) return true;
    const std::string keyword = lower(std::string(tokens[0]));
    auto unexpected = [&](const char* expected) {
      report.fail("expected " + std::string(expected) + ", found " + in_quotes(tokens[0]), line_number);
      return false;
    };
    switch (state) {
      case State::BeforeSolid:
        if (keyword != "solid") return unexpected("'solid'");
        state = State::InSolid;
        return true;
      case State::InSolid:
        if (keyword == "endsolid") {
          state = State::Done;
          return true;
        }
        if (keyword != "facet") return unexpected("'facet' or 'endsolid'");
        state = State::InFacet;
        return true;
      case State::InFacet:
        if (keyword != "outer" || tokens.size() < 2 || lower(std::string(tokens[1])) != "loop") {
          return unexpected("'outer loop'");
        }
        state = State::InLoop;
        vertices_in_loop = 0;
        return true;
      case State::InLoop: {
        if (keyword == "endloop") {
          if (vertices_in_loop != 3) {
            report.fail("a facet has " + std::to_string(vertices_in_loop) + " vertices (STL facets have 3)",
                        line_number);
            return false;
          }
          state = State::AfterLoop;
          return true;
        }
        if (keyword != "vertex") return unexpected("'vertex' or 'endloop'");
        if (vertices_in_loop == 3) {
          report.fail("a facet has more than 3 vertices (STL facets have 3)", line_number);
          return false;
        }
        Eigen::Vector3d v;
        std::string error;
        if (!parse_point(tokens, 1, v, error)) {
          report.fail("vertex: " + error, line_number);
          return false;
        }
        triangle[static_cast<std::size_t>(vertices_in_loop++)] = pool.add(v);
        return true;
      }
      case State::AfterLoop:
        if (keyword != "endfacet") return unexpected("'endfacet'");
        if (too_many_triangles(mesh.triangles.size() + 1, report, line_number)) return false;
        mesh.triangles.push_back(triangle);
        state = State::InSolid;
        return true;
      case State::Done:
        // Some exporters write several solids into one file.
        if (keyword != "solid") return unexpected("end of file or 'solid'");
        state = State::InSolid;
        return true;
    }
    return false;
  });
  if (report.failed()) return;
  if (state != State::Done)
    report.fail("the file ends inside a solid (missing 'endsolid'); it looks truncated", last_line);
}

void read_stl(const std::string& bytes, TriangleMesh& mesh, Report& report) {
  if (looks_binary_stl(bytes)) {
    read_binary_stl(bytes, mesh, report);
    return;
  }
  if (starts_with_solid(bytes)) {
    read_ascii_stl(bytes, mesh, report);
    return;
  }
  if (bytes.size() < kStlPreambleBytes) {
    report.fail("the file has " + std::to_string(bytes.size()) +
                " bytes: too short for a binary STL (at least 84) and it does not start with 'solid'");
    return;
  }
  const std::uint32_t count = read_u32(bytes.data() + kStlHeaderBytes);
  report.fail("binary STL declares " + std::to_string(count) + " triangles (" +
              std::to_string(kStlPreambleBytes + std::uint64_t{kStlTriangleBytes} * count) +
              " bytes) but the file has " + std::to_string(bytes.size()) +
              " bytes; it is truncated or not an STL file");
}

// ---------------------------------------------------------------- OBJ

void read_obj(std::string_view text, TriangleMesh& mesh, Report& report) {
  std::vector<std::string_view> tokens;
  std::vector<int> face;
  struct PendingTriangle {
    std::array<long long, 3> index;
    std::size_t line;
  };
  std::vector<PendingTriangle> pending;
  for_each_line(text, [&](std::size_t line_number, std::string_view line) {
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    tokenize(line, tokens);
    if (tokens.empty()) return true;
    const std::string_view keyword = tokens[0];
    if (keyword == "v") {
      Eigen::Vector3d v;
      std::string error;
      if (!parse_point(tokens, 1, v, error)) {
        report.fail("vertex: " + error, line_number);
        return false;
      }
      mesh.vertices.push_back(v);
      return true;
    }
    if (keyword != "f") return true;  // vt, vn, g, o, s, usemtl, mtllib, l...: not geometry we need
    if (tokens.size() < 4) {
      report.fail("a face needs at least 3 vertices, found " + std::to_string(tokens.size() - 1),
                  line_number);
      return false;
    }
    std::vector<long long> indices;
    indices.reserve(tokens.size() - 1);
    for (std::size_t k = 1; k < tokens.size(); ++k) {
      // "v", "v/vt", "v/vt/vn" or "v//vn": the position index comes first.
      const std::string_view position = tokens[k].substr(0, tokens[k].find('/'));
      long long index = 0;
      if (!parse_int(position, index) || index == 0) {
        report.fail(
            "face vertex " + in_quotes(tokens[k]) + " is not a valid vertex index (1-based, or negative)",
            line_number);
        return false;
      }
      if (index < 0) {
        // Relative to the vertices read so far: -1 is the last one.
        const auto resolved = static_cast<long long>(mesh.vertices.size()) + index + 1;
        if (resolved < 1) {
          report.fail("face vertex " + in_quotes(tokens[k]) + " points before the first vertex (" +
                          std::to_string(mesh.vertices.size()) + " vertices so far)",
                      line_number);
          return false;
        }
        index = resolved;
      }
      indices.push_back(index);
    }
    // Polygons become a fan around their first vertex (exact for convex planar faces).
    if (indices.size() > 2 && too_many_triangles(pending.size() + indices.size() - 2, report, line_number))
      return false;
    for (std::size_t k = 1; k + 1 < indices.size(); ++k) {
      pending.push_back(PendingTriangle{{indices[0], indices[k], indices[k + 1]}, line_number});
    }
    return true;
  });
  if (report.failed()) return;
  const auto vertex_count = static_cast<long long>(mesh.vertices.size());
  mesh.triangles.reserve(pending.size());
  for (const auto& t : pending) {
    std::array<int, 3> triangle{};
    for (std::size_t k = 0; k < 3; ++k) {
      if (t.index[k] > vertex_count) {
        report.fail("face vertex " + std::to_string(t.index[k]) + " is out of range (the file has " +
                        std::to_string(vertex_count) + " vertices)",
                    t.line);
        return;
      }
      triangle[k] = static_cast<int>(t.index[k] - 1);
    }
    mesh.triangles.push_back(triangle);
  }
}

}  // namespace

Loaded<TriangleMesh> read_mesh(const std::filesystem::path& path) {
  Report report(path);
  Loaded<TriangleMesh> result;
  const std::string extension = lower(path.extension().string());
  if (extension != ".stl" && extension != ".obj") {
    report.fail("unknown mesh format " + in_quotes(path.extension().string()) + " (expected .stl or .obj)");
    result.problems = report.take();
    return result;
  }
  std::string bytes;
  if (!read_file(path, bytes, report)) {
    result.problems = report.take();
    return result;
  }
  TriangleMesh mesh;
  if (extension == ".stl") {
    read_stl(bytes, mesh, report);
  } else {
    read_obj(bytes, mesh, report);
  }
  if (!report.failed() && mesh.triangles.empty()) report.fail("the mesh has no triangles");
  if (!report.failed()) {
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
      const double size = mesh.vertices[k].cwiseAbs().maxCoeff();
      if (size > kMaxMeshCoordinate) {
        std::array<char, 32> text{};
        std::snprintf(text.data(), text.size(), "%g", size);
        report.fail(
            "vertex " + std::to_string(k + 1) + " has a coordinate of " + text.data() +
            " in size; at most 1e9 is read (in any unit: no hall is larger), so that the world box and "
            "the distances stay finite");
        break;
      }
    }
  }
  if (!report.failed() && mesh.vertices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    report.fail("the mesh has too many vertices");
  }
  if (report.failed()) {
    result.problems = report.take();
    return result;
  }
  result.value = std::move(mesh);
  return result;
}

}  // namespace cablecell::model
