// SPDX-License-Identifier: GPL-3.0-or-later
// The animation clock of a computed trajectory: play, pause, step, seek, loop and speed, and the
// mode shown (r_min, r_opt, online). It only reads the analysis (frame_at), so playback costs an
// interpolation per frame. The time shown is view state, not an edit of the cell.
#pragma once

#include "widgets/analysis/trajectory_analysis.hpp"

#include <QElapsedTimer>
#include <QObject>

#include <memory>

class QTimer;

namespace cablecell::widgets {

class Playback : public QObject {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 10.0;
  static constexpr int kFrameIntervalMs = 16;

  explicit Playback(QObject* parent = nullptr);

  // A new analysis rewinds to t = 0; null disables playback.
  void setAnalysis(std::shared_ptr<const TrajectoryAnalysis> analysis);
  [[nodiscard]] const TrajectoryAnalysis* analysis() const { return analysis_.get(); }
  [[nodiscard]] std::shared_ptr<const TrajectoryAnalysis> sharedAnalysis() const { return analysis_; }

  [[nodiscard]] bool isPlaying() const { return playing_; }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] double duration() const { return analysis_ ? analysis_->duration() : 0.0; }
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] bool loops() const { return loop_; }
  [[nodiscard]] Strategy mode() const { return mode_; }
  [[nodiscard]] const PlaybackFrame& frame() const { return frame_; }
  // Whether the view shows the animation (after play, seek or step; until release()).
  [[nodiscard]] bool isEngaged() const { return engaged_; }

 public slots:
  void play();
  void pause();
  void togglePlaying();
  // Moves by whole samples from the current one (negative: back); pauses.
  void step(int samples);
  void seek(double time);
  void setSpeed(double speed);  // clamped to [kMinSpeed, kMaxSpeed]
  void setLoop(bool loop);
  void setMode(cablecell::analysis::Strategy mode);
  // Pauses and hands the view back to the document's r and pose.
  void release();
  // Advances the clock by `seconds` of wall time (the timer calls it; tests call it directly).
  void advance(double seconds);

 signals:
  void frameChanged(const cablecell::analysis::PlaybackFrame& frame);
  void playingChanged(bool playing);
  void modeChanged(cablecell::analysis::Strategy mode);
  void speedChanged(double speed);
  void analysisChanged();
  void released();

 private:
  void tick();
  void show(double time);

  std::shared_ptr<const TrajectoryAnalysis> analysis_;
  QTimer* timer_ = nullptr;
  QElapsedTimer wall_;
  double time_ = 0;
  double speed_ = 1.0;
  bool loop_ = false;
  bool playing_ = false;
  bool engaged_ = false;
  Strategy mode_ = Strategy::Online;
  PlaybackFrame frame_;
};

}  // namespace cablecell::widgets
