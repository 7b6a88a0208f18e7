// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/interference.hpp"

#include "cablecell/compute/rotation.hpp"
#include "cablecell/model/mesh.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <variant>

namespace cablecell::compute {

const char* to_string(ContactKind kind) {
  switch (kind) {
    case ContactKind::CableCable:
      return "cable-cable";
    case ContactKind::CablePlatform:
      return "cable-platform";
    case ContactKind::CableObstacle:
      return "cable-obstacle";
    case ContactKind::PlatformObstacle:
      return "platform-obstacle";
    case ContactKind::PlatformOutside:
      return "platform-outside";
  }
  return "unknown";
}

// ---------------------------------------------------------------- closed forms

double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, Vec3* on_p,
                                Vec3* on_q) {
  // Ericson, Real-Time Collision Detection, 5.1.9: minimise over (s, t) in [0, 1]², clamping
  // one parameter and re-solving the other.
  const Vec3 d1 = p1 - p0;
  const Vec3 d2 = q1 - q0;
  const Vec3 r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  constexpr double kTiny = 1e-300;
  double s = 0;
  double t = 0;
  if (a <= kTiny && e <= kTiny) {
    s = t = 0;
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      // Parallel segments: any s works as a start; the clamping below finds the closest pair.
      s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Vec3 cp = p0 + s * d1;
  const Vec3 cq = q0 + t * d2;
  if (on_p != nullptr) *on_p = cp;
  if (on_q != nullptr) *on_q = cq;
  return (cp - cq).norm();
}

namespace {

// Squared distance from the segment a + t·d (t in [0, 1], box frame) to the box |x_k| <= h_k, and
// the minimising t. Per axis the squared excess max(0, |x_k(t)| - h_k)² is a convex piecewise
// quadratic with breakpoints where x_k(t) = ±h_k; between breakpoints the sum is one quadratic
// whose minimum is closed form. Exact, no iteration, no allocation.
double segment_box_squared(const Vec3& a, const Vec3& d, const Vec3& h, double& t_best) {
  std::array<double, 8> knots{};
  int n = 0;
  knots[static_cast<std::size_t>(n++)] = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) continue;
    for (const double side : {-h[k], h[k]}) {
      const double t = (side - a[k]) / d[k];
      if (t > 0.0 && t < 1.0) knots[static_cast<std::size_t>(n++)] = t;
    }
  }
  knots[static_cast<std::size_t>(n++)] = 1.0;
  std::sort(knots.begin() + 1, knots.begin() + n - 1);

  double best = std::numeric_limits<double>::infinity();
  t_best = 0;
  for (int j = 0; j + 1 < n; ++j) {
    const double lo = knots[static_cast<std::size_t>(j)];
    const double hi = knots[static_cast<std::size_t>(j + 1)];
    const double mid = 0.5 * (lo + hi);
    // Active axes on this piece and their offsets c_k: excess = c_k + t·d_k.
    double dd = 0;
    double cd = 0;
    Vec3 c = Vec3::Zero();
    Vec3 active = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const double x = a[k] + mid * d[k];
      if (x > h[k]) {
        c[k] = a[k] - h[k];
      } else if (x < -h[k]) {
        c[k] = a[k] + h[k];
      } else {
        continue;
      }
      active[k] = 1.0;
      dd += d[k] * d[k];
      cd += c[k] * d[k];
    }
    const double t = dd > 0 ? std::clamp(-cd / dd, lo, hi) : lo;
    const Vec3 excess = (c + t * d).cwiseProduct(active);
    const double value = excess.squaredNorm();
    if (value < best) {
      best = value;
      t_best = t;
    }
    // Convex in t: once a piece's minimum lies inside it, later pieces cannot do better.
    if (t < hi) break;
  }
  return best;
}

}  // namespace

double segment_box_distance(const Vec3& p0, const Vec3& p1, const Vec3& center, const Vec3& half_extents,
                            const Mat3& rotation, Vec3* on_segment) {
  const Vec3 a = rotation.transpose() * (p0 - center);
  const Vec3 d = rotation.transpose() * (p1 - p0);
  double t = 0;
  const double squared = segment_box_squared(a, d, half_extents, t);
  if (on_segment != nullptr) *on_segment = p0 + t * (p1 - p0);
  return std::sqrt(squared);
}

// ---------------------------------------------------------------- the checker

namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A cable anchored on or inside the platform's surface must leave it at least this steeply; the
// piece of chord it needs to get clear at that angle is exempt (see anchor_exemption_length).
const double kAnchorExitSine = std::sin(5.0 * std::numbers::pi / 180.0);

struct Aabb {
  Vec3 lo = Vec3::Constant(kInfinity);
  Vec3 hi = Vec3::Constant(-kInfinity);
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  [[nodiscard]] double distance(const Aabb& other) const {
    return (lo - other.hi).cwiseMax(other.lo - hi).cwiseMax(0.0).norm();
  }
};

struct OrientedBox {
  Vec3 center = Vec3::Zero();
  Vec3 half = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  [[nodiscard]] Vec3 corner(int k) const {
    const Vec3 sign((k & 1) != 0 ? 1.0 : -1.0, (k & 2) != 0 ? 1.0 : -1.0, (k & 4) != 0 ? 1.0 : -1.0);
    return center + rotation * half.cwiseProduct(sign);
  }
};

// The 12 edges of a box as corner index pairs (corners numbered by their sign bits).
constexpr std::array<std::array<int, 2>, 12> kBoxEdges{
    {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

// Smallest distance from the 12 edges of `edges` to the box `solid`.
double edges_to_box(const OrientedBox& edges, const OrientedBox& solid, double best, Vec3* point) {
  std::array<Vec3, 8> corners;
  for (int k = 0; k < 8; ++k) corners[static_cast<std::size_t>(k)] = edges.corner(k);
  for (const auto& e : kBoxEdges) {
    Vec3 p;
    const double d =
        segment_box_distance(corners[static_cast<std::size_t>(e[0])], corners[static_cast<std::size_t>(e[1])],
                             solid.center, solid.half, solid.rotation, &p);
    if (d < best) {
      best = d;
      if (point != nullptr) *point = p;
      if (d == 0) break;
    }
  }
  return best;
}

// Distance between two boxes, 0 when they overlap. For disjoint convex polytopes a closest pair
// always has one point on an edge of one of them (vertex-face, edge-edge, or a parallel contact
// whose region ends on an edge); when boxes overlap, one contains the other or their surfaces cross,
// and a face-face crossing ends on an edge. So the minimum over the 24 edge-box distances is exact.
double box_box_gap(const OrientedBox& a, const OrientedBox& b, Vec3* point) {
  const double d = edges_to_box(a, b, kInfinity, point);
  return d == 0 ? 0 : edges_to_box(b, a, d, point);
}

fcl::Transform3d make_transform(const Mat3& rotation, const Vec3& translation) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = rotation;
  tf.translation() = translation;
  return tf;
}

// An FCL segment: a zero-radius capsule along z, centred, turned onto [p0, p1].
fcl::Transform3d segment_transform(const Vec3& p0, const Vec3& p1) {
  const Vec3 axis = p1 - p0;
  const double length = axis.norm();
  const Mat3 rot = length > 0
                       ? Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis / length).toRotationMatrix()
                       : Mat3::Identity();
  return make_transform(rot, 0.5 * (p0 + p1));
}

// FCL distance between two placed geometries; 0 when they touch or overlap (FCL then reports a
// negative value that is not a penetration depth unless asked for).
double fcl_distance(const fcl::CollisionGeometryd& g1, const fcl::Transform3d& tf1,
                    const fcl::CollisionGeometryd& g2, const fcl::Transform3d& tf2, Vec3* point) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = point != nullptr;
  fcl::DistanceResultd result;
  fcl::distance(&g1, tf1, &g2, tf2, request, result);
  const double d = std::max(0.0, result.min_distance);
  if (point != nullptr) *point = 0.5 * (result.nearest_points[0] + result.nearest_points[1]);
  return d;
}

// Where two overlapping geometries meet (FCL's nearest points mean nothing once they overlap).
Vec3 fcl_contact_point(const fcl::CollisionGeometryd& g1, const fcl::Transform3d& tf1,
                       const fcl::CollisionGeometryd& g2, const fcl::Transform3d& tf2, const Vec3& fallback) {
  fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  fcl::collide(&g1, tf1, &g2, tf2, request, result);
  return result.numContacts() > 0 ? Vec3(result.getContact(0).pos) : fallback;
}

