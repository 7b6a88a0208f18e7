// SPDX-License-Identifier: GPL-3.0-or-later
// A CellView on its own document under Xvfb, and mouse events sent to its GL widget as a user
// makes them: the base of the render tests that drive the view (bridge drags, box handles).
#pragma once

#include "render_app.hpp"

#include "widgets/document/cell_document.hpp"
#include "widgets/view/cell_view.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QApplication>
#include <QMouseEvent>
#include <QTest>

#include <gtest/gtest.h>

namespace cablecell::testing {

class ViewRenderTest : public ::testing::Test {
 protected:
  void open(const model::Cell& cell) {
    ASSERT_EQ(QGuiApplication::platformName(), "xcb");
    QString reason;
    ASSERT_TRUE(widgets::VtkOpenGLWidget::openGLAvailable(&reason)) << reason.toStdString();
    document_.reset(cell, {});
    view_.setDocument(&document_);
    view_.resize(800, 600);
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
    ASSERT_TRUE(view_.hasOpenGL());
    ASSERT_FALSE(view_.grabImage().isNull());  // renders once: camera and actors in place
  }

  void send(QEvent::Type type, const QPointF& at, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QWidget* gl = view_.glWidget();
    QMouseEvent event(type, at, gl->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(gl, &event);
  }

  widgets::CellDocument document_;
  widgets::CellView view_;
};

}  // namespace cablecell::testing
