// SPDX-License-Identifier: GPL-3.0-or-later
// The main window on the paper cell, shown and exposed, that discards unsaved changes when
// closed: where the widget and render tests of the whole window start.
#pragma once

#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"

#include <QMessageBox>
#include <QTest>

#include <gtest/gtest.h>

namespace cablecell::testing {

inline void show_paper_window(widgets::MainWindow& window) {
  window.askSaveChanges = [] { return QMessageBox::Discard; };
  window.document()->reset(paper_cell(), {});
  window.resize(1280, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
}

}  // namespace cablecell::testing