// Minus the penetration depth of two overlapping convex primitives (FCL's signed distance, GJK
// and EPA), at most 0. Only called once an overlap is known, so its cost stays off the fast path.
double fcl_penetration(const fcl::CollisionGeometryd& g1, const fcl::Transform3d& tf1,
                       const fcl::CollisionGeometryd& g2, const fcl::Transform3d& tf2) {
  fcl::DistanceRequestd request;
  request.enable_signed_distance = true;
  fcl::DistanceResultd result;
  fcl::distance(&g1, tf1, &g2, tf2, request, result);
  return std::isfinite(result.min_distance) ? std::min(0.0, result.min_distance) : 0.0;
}

// Closest point to p on triangle abc (Ericson 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Whether the ray from p along dir crosses triangle abc (Möller-Trumbore), at t > 0.
bool ray_hits_triangle(const Vec3& p, const Vec3& dir, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 q = dir.cross(e2);
  const double det = e1.dot(q);
  if (std::abs(det) < 1e-15) return false;
  const double inv = 1.0 / det;
  const Vec3 s = p - a;
  const double u = s.dot(q) * inv;
  if (u < 0 || u > 1) return false;
  const Vec3 r = s.cross(e1);
  const double v = dir.dot(r) * inv;
  if (v < 0 || u + v > 1) return false;
  return e2.dot(r) * inv > 0;
}

// Signed distance from p to a closed mesh's surface: negative inside (ray parity, majority of
// three skew rays so that a ray grazing an edge does not decide alone). One-off, brute force.
double signed_mesh_distance(const Vec3& p, const model::TriangleMesh& mesh) {
  double best = kInfinity;
  const std::array<Vec3, 3> rays{Vec3(0.5773, 0.5774, 0.5775).normalized(),
                                 Vec3(-0.3121, 0.8127, 0.4921).normalized(),
                                 Vec3(0.7071, -0.1397, -0.6931).normalized()};
  std::array<int, 3> hits{};
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    best = std::min(best, (closest_on_triangle(p, a, b, c) - p).norm());
    for (std::size_t k = 0; k < rays.size(); ++k) hits[k] += ray_hits_triangle(p, rays[k], a, b, c) ? 1 : 0;
  }
  const int inside_votes = (hits[0] % 2) + (hits[1] % 2) + (hits[2] % 2);
  return inside_votes >= 2 ? -best : best;
}

// Whether p lies inside a closed mesh (ray parity, majority of three rays).
bool inside_mesh(const Vec3& p, const model::TriangleMesh& mesh) { return signed_mesh_distance(p, mesh) < 0; }

double signed_box_distance(const Vec3& p, const OrientedBox& box) {
  const Vec3 local = (box.rotation.transpose() * (p - box.center)).cwiseAbs() - box.half;
  if ((local.array() <= 0).all()) return local.maxCoeff();
  return local.cwiseMax(0.0).norm();
}

// A mesh in its placement (world = R·(scale·v) + t), as vertices, triangles and an FCL BVH.
struct PlacedMesh {
  std::vector<Vec3> vertices;
  model::TriangleMesh mesh;
  std::shared_ptr<Bvh> bvh;
};

PlacedMesh place_mesh(const model::MeshShape& shape, const std::filesystem::path& base_dir,
                      const std::string& owner) {
  std::filesystem::path path(shape.path);
  if (path.is_relative() && !base_dir.empty()) path = base_dir / path;
  auto loaded = model::read_mesh(path);
  if (!loaded.ok()) {
    std::string message = owner + ": cannot use mesh '" + shape.path + "'";
    for (const auto& p : loaded.problems) message += "; " + p.message;
    throw std::runtime_error(message);
  }
  PlacedMesh placed;
  placed.mesh = std::move(*loaded.value);
  const Mat3 rot = rotation_matrix(shape.rotation);
  for (auto& v : placed.mesh.vertices) v = rot * (shape.scale * v) + shape.translation;
  placed.vertices = placed.mesh.vertices;
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(placed.mesh.triangles.size());
  for (const auto& t : placed.mesh.triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  }
  placed.bvh = std::make_shared<Bvh>();
  placed.bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(placed.vertices.size()));
  placed.bvh->addSubModel(placed.vertices, triangles);
  placed.bvh->endModel();
  return placed;
}

}  // namespace

double box_box_distance(const Vec3& center_a, const Vec3& half_a, const Mat3& rotation_a,
                        const Vec3& center_b, const Vec3& half_b, const Mat3& rotation_b) {
  return box_box_gap(OrientedBox{center_a, half_a, rotation_a}, OrientedBox{center_b, half_b, rotation_b},
                     nullptr);
}

