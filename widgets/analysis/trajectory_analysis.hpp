// SPDX-License-Identifier: GPL-3.0-or-later
// The designer's side of a trajectory analysis (analysis::TrajectoryAnalysis, computed in a job):
// where the document keeps it, and the words and colours the view and the tension chart show
// for a playback frame.
#pragma once

#include "cablecell/analysis/strategy.hpp"
#include "cablecell/analysis/trajectory_playback.hpp"
#include "widgets/document/pose_evaluation.hpp"

#include <QString>

#include <memory>

namespace cablecell::widgets {

using analysis::analyse_trajectory;
using analysis::frame_at;
using analysis::PlaybackFrame;
using analysis::Strategy;
using analysis::TrajectoryAnalysis;

class CellDocument;
// The document's trajectory analysis, or null when there is none (stale ones included).
std::shared_ptr<const TrajectoryAnalysis> stored_trajectory_analysis(const CellDocument& document);

QString to_display_string(Strategy strategy);

// The frame's tensions as the view and the tension chart read them (colours, limits, message).
PoseEvaluation evaluation_of(const TrajectoryAnalysis& analysis, Strategy strategy,
                             const PlaybackFrame& frame);

}  // namespace cablecell::widgets
