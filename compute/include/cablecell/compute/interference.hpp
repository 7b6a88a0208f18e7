// SPDX-License-Identifier: GPL-3.0-or-later
// Geometric constraints at one pose: cable-cable, cable-platform, cable-obstacle,
// platform-obstacle, and the platform inside the building. Cables are straight chords with
// their diameters (capsules). Closed-form tests for segments and boxes, FCL for meshes and
// cylinders; the closed forms are tested against FCL.
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace cablecell::compute {

enum class ContactKind { CableCable, CablePlatform, CableObstacle, PlatformObstacle, PlatformOutside };
const char* to_string(ContactKind kind);

// Indices by kind: CableCable (cable i < cable j), CablePlatform (cable, -1),
// CableObstacle (cable, obstacle), PlatformObstacle (-1, obstacle), PlatformOutside (-1, -1).
// Required distances: cable-cable (d_i + d_j)/2 + cable_clearance; cable-platform and
// cable-obstacle d_i/2 + obstacle_clearance; platform-obstacle and platform to the building's
// walls obstacle_clearance. Distances are 0 when shapes touch or overlap (no penetration depth),
// so the clearance of an overlap is minus the required distance.
struct Contact {
  ContactKind kind = ContactKind::CableCable;
  int first = -1;             // cable index (or -1 for the platform)
  int second = -1;            // cable index, obstacle index, or -1 for the platform / building
  double clearance = 0;       // distance minus the required distance; < 0 is interference (m)
  Vec3 point = Vec3::Zero();  // where, world frame
};

struct InterferenceResult {
  std::vector<Contact> contacts;  // empty: interference free
  double margin = 0;              // smallest clearance over every pair checked (m); +inf if none
  // The pair whose clearance is `margin` (the first checked of equal ones), contact or not; only
  // meaningful when margin is finite.
  Contact closest;
  [[nodiscard]] bool free() const { return contacts.empty(); }
};

class InterferenceChecker {
 public:
  // Loads obstacle meshes (relative paths against base_dir); throws std::runtime_error naming
  // the file when one cannot be read (the loader has validated them already).
  InterferenceChecker(const model::Cell& cell, const CellGeometry& geometry,
                      const std::filesystem::path& base_dir = {});
  ~InterferenceChecker();
  InterferenceChecker(InterferenceChecker&&) noexcept;
  InterferenceChecker& operator=(InterferenceChecker&&) noexcept;

  // first_only: stop at the first contact (yes/no queries); margin is then the smallest
  // clearance seen so far. Thread-safe: concurrent const calls share no mutable state.
  // Order: platform inside the building, cable-cable, cable-platform, obstacles. Pairs whose
  // bounding-box lower bound of clearance exceeds the running margin are skipped (this cannot
  // change the contacts or the margin).
  [[nodiscard]] InterferenceResult check(const CableChords& chords, const Pose& pose,
                                         bool first_only = false) const;

  // The platform alone: inside the building and clear of the obstacles, whatever the cables do
  // (a trajectory's poses are checked this way before any configuration is chosen).
  [[nodiscard]] InterferenceResult check_platform(const Pose& pose, bool first_only = false) const;

  // Length of cable i's chord, measured from its anchor, that the cable-platform test leaves
  // out: 0 when the anchor lies farther than radius + obstacle_clearance from the platform's
  // shape (brackets), otherwise (required - signed distance) / sin 5°, so that a cable leaving an
  // anchor on or inside the surface at 5° or more from it passes, and one running back into
  // the platform does not.
  [[nodiscard]] double anchor_exemption_length(int cable) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Closed forms, exposed for tests.
// Distance between segments [p0, p1] and [q0, q1]; optional closest points.
double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                Vec3* on_p = nullptr, Vec3* on_q = nullptr);
// Distance from segment [p0, p1] to an oriented box (centre, half extents, rotation); 0 inside.
double segment_box_distance(const Vec3& p0, const Vec3& p1, const Vec3& center, const Vec3& half_extents,
                            const Mat3& rotation, Vec3* on_segment = nullptr);
// Distance between two oriented boxes (platform box against box obstacles); 0 when they touch
// or overlap.
double box_box_distance(const Vec3& center_a, const Vec3& half_a, const Mat3& rotation_a,
                        const Vec3& center_b, const Vec3& half_b, const Mat3& rotation_b);

}  // namespace cablecell::compute