struct InterferenceChecker::Impl {
  struct CablePair {
    int first = 0, second = 0;
    double required = 0;
  };
  struct Obstacle {
    enum class Kind { Box, Cylinder, Mesh } kind = Kind::Box;
    OrientedBox box;                                    // Kind::Box, world
    std::shared_ptr<fcl::CollisionGeometryd> geometry;  // every kind (boxes for penetration depths)
    fcl::Transform3d transform = fcl::Transform3d::Identity();
    double radius = 0, height = 0;  // Kind::Cylinder
    model::TriangleMesh mesh;       // Kind::Mesh, world
    Aabb bounds;
    [[nodiscard]] bool contains(const Vec3& p) const {
      switch (kind) {
        case Kind::Box:
          return signed_box_distance(p, box) <= 0;
        case Kind::Cylinder: {
          const Vec3 local = transform.inverse() * p;
          return std::abs(local.z()) <= 0.5 * height && local.head<2>().squaredNorm() <= radius * radius;
        }
        case Kind::Mesh:
          return inside_mesh(p, mesh);
      }
      return false;
    }
    // A point of the solid: if it lies in another solid whose surface this one does not
    // touch, the whole solid does.
    [[nodiscard]] Vec3 some_point() const {
      return kind == Kind::Mesh ? mesh.vertices.front() : Vec3(transform.translation());
    }
  };

  int cables = 0;
  std::vector<CablePair> cable_pairs;  // not sharing an exit point or an anchor
  std::vector<double> cable_radius;
  std::vector<double> anchor_exemption;  // length of chord next to the anchor left unchecked
  double obstacle_clearance = 0;

  bool platform_is_box = true;
  OrientedBox platform_box;  // platform frame
  std::shared_ptr<Bvh> platform_bvh;
  model::TriangleMesh platform_mesh;           // platform frame, when the shape is a mesh
  std::vector<Vec3> platform_vertices;         // platform frame: box corners or mesh vertices
  Vec3 platform_sphere_center = Vec3::Zero();  // bounding sphere, platform frame
  double platform_sphere_radius = 0;

  Vec3 building_lo = Vec3::Zero(), building_hi = Vec3::Zero();
  std::vector<Obstacle> obstacles;

  // The running result: margin is the smallest clearance seen; returns true to stop early.
  struct Tally {
    InterferenceResult result;
    bool first_only = false;
    static Tally start(bool first_only) {
      Tally t;
      t.first_only = first_only;
      t.result.margin = kInfinity;
      return t;
    }
    // touching: the shapes meet (distance 0) even if the clearance rounds to >= 0.
    bool add(ContactKind kind, int first, int second, double clearance, const Vec3& point,
             bool touching = false) {
      if (clearance < result.margin) {
        result.margin = clearance;
        result.closest = Contact{kind, first, second, clearance, point};
      }
      if (clearance >= 0 && !touching) return false;
      result.contacts.push_back(Contact{kind, first, second, clearance, point});
      return first_only;
    }
    // A pair whose lower bound of clearance is positive (no contact, not even touching) and
    // above the margin (not the smallest) cannot change the result.
    [[nodiscard]] bool can_skip(double clearance_lower_bound) const {
      return clearance_lower_bound > 0 && clearance_lower_bound > result.margin;
    }
  };

  bool check_cable_cable(const CableChords& c, Tally& tally) const;
  bool check_cable_platform(const CableChords& c, const Mat3& rot, const Vec3& position, Tally& tally) const;
  bool check_cable_obstacles(const CableChords& c, Tally& tally) const;
  bool check_platform_obstacles(const Mat3& rot, const Vec3& position, Tally& tally) const;
  bool check_building(const Mat3& rot, const Vec3& position, Tally& tally) const;
};

