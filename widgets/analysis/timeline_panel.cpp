// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/analysis/timeline_panel.hpp"

#include "widgets/document/cell_document.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace cablecell::widgets {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

QToolButton* tool_button(QWidget* parent, QStyle::StandardPixmap icon, const QString& tip,
                         const QString& name) {
  auto* button = new QToolButton(parent);
  button->setIcon(parent->style()->standardIcon(icon));
  button->setToolTip(tip);
  button->setObjectName(name);
  return button;
}

}  // namespace

TimelinePanel::TimelinePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("timelinePanel"));
  auto* layout = new QVBoxLayout(this);
  auto* controls = new QHBoxLayout();
  back_ = tool_button(this, QStyle::SP_MediaSeekBackward, tr("Previous sample"), QStringLiteral("stepBack"));
  play_ = tool_button(this, QStyle::SP_MediaPlay, tr("Play / pause"), QStringLiteral("play"));
  forward_ = tool_button(this, QStyle::SP_MediaSeekForward, tr("Next sample"), QStringLiteral("stepForward"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("timelineSlider"));
  time_ = new QLabel(this);
  time_->setMinimumWidth(130);
  loop_ = new QCheckBox(tr("Loop"), this);
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("speed"));
  for (const double s : kSpeeds) speed_->addItem(QStringLiteral("x%1").arg(s), s);
  speed_->setCurrentIndex(3);
  mode_ = new QComboBox(this);
  mode_->setObjectName(QStringLiteral("mode"));
  for (const Strategy m : analysis::kStrategies) mode_->addItem(to_display_string(m), static_cast<int>(m));
  mode_->setCurrentIndex(static_cast<int>(Strategy::Online));
  controls->addWidget(back_);
  controls->addWidget(play_);
  controls->addWidget(forward_);
  controls->addWidget(slider_, 1);
  controls->addWidget(time_);
  controls->addWidget(loop_);
  controls->addWidget(speed_);
  controls->addWidget(mode_);
  layout->addLayout(controls);

  auto* readout = new QGridLayout();
  pose_ = new QLabel(this);
  parameters_ = new QLabel(this);
  tensions_ = new QLabel(this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  for (QLabel* label : {pose_, parameters_, tensions_})
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  readout->addWidget(new QLabel(tr("Pose"), this), 0, 0);
  readout->addWidget(pose_, 0, 1);
  readout->addWidget(new QLabel(tr("r"), this), 1, 0);
  readout->addWidget(parameters_, 1, 1);
  readout->addWidget(new QLabel(tr("τ (kN)"), this), 2, 0);
  readout->addWidget(tensions_, 2, 1);
  readout->setColumnStretch(1, 1);
  layout->addLayout(readout);
  layout->addWidget(status_);
  layout->addStretch(1);
  rebuild();
}

