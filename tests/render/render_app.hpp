// The QApplication of a render test program: GL 3.2 core without multisampling (set before
// the application exists), on xcb under Xvfb.
#pragma once

#include "widgets/view/vtk_opengl_widget.hpp"

#include <QApplication>
#include <QImage>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include <vtkOpenGLRenderWindow.h>

#include <gtest/gtest.h>

namespace cablecell::testing {

class RenderApplicationEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("CablecellTests"));
    QApplication::setApplicationName(QStringLiteral("cablecell-render-tests"));
    // Deterministic pictures: no multisampling anywhere.
    vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
    QSurfaceFormat::setDefaultFormat(widgets::VtkOpenGLWidget::defaultFormat());
    app_ = new QApplication(argc_, argv_);
  }
  void TearDown() override {
    delete app_;
    app_ = nullptr;
  }

 private:
  int argc_ = 1;
  char name_[16] = "render_test";
  char* argv_[2] = {name_, nullptr};
  QApplication* app_ = nullptr;
};

inline ::testing::Environment* const render_environment =
    ::testing::AddGlobalTestEnvironment(new RenderApplicationEnvironment);

// Sum of absolute channel differences.
inline int color_distance(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
}

}  // namespace cablecell::testing