InterferenceChecker::InterferenceChecker(const model::Cell& cell, const CellGeometry& geometry,
                                         const std::filesystem::path& base_dir)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.cables = geometry.cable_count();
  if (static_cast<std::size_t>(s.cables) != cell.cables.size()) {
    throw std::invalid_argument("interference: the geometry has " + std::to_string(s.cables) +
                                " cables but the cell has " + std::to_string(cell.cables.size()));
  }
  s.obstacle_clearance = cell.analysis.obstacle_clearance;
  for (int i = 0; i < s.cables; ++i) s.cable_radius.push_back(0.5 * geometry.cable(i).diameter);
  for (int i = 0; i < s.cables; ++i) {
    for (int j = i + 1; j < s.cables; ++j) {
      const auto& a = cell.cables[static_cast<std::size_t>(i)];
      const auto& b = cell.cables[static_cast<std::size_t>(j)];
      if (a.exit_point == b.exit_point || a.anchor == b.anchor) continue;
      s.cable_pairs.push_back(Impl::CablePair{i, j,
                                              s.cable_radius[static_cast<std::size_t>(i)] +
                                                  s.cable_radius[static_cast<std::size_t>(j)] +
                                                  cell.analysis.cable_clearance});
    }
  }

  // The platform's collision shape in the platform frame.
  if (const auto* box = std::get_if<model::BoxShape>(&cell.platform.shape)) {
    s.platform_is_box = true;
    s.platform_box = OrientedBox{box->center, 0.5 * box->size, rotation_matrix(box->rotation)};
    for (int k = 0; k < 8; ++k) s.platform_vertices.push_back(s.platform_box.corner(k));
  } else {
    s.platform_is_box = false;
    auto placed = place_mesh(std::get<model::MeshShape>(cell.platform.shape), base_dir, "platform");
    s.platform_bvh = placed.bvh;
    s.platform_vertices = placed.vertices;
    s.platform_mesh = std::move(placed.mesh);
  }
  Aabb platform_bounds;
  for (const auto& v : s.platform_vertices) platform_bounds.add(v);
  s.platform_sphere_center = 0.5 * (platform_bounds.lo + platform_bounds.hi);
  for (const auto& v : s.platform_vertices) {
    s.platform_sphere_radius = std::max(s.platform_sphere_radius, (v - s.platform_sphere_center).norm());
  }

  // Anchors are fixed in the platform frame, so how deep each sits in the shape is constant.
  const CablePoints& anchors = geometry.anchors();
  for (int i = 0; i < s.cables; ++i) {
    const Vec3 b = anchors.col(i);
    const double signed_distance =
        s.platform_is_box ? signed_box_distance(b, s.platform_box) : signed_mesh_distance(b, s.platform_mesh);
    const double required = s.cable_radius[static_cast<std::size_t>(i)] + s.obstacle_clearance;
    s.anchor_exemption.push_back(signed_distance < required ? (required - signed_distance) / kAnchorExitSine
                                                            : 0.0);
  }

  s.building_lo = cell.building.min_corner;
  s.building_hi = cell.building.max_corner();

  for (std::size_t k = 0; k < cell.building.obstacles.size(); ++k) {
    const auto& obstacle = cell.building.obstacles[k];
    Impl::Obstacle o;
    if (const auto* box = std::get_if<model::BoxShape>(&obstacle.shape)) {
      o.kind = Impl::Obstacle::Kind::Box;
      o.box = OrientedBox{box->center, 0.5 * box->size, rotation_matrix(box->rotation)};
      o.geometry = std::make_shared<fcl::Boxd>(box->size);
      o.transform = make_transform(o.box.rotation, o.box.center);
      for (int c = 0; c < 8; ++c) o.bounds.add(o.box.corner(c));
    } else if (const auto* cylinder = std::get_if<model::CylinderShape>(&obstacle.shape)) {
      o.kind = Impl::Obstacle::Kind::Cylinder;
      o.geometry = std::make_shared<fcl::Cylinderd>(cylinder->radius, cylinder->height);
      o.radius = cylinder->radius;
      o.height = cylinder->height;
      const Mat3 rot = rotation_matrix(cylinder->rotation);
      o.transform = make_transform(rot, cylinder->center);
      // The cylinder's box: its axis ends plus the radius across the axis.
      const Vec3 axis = rot.col(2);
      const Vec3 across = (Vec3::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt() * cylinder->radius;
      for (const double end : {-0.5, 0.5}) {
        const Vec3 c = cylinder->center + end * cylinder->height * axis;
        o.bounds.add(c + across);
        o.bounds.add(c - across);
      }
    } else {
      const auto& mesh = std::get<model::MeshShape>(obstacle.shape);
      o.kind = Impl::Obstacle::Kind::Mesh;
      auto placed = place_mesh(mesh, base_dir, "obstacle " + obstacle.id);
      o.geometry = placed.bvh;
      for (const auto& v : placed.vertices) o.bounds.add(v);
      o.mesh = std::move(placed.mesh);
    }
    s.obstacles.push_back(std::move(o));
  }
}

