// SPDX-License-Identifier: GPL-3.0-or-later
// What the designer's jobs found, each kept with the document revision of the cell it was
// computed from: an edit after it makes the result stale, and the views then say so.
#pragma once

#include "cablecell/analysis/trajectory_playback.hpp"
#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/feasibility.hpp"

#include <QtGlobal>

#include <memory>
#include <optional>

namespace cablecell::widgets {

template <class T>
struct KeptResult {
  T value;
  quint64 revision = 0;  // CellDocument::revision() when the job started
};

struct JobResults {
  // "Check the performance set" at the r shown.
  std::optional<KeptResult<compute::FeasibilityReport>> feasibility;
  // The bounds search, or the bounds a trajectory analysis found on its way.
  std::optional<KeptResult<compute::BoundsResult>> bounds;
  // Shared with the playback and the plots, which hold it while they show it.
  std::optional<KeptResult<std::shared_ptr<const analysis::TrajectoryAnalysis>>> trajectory;
};

}  // namespace cablecell::widgets
