// SPDX-License-Identifier: GPL-3.0-or-later
// Sliders and fields for the platform pose shown (x, y, z, θx, θy, θz; view state, not saved)
// and for the reconfiguration parameters r (saved as each parameter's value; a slider drag is
// one undo step).
#pragma once

#include <QPointer>
#include <QWidget>

#include <vector>

class QDoubleSpinBox;
class QFormLayout;
class QSlider;

namespace cablecell::widgets {

class CellDocument;

class PosePanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kSliderSteps = 1000;

  explicit PosePanel(QWidget* parent = nullptr);
  void setDocument(CellDocument* document);

  // Coordinate 0..5 = x, y, z, θx, θy, θz; parameter k = r_{k+1}.
  [[nodiscard]] QSlider* poseSlider(int coordinate) const;
  [[nodiscard]] QDoubleSpinBox* poseField(int coordinate) const;
  [[nodiscard]] QSlider* parameterSlider(int k) const;
  [[nodiscard]] QDoubleSpinBox* parameterField(int k) const;

 private:
  struct Row {
    QSlider* slider = nullptr;
    QDoubleSpinBox* field = nullptr;
    double min = 0, max = 1;  // in shown units (m or degrees)
  };
  void rebuildParameters();
  void syncFromDocument();
  void setPoseCoordinate(int coordinate, double shown_value);
  void setParameter(int k, double value, int drag);
  static int toSlider(const Row& row, double value);
  static double fromSlider(const Row& row, int position);

  CellDocument* document_ = nullptr;  // outlives this widget (the window owns both)
  QFormLayout* pose_form_ = nullptr;
  QFormLayout* parameter_form_ = nullptr;
  Row pose_[6];
  std::vector<Row> parameters_;
  int drag_ = 0;
  bool syncing_ = false;
};

}  // namespace cablecell::widgets
