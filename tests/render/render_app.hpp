// The QApplication of a render test program: GL 3.2 core without multisampling (set before
// the application exists), on xcb under Xvfb.
#pragma once

#include "qt_application.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QImage>
#include <QSurfaceFormat>

#include <vtkOpenGLRenderWindow.h>

#include <gtest/gtest.h>

namespace cablecell::testing {

class RenderApplicationEnvironment : public QtApplicationEnvironment {
 public:
  RenderApplicationEnvironment() : QtApplicationEnvironment(QStringLiteral("cablecell-render-tests")) {}

 protected:
  void before_application() override {
    // Deterministic pictures: no multisampling anywhere.
    vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
    QSurfaceFormat::setDefaultFormat(widgets::VtkOpenGLWidget::defaultFormat());
  }
};

inline ::testing::Environment* const render_environment =
    ::testing::AddGlobalTestEnvironment(new RenderApplicationEnvironment);

// Sum of absolute channel differences.
inline int color_distance(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
}

}  // namespace cablecell::testing