void TimelinePanel::setPlayback(Playback* playback) {
  if (playback_) disconnect(playback_, nullptr, this, nullptr);
  playback_ = playback;
  if (playback_) {
    connect(playback_, &Playback::analysisChanged, this, &TimelinePanel::rebuild);
    connect(playback_, &Playback::frameChanged, this, &TimelinePanel::showFrame);
    connect(playback_, &Playback::playingChanged, this, [this](bool playing) {
      play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    connect(playback_, &Playback::modeChanged, this, [this](Strategy m) {
      const QSignalBlocker block(mode_);
      mode_->setCurrentIndex(mode_->findData(static_cast<int>(m)));
      if (!playback_->isEngaged()) showFrame(playback_->frame());
    });
    connect(play_, &QToolButton::clicked, playback_, &Playback::togglePlaying);
    connect(back_, &QToolButton::clicked, playback_, [this] { playback_->step(-1); });
    connect(forward_, &QToolButton::clicked, playback_, [this] { playback_->step(1); });
    connect(loop_, &QCheckBox::toggled, playback_, &Playback::setLoop);
    connect(speed_, &QComboBox::currentIndexChanged, playback_,
            [this](int index) { playback_->setSpeed(speed_->itemData(index).toDouble()); });
    connect(mode_, &QComboBox::currentIndexChanged, playback_,
            [this](int index) { playback_->setMode(static_cast<Strategy>(mode_->itemData(index).toInt())); });
    connect(slider_, &QSlider::valueChanged, playback_, [this](int position) {
      const TrajectoryAnalysis* analysis = playback_->analysis();
      if (!analysis || position < 0 || static_cast<std::size_t>(position) >= analysis->sample_count()) return;
      playback_->seek(analysis->study.trajectory.samples[static_cast<std::size_t>(position)].time);
    });
    playback_->setSpeed(speed_->currentData().toDouble());
    playback_->setLoop(loop_->isChecked());
    playback_->setMode(static_cast<Strategy>(mode_->currentData().toInt()));
  }
  rebuild();
}

void TimelinePanel::setDocument(CellDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &CellDocument::resultsChanged, this, &TimelinePanel::updateStatus);
  updateStatus();
}

void TimelinePanel::rebuild() {
  const TrajectoryAnalysis* analysis = playback_ ? playback_->analysis() : nullptr;
  const bool usable = analysis && analysis->sample_count() > 0;
  for (QWidget* w : std::initializer_list<QWidget*>{play_, back_, forward_, slider_, loop_, speed_, mode_})
    w->setEnabled(usable);
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, usable ? static_cast<int>(analysis->sample_count()) - 1 : 0);
    slider_->setValue(0);
  }
  if (usable) {
    showFrame(playback_->frame());
  } else {
    time_->setText(tr("no trajectory computed"));
    pose_->clear();
    parameters_->clear();
    tensions_->clear();
  }
  updateStatus();
}

void TimelinePanel::showFrame(const PlaybackFrame& frame) {
  const TrajectoryAnalysis* analysis = playback_ ? playback_->analysis() : nullptr;
  if (!analysis) return;
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(static_cast<int>(frame.sample));
  }
  time_->setText(tr("%1 / %2 s").arg(frame.time, 0, 'f', 2).arg(analysis->duration(), 0, 'f', 2));
  pose_->setText(QStringLiteral("x %1  y %2  z %3 m   θx %4  θy %5  θz %6 °")
                     .arg(frame.pose.position.x(), 0, 'f', 3)
                     .arg(frame.pose.position.y(), 0, 'f', 3)
                     .arg(frame.pose.position.z(), 0, 'f', 3)
                     .arg(frame.pose.angles.x() * kDeg, 0, 'f', 2)
                     .arg(frame.pose.angles.y() * kDeg, 0, 'f', 2)
                     .arg(frame.pose.angles.z() * kDeg, 0, 'f', 2));
  QStringList r;
  const auto& ids = analysis->study.parameter_ids;
  for (Eigen::Index k = 0; k < frame.r.size(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    r << QStringLiteral("%1 %2")
             .arg(u < ids.size() ? QString::fromStdString(ids[u]) : QString::number(k + 1))
             .arg(frame.r[k], 0, 'f', 4);
  }
  parameters_->setText(r.join(QStringLiteral("   ")) +
                       tr(" m   (E so far %1 kJ)").arg(frame.cumulative_energy / 1e3, 0, 'f', 1));
  if (frame.feasible) {
    QStringList t;
    for (const double tension : frame.tension) t << QString::number(tension / 1e3, 'f', 2);
    tensions_->setText(t.join(QStringLiteral("  ")));
  } else {
    tensions_->setText(
        tr("infeasible: %1").arg(QString::fromStdString(analysis->energy_of(playback_->mode()).message)));
  }
}

void TimelinePanel::updateStatus() {
  const TrajectoryAnalysis* analysis = playback_ ? playback_->analysis() : nullptr;
  if (!analysis) {
    status_->setText(
        tr("Jobs → Analyse a trajectory computes the bounds, r_opt, the energies and the online "
           "reconfiguration; then play it here."));
    return;
  }
  QString text = tr("Trajectory \"%1\": %2 samples, %3 s")
                     .arg(QString::fromStdString(analysis->study.trajectory_id))
                     .arg(analysis->sample_count())
                     .arg(analysis->duration(), 0, 'f', 2);
  if (document_ && document_->isStale(document_->results().trajectory))
    text += tr(" — stale: the cell changed after this analysis");
  status_->setText(text);
}

}  // namespace cablecell::widgets
