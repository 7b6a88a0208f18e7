// SPDX-License-Identifier: GPL-3.0-or-later
// File → Save and Save As offer the cell file extension: the dialog proposes NAME.cablecell.json,
// filters on it, and a name typed without an extension is saved with it.
#include "qt_test_app.hpp"

#include "cablecell/model/cell_io.hpp"
#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QTimer>

#include <gtest/gtest.h>

#include <functional>

namespace cablecell::widgets {
namespace {

QAction* file_action(MainWindow& window, const QString& text) {
  for (QAction* menu : window.menuBar()->actions()) {
    if (menu->menu() == nullptr) continue;
    for (QAction* a : menu->menu()->actions()) {
      if (a->text() == text) return a;
    }
  }
  return nullptr;
}

struct SeenDialog {
  bool shown = false;
  QString proposed;  // the file name the dialog offered
  QString default_suffix;
  QStringList filters;
};

// Triggers `action` and answers the save dialog it opens with `typed` (a file name in `folder`),
// or cancels it when `typed` is empty.
SeenDialog answer_save_dialog(QAction* action, const QString& folder, const QString& typed) {
  SeenDialog seen;
  std::function<void()> answer = [&] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) {
      QTimer::singleShot(10, answer);  // not shown yet
      return;
    }
    seen.shown = true;
    const QStringList selected = dialog->selectedFiles();
    seen.proposed = selected.isEmpty() ? QString() : QFileInfo(selected.constFirst()).fileName();
    seen.default_suffix = dialog->defaultSuffix();
    seen.filters = dialog->nameFilters();
    if (typed.isEmpty()) {
      dialog->reject();
      return;
    }
    dialog->setDirectory(folder);
    dialog->selectFile(typed);
    static_cast<QDialog*>(dialog)->accept();  // QFileDialog's own accept() is protected
  };
  QTimer::singleShot(0, answer);
  action->trigger();
  return seen;
}

class CellSaveDialog : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.askSaveChanges = [] { return QMessageBox::Discard; };
    window_.document()->reset(testing::paper_cell(), {});
    ASSERT_TRUE(folder_.isValid());
  }
  void TearDown() override {
    window_.askSaveChanges = [] { return QMessageBox::Discard; };
    window_.close();
  }
  MainWindow window_;
  QTemporaryDir folder_;
};

TEST_F(CellSaveDialog, SaveOfANewCellOffersTheCellExtension) {
  QAction* save = file_action(window_, QObject::tr("&Save"));
  ASSERT_NE(save, nullptr);
  const SeenDialog seen = answer_save_dialog(save, folder_.path(), {});
  ASSERT_TRUE(seen.shown);
  EXPECT_EQ(seen.proposed, "untitled.cablecell.json");
  EXPECT_EQ(seen.default_suffix, "cablecell.json");
  ASSERT_FALSE(seen.filters.isEmpty());
  EXPECT_TRUE(seen.filters.constFirst().contains("(*.cablecell.json)"))
      << seen.filters.constFirst().toStdString();
  EXPECT_TRUE(window_.document()->filePath().isEmpty());  // cancelled: nothing saved
}

TEST_F(CellSaveDialog, ANameTypedWithoutExtensionIsSavedWithIt) {
  QAction* save = file_action(window_, QObject::tr("&Save"));
  ASSERT_NE(save, nullptr);
  const SeenDialog seen = answer_save_dialog(save, folder_.path(), "hall");
  ASSERT_TRUE(seen.shown);
  const QString expected = folder_.filePath("hall.cablecell.json");
  EXPECT_EQ(window_.document()->filePath(), expected);
  EXPECT_TRUE(QFile::exists(expected));
  EXPECT_FALSE(QFile::exists(folder_.filePath("hall")));
  EXPECT_TRUE(model::load_cell(expected.toStdString()).ok());
}

TEST_F(CellSaveDialog, SaveAsOffersTheCurrentNameWithTheCellExtension) {
  // A cell opened from a plain .json file is offered under the cell extension.
  const QString plain = folder_.filePath("old.json");
  ASSERT_TRUE(window_.saveTo(plain));
  QAction* save_as = file_action(window_, QObject::tr("Save &As..."));
  ASSERT_NE(save_as, nullptr);
  const SeenDialog seen = answer_save_dialog(save_as, folder_.path(), "copy.cablecell.json");
  ASSERT_TRUE(seen.shown);
  EXPECT_EQ(seen.proposed, "old.cablecell.json");
  EXPECT_EQ(window_.document()->filePath(), folder_.filePath("copy.cablecell.json"));
  EXPECT_TRUE(QFile::exists(folder_.filePath("copy.cablecell.json")));
}

}  // namespace
}  // namespace cablecell::widgets
