// SPDX-License-Identifier: GPL-3.0-or-later
// The QApplication of a render test program: GL 3.2 core without multisampling (set before
// the application exists), on xcb under Xvfb.
#pragma once

#include "qt_application.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QImage>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>

#include <vtkOpenGLRenderWindow.h>

#include <gtest/gtest.h>

#include <memory>

namespace cablecell::testing {

class RenderApplicationEnvironment : public QtApplicationEnvironment {
 public:
  RenderApplicationEnvironment() : QtApplicationEnvironment(QStringLiteral("cablecell-render-tests")) {}

 protected:
  void before_application() override {
    // Deterministic pictures: no multisampling anywhere.
    vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
    QSurfaceFormat::setDefaultFormat(widgets::VtkOpenGLWidget::defaultFormat());
    // A main window restores the dock layout and geometry the last one closed saved. In Qt's test
    // location that is one file for every render test program, in every run on this machine: a
    // window's size, and so where a world point falls in its view, would depend on which other
    // test had closed a window before it started (ctest -j's order and timing). Settings of
    // their own, emptied before each test, start every window from the default layout.
    settings_ = std::make_unique<QTemporaryDir>();
    ASSERT_TRUE(settings_->isValid()) << settings_->errorString().toStdString();
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_->path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_->path());
  }
  void TearDown() override {
    QtApplicationEnvironment::TearDown();
    settings_.reset();
  }

 private:
  std::unique_ptr<QTemporaryDir> settings_;
};

// Within one program too: a test's window must not start from the layout the previous test's
// window was closed with.
class DefaultSettingsPerTest : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override { QSettings().clear(); }
};

inline ::testing::Environment* const render_environment =
    ::testing::AddGlobalTestEnvironment(new RenderApplicationEnvironment);
inline ::testing::TestEventListener* const default_settings_per_test = [] {
  auto* listener = new DefaultSettingsPerTest;
  ::testing::UnitTest::GetInstance()->listeners().Append(listener);
  return listener;
}();

// Sum of absolute channel differences.
inline int color_distance(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
}

}  // namespace cablecell::testing
