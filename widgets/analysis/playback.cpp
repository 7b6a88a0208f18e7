// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/analysis/playback.hpp"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace cablecell::widgets {

Playback::Playback(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
  timer_->setInterval(kFrameIntervalMs);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &Playback::tick);
}

void Playback::setAnalysis(std::shared_ptr<const TrajectoryAnalysis> analysis) {
  const bool was_engaged = engaged_;
  pause();
  analysis_ = std::move(analysis);
  time_ = 0;
  frame_ = analysis_ ? frame_at(*analysis_, mode_, 0.0) : PlaybackFrame{};
  emit analysisChanged();
  if (was_engaged) release();
}

void Playback::play() {
  if (!analysis_ || analysis_->sample_count() == 0 || playing_) return;
  // Play at the end starts again from the beginning rather than doing nothing.
  if (time_ >= duration()) time_ = 0;
  playing_ = true;
  engaged_ = true;
  wall_.start();
  timer_->start();
  show(time_);
  emit playingChanged(true);
}

void Playback::pause() {
  if (!playing_) return;
  playing_ = false;
  timer_->stop();
  emit playingChanged(false);
}

void Playback::togglePlaying() { playing_ ? pause() : play(); }

void Playback::step(int samples) {
  if (!analysis_ || analysis_->sample_count() == 0) return;
  pause();
  const auto& trajectory = analysis_->study.trajectory.samples;
  const auto last = static_cast<long long>(trajectory.size()) - 1;
  const long long target = std::clamp(static_cast<long long>(frame_.sample) + samples, 0LL, last);
  engaged_ = true;
  show(trajectory[static_cast<std::size_t>(target)].time);
}

void Playback::seek(double time) {
  if (!analysis_ || analysis_->sample_count() == 0) return;
  engaged_ = true;
  if (playing_) wall_.restart();
  show(time);
}

void Playback::setSpeed(double speed) {
  speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
  if (speed == speed_) return;
  speed_ = speed;
  emit speedChanged(speed_);
}

void Playback::setLoop(bool loop) { loop_ = loop; }

void Playback::setMode(Strategy mode) {
  if (mode == mode_) return;
  mode_ = mode;
  emit modeChanged(mode_);
  // The same instant in the other mode, without interrupting playback.
  if (analysis_) {
    if (engaged_) {
      show(time_);
    } else {
      frame_ = frame_at(*analysis_, mode_, time_);
    }
  }
}

void Playback::release() {
  pause();
  if (!engaged_) return;
  engaged_ = false;
  emit released();
}

void Playback::tick() {
  const double elapsed = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
  wall_.restart();
  advance(elapsed);
}

void Playback::advance(double seconds) {
  if (!analysis_ || analysis_->sample_count() == 0) return;
  double t = time_ + seconds * speed_;
  const double end = duration();
  if (t >= end) {
    if (loop_ && end > 0) {
      t = std::fmod(t, end);
    } else {
      show(end);
      pause();
      return;
    }
  }
  show(t);
}

void Playback::show(double time) {
  if (!analysis_) return;
  time_ = std::clamp(time, 0.0, duration());
  frame_ = frame_at(*analysis_, mode_, time_);
  emit frameChanged(frame_);
}

}  // namespace cablecell::widgets
