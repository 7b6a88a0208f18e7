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

struct Contact {
  ContactKind kind = ContactKind::CableCable;
  int first = -1;   // cable index (or -1 for the platform)
  int second = -1;  // cable index, obstacle index, or -1 for the platform / building
  double clearance = 0;  // distance minus the required distance; < 0 is interference (m)
  Vec3 point = Vec3::Zero();  // where, world frame
};

struct InterferenceResult {
  std::vector<Contact> contacts;  // empty: interference free
  double margin = 0;  // smallest clearance over every pair checked (m)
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

  // first_only: stop at the first contact (yes/no queries). Thread-safe (const).
  [[nodiscard]] InterferenceResult check(const CableChords& chords, const Pose& pose,
                                         bool first_only = false) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Closed forms, exposed for tests.
// Distance between segments [p0, p1] and [q0, q1]; optional closest points.
double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                Vec3* on_p = nullptr, Vec3* on_q = nullptr);
// Distance from segment [p0, p1] to an oriented box (centre, half extents, rotation); 0 inside.
double segment_box_distance(const Vec3& p0, const Vec3& p1, const Vec3& center,
                            const Vec3& half_extents, const Mat3& rotation, Vec3* on_segment = nullptr);

}  // namespace cablecell::compute