InterferenceChecker::~InterferenceChecker() = default;
InterferenceChecker::InterferenceChecker(InterferenceChecker&&) noexcept = default;
InterferenceChecker& InterferenceChecker::operator=(InterferenceChecker&&) noexcept = default;

double InterferenceChecker::anchor_exemption_length(int cable) const {
  return impl_->anchor_exemption.at(static_cast<std::size_t>(cable));
}

bool InterferenceChecker::Impl::check_cable_cable(const CableChords& c, Tally& tally) const {
  for (const auto& pair : cable_pairs) {
    Vec3 on_first, on_second;
    const double d = segment_segment_distance(c.anchors.col(pair.first), c.exit_points.col(pair.first),
                                              c.anchors.col(pair.second), c.exit_points.col(pair.second),
                                              &on_first, &on_second);
    if (tally.add(ContactKind::CableCable, pair.first, pair.second, d - pair.required,
                  0.5 * (on_first + on_second))) {
      return true;
    }
  }
  return false;
}

bool InterferenceChecker::Impl::check_cable_platform(const CableChords& c, const Mat3& rot,
                                                     const Vec3& position, Tally& tally) const {
  const OrientedBox box{position + rot * platform_box.center, platform_box.half, rot * platform_box.rotation};
  const fcl::Transform3d platform_tf = make_transform(rot, position);
  for (int i = 0; i < cables; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Vec3 end = c.exit_points.col(i);
    Vec3 start = c.anchors.col(i);
    if (const double exempt = anchor_exemption[ui]; exempt > 0) {
      const Vec3 chord = end - start;
      const double length = chord.norm();
      if (exempt >= length) continue;
      start += (exempt / length) * chord;
    }
    const double required = cable_radius[ui] + obstacle_clearance;
    Vec3 point;
    double d = 0;
    if (platform_is_box) {
      d = segment_box_distance(start, end, box.center, box.half, box.rotation, &point);
    } else {
      const fcl::Capsuled segment(0.0, (end - start).norm());
      const fcl::Transform3d segment_tf = segment_transform(start, end);
      d = fcl_distance(*platform_bvh, platform_tf, segment, segment_tf, &point);
      if (d <= 0) point = fcl_contact_point(*platform_bvh, platform_tf, segment, segment_tf, start);
    }
    if (tally.add(ContactKind::CablePlatform, i, -1, d - required, point)) return true;
  }
  return false;
}

bool InterferenceChecker::Impl::check_cable_obstacles(const CableChords& c, Tally& tally) const {
  for (int i = 0; i < cables; ++i) {
    const Vec3 start = c.anchors.col(i);
    const Vec3 end = c.exit_points.col(i);
    Aabb chord;
    chord.add(start);
    chord.add(end);
    const double required = cable_radius[static_cast<std::size_t>(i)] + obstacle_clearance;
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      const Obstacle& o = obstacles[k];
      if (tally.can_skip(chord.distance(o.bounds) - required)) continue;
      Vec3 point;
      double d = 0;
      if (o.kind == Obstacle::Kind::Box) {
        d = segment_box_distance(start, end, o.box.center, o.box.half, o.box.rotation, &point);
      } else {
        const fcl::Capsuled segment(0.0, (end - start).norm());
        const fcl::Transform3d segment_tf = segment_transform(start, end);
        d = fcl_distance(*o.geometry, o.transform, segment, segment_tf, &point);
        if (d <= 0) point = fcl_contact_point(*o.geometry, o.transform, segment, segment_tf, start);
      }
      if (tally.add(ContactKind::CableObstacle, i, static_cast<int>(k), d - required, point)) return true;
    }
  }
  return false;
}

