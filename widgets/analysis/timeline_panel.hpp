// SPDX-License-Identifier: GPL-3.0-or-later
// The timeline of the computed trajectory: play/pause, step, a scrub slider (one position per
// sample), loop, speed x0.1 to x10, the mode shown (r_min, r_opt, online) and the current time,
// pose, r, tensions and energy. It drives a Playback; the view follows the Playback.
#pragma once

#include "widgets/analysis/playback.hpp"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace cablecell::widgets {

class CellDocument;

class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0};

  explicit TimelinePanel(QWidget* parent = nullptr);
  void setPlayback(Playback* playback);
  // For the stale mark: the document holding the analysis.
  void setDocument(CellDocument* document);

  [[nodiscard]] QToolButton* playButton() const { return play_; }
  [[nodiscard]] QToolButton* stepBackButton() const { return back_; }
  [[nodiscard]] QToolButton* stepForwardButton() const { return forward_; }
  [[nodiscard]] QSlider* slider() const { return slider_; }
  [[nodiscard]] QComboBox* speedBox() const { return speed_; }
  [[nodiscard]] QComboBox* modeBox() const { return mode_; }
  [[nodiscard]] QCheckBox* loopBox() const { return loop_; }
  [[nodiscard]] QLabel* timeLabel() const { return time_; }
  [[nodiscard]] QLabel* poseLabel() const { return pose_; }
  [[nodiscard]] QLabel* parametersLabel() const { return parameters_; }
  [[nodiscard]] QLabel* tensionsLabel() const { return tensions_; }
  [[nodiscard]] QLabel* statusLabel() const { return status_; }

 private:
  void rebuild();
  void showFrame(const PlaybackFrame& frame);
  void updateStatus();

  Playback* playback_ = nullptr;      // outlives this panel (the window owns both)
  CellDocument* document_ = nullptr;  // idem
  QToolButton* play_ = nullptr;
  QToolButton* back_ = nullptr;
  QToolButton* forward_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speed_ = nullptr;
  QComboBox* mode_ = nullptr;
  QCheckBox* loop_ = nullptr;
  QLabel* time_ = nullptr;
  QLabel* pose_ = nullptr;
  QLabel* parameters_ = nullptr;
  QLabel* tensions_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace cablecell::widgets