bool InterferenceChecker::Impl::check_platform_obstacles(const Mat3& rot, const Vec3& position,
                                                         Tally& tally) const {
  const Vec3 sphere = position + rot * platform_sphere_center;
  Aabb platform_bounds;
  platform_bounds.add(sphere - Vec3::Constant(platform_sphere_radius));
  platform_bounds.add(sphere + Vec3::Constant(platform_sphere_radius));
  const OrientedBox box{position + rot * platform_box.center, platform_box.half, rot * platform_box.rotation};
  const fcl::Transform3d platform_tf = make_transform(rot, position);
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& o = obstacles[k];
    const double bounds_gap = platform_bounds.distance(o.bounds);
    if (tally.can_skip(bounds_gap - obstacle_clearance)) continue;
    Vec3 point;
    double d = 0;
    const fcl::Boxd platform_shape(2.0 * platform_box.half);
    const fcl::Transform3d box_tf = make_transform(box.rotation, box.center);
    if (platform_is_box && o.kind == Obstacle::Kind::Box) {
      d = box_box_gap(box, o.box, &point);
    } else if (platform_is_box) {
      d = fcl_distance(platform_shape, box_tf, *o.geometry, o.transform, &point);
      if (d <= 0) point = fcl_contact_point(platform_shape, box_tf, *o.geometry, o.transform, box.center);
    } else {
      d = fcl_distance(*platform_bvh, platform_tf, *o.geometry, o.transform, &point);
      if (d <= 0) point = fcl_contact_point(*platform_bvh, platform_tf, *o.geometry, o.transform, position);
    }
    bool touching = d <= 0;
    if (!touching && bounds_gap <= 0) {
      // Surfaces apart but boxes overlapping: one solid may hold the other whole.
      const Vec3 obstacle_point = rot.transpose() * (o.some_point() - position);
      const bool obstacle_inside = platform_is_box ? signed_box_distance(obstacle_point, platform_box) <= 0
                                                   : inside_mesh(obstacle_point, platform_mesh);
      const Vec3 platform_point = position + rot * platform_vertices.front();
      if (obstacle_inside || o.contains(platform_point)) {
        touching = true;
        d = 0;
        point = obstacle_inside ? o.some_point() : platform_point;
      }
    }
    if (touching && platform_is_box && o.kind != Obstacle::Kind::Mesh) {
      d = fcl_penetration(platform_shape, box_tf, *o.geometry, o.transform);
    }
    if (tally.add(ContactKind::PlatformObstacle, -1, static_cast<int>(k), d - obstacle_clearance, point,
                  touching)) {
      return true;
    }
  }
  return false;
}

bool InterferenceChecker::Impl::check_building(const Mat3& rot, const Vec3& position, Tally& tally) const {
  // Many vertices (a mesh platform): when the bounding sphere is well inside, no vertex decides.
  if (platform_vertices.size() > 8) {
    const Vec3 sphere = position + rot * platform_sphere_center;
    const double inside =
        (sphere - building_lo).cwiseMin(building_hi - sphere).minCoeff() - platform_sphere_radius;
    if (tally.can_skip(inside - obstacle_clearance)) return false;
  }
  double worst = kInfinity;
  Vec3 worst_vertex = position;
  for (const auto& v : platform_vertices) {
    const Vec3 w = position + rot * v;
    const double inside = (w - building_lo).cwiseMin(building_hi - w).minCoeff();
    if (inside < worst) {
      worst = inside;
      worst_vertex = w;
    }
  }
  return tally.add(ContactKind::PlatformOutside, -1, -1, worst - obstacle_clearance, worst_vertex);
}

InterferenceResult InterferenceChecker::check(const CableChords& chords, const Pose& pose,
                                              bool first_only) const {
  const Impl& s = *impl_;
  Impl::Tally tally = Impl::Tally::start(first_only);
  const Mat3 rot = rotation_matrix(pose.angles);
  // Cheapest first, so that first_only answers early and the margin prunes the FCL pairs.
  if (s.check_building(rot, pose.position, tally)) return std::move(tally.result);
  if (s.check_cable_cable(chords, tally)) return std::move(tally.result);
  if (s.check_cable_platform(chords, rot, pose.position, tally)) return std::move(tally.result);
  if (s.check_cable_obstacles(chords, tally)) return std::move(tally.result);
  s.check_platform_obstacles(rot, pose.position, tally);
  return std::move(tally.result);
}

InterferenceResult InterferenceChecker::check_platform(const Pose& pose, bool first_only) const {
  const Impl& s = *impl_;
  Impl::Tally tally = Impl::Tally::start(first_only);
  const Mat3 rot = rotation_matrix(pose.angles);
  if (s.check_building(rot, pose.position, tally)) return std::move(tally.result);
  s.check_platform_obstacles(rot, pose.position, tally);
  return std::move(tally.result);
}

}  // namespace cablecell::compute
