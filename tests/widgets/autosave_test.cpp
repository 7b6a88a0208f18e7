// SPDX-License-Identifier: GPL-3.0-or-later
// Autosave and recovery never lose an edit: an autosave loads from where it is, belongs to the
// window that wrote it until that window's process dies (a zombie counts as dead), and is deleted
// only once its content is saved or taken over by a window that autosaves it again. A cell file
// changed on disk is never silently replaced, and a file open in two windows is pointed out.
#include "qt_test_app.hpp"

#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/validation.hpp"
#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QListWidget>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace cablecell::widgets {
namespace {

// This program gets a home of its own before the first QStandardPaths lookup: the autosaves of
// the designer, or of other runs, are neither offered nor touched.
QTemporaryDir& private_home() {
  static QTemporaryDir home(QDir::tempPath() + QStringLiteral("/cablecell-autosave-test-XXXXXX"));
  return home;
}
const bool kPrivateHome = private_home().isValid() && qputenv("HOME", private_home().path().toLocal8Bit());

QByteArray file_bytes(const QString& file) {
  QFile in(file);
  return in.open(QIODevice::ReadOnly) ? in.readAll() : QByteArray();
}

double saved_mass(const QString& file) {
  const auto loaded = model::load_cell(std::filesystem::path(file.toStdString()));
  return loaded.ok() ? loaded.value->platform.mass : -1.0;
}

bool log_mentions(const MainWindow& window, const QString& text) {
  for (int i = 0; i < window.logList()->count(); ++i) {
    if (window.logList()->item(i)->text().contains(text)) return true;
  }
  return false;
}

std::string last_log(const MainWindow& window) {
  const int n = window.logList()->count();
  return n > 0 ? window.logList()->item(n - 1)->text().toStdString() : std::string();
}

// Collects a child process when the test ends, however it ends.
struct Reaper {
  pid_t pid;
  ~Reaper() {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
};

class AutosaveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(kPrivateHome);
    ASSERT_TRUE(
        QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).startsWith(private_home().path()));
    ASSERT_TRUE(cells_.isValid());
  }

  // A window that gets every answer from the test and never shows a dialog.
  std::unique_ptr<MainWindow> make_window() {
    auto window = std::make_unique<MainWindow>();
    window->askSaveChanges = [] { return QMessageBox::Discard; };
    answer_overwrite(*window);
    window->warnFileOpenElsewhere = [this](const QString& message) { warnings_ << message; };
    return window;
  }
  void answer_overwrite(MainWindow& window) {
    window.askOverwriteChangedFile = [this](const QString& file) {
      overwrite_questions_ << file;
      return overwrite_;
    };
  }

  QString save(const model::Cell& cell, const QString& name) {
    const QString file = cells_.filePath(name);
    std::string error;
    EXPECT_TRUE(model::save_cell(cell, std::filesystem::path(file.toStdString()), &error)) << error;
    return file;
  }
  QString plain_cell() { return save(testing::paper_cell(), QStringLiteral("cell.json")); }
  // A cell whose mesh obstacle is given relative to the cell file's folder.
  QString cell_with_relative_mesh() {
    EXPECT_TRUE(QDir(cells_.path()).mkpath(QStringLiteral("meshes")));
    EXPECT_TRUE(QFile::copy(QStringLiteral(CABLECELL_TEST_DATA_DIR "/meshes/unit_cube.obj"),
                            cells_.filePath(QStringLiteral("meshes/cabinet.obj"))));
    model::Cell cell = testing::paper_cell();
    cell.building.obstacles.push_back(
        {"cabinet", "Cabinet",
         model::MeshShape{"meshes/cabinet.obj", model::Vec3(8, -6, 0), model::Vec3::Zero(), 0.5}});
    EXPECT_TRUE(model::validate(cell, std::filesystem::path(cells_.path().toStdString())).empty());
    // Anywhere else, the mesh is not found.
    EXPECT_FALSE(model::validate(cell, std::filesystem::path(autosave_folder().toStdString())).empty());
    return save(cell, QStringLiteral("with-mesh.json"));
  }
  static QString autosave_folder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
  }
  // A window that opened `cell_file`, changed the platform mass and autosaved; null if it could
  // not open the file.
  std::unique_ptr<MainWindow> autosaved_window(const QString& cell_file, double mass) {
    auto window = make_window();
    if (!window->openFile(cell_file)) {
      ADD_FAILURE() << "cannot open " << cell_file.toStdString() << ": " << last_log(*window);
      return nullptr;
    }
    EXPECT_TRUE(window->document()->setProperty({ElementKind::Platform, {}}, "mass", mass));
    window->autosaveNow();
    return window;
  }
  static void set_mass(MainWindow& window, double mass) {
    ASSERT_TRUE(window.document()->setProperty({ElementKind::Platform, {}}, "mass", mass));
  }

  QTemporaryDir cells_;
  QStringList warnings_;
  QStringList overwrite_questions_;
  bool overwrite_ = false;
};

TEST_F(AutosaveTest, RecoversACellWhoseMeshPathIsRelativeToItsFile) {
  const QString cell_file = cell_with_relative_mesh();
  auto writer = autosaved_window(cell_file, 2600.0);
  ASSERT_TRUE(writer);
  const QString autosave = writer->autosavePath();
  ASSERT_TRUE(QFile::exists(autosave));
  writer.reset();  // gone without closing, as in a crash
  ASSERT_TRUE(MainWindow::pendingRecoveries().contains(autosave));

  auto reader = make_window();
  ASSERT_TRUE(reader->recover(autosave)) << last_log(*reader);
  const model::Cell& cell = reader->document()->cell();
  EXPECT_DOUBLE_EQ(cell.platform.mass, 2600.0);
  ASSERT_EQ(cell.building.obstacles.size(), testing::paper_cell().building.obstacles.size() + 1);
  // Still relative, as written: the cell file keeps working when its folder moves.
  EXPECT_EQ(std::get<model::MeshShape>(cell.building.obstacles.back().shape).path, "meshes/cabinet.obj");
  EXPECT_EQ(reader->document()->filePath(), QFileInfo(cell_file).absoluteFilePath());
  EXPECT_TRUE(reader->document()->isModified());
  // Back into its file, without a question: nobody changed the file meanwhile.
  ASSERT_TRUE(reader->saveTo(cell_file)) << last_log(*reader);
  EXPECT_TRUE(overwrite_questions_.isEmpty());
  EXPECT_DOUBLE_EQ(saved_mass(cell_file), 2600.0);
  EXPECT_FALSE(QFile::exists(autosave));
  EXPECT_FALSE(QFile::exists(reader->autosavePath()));
}

TEST_F(AutosaveTest, AFailedRecoveryKeepsTheAutosave) {
  const QString cell_file = plain_cell();
  auto writer = autosaved_window(cell_file, 2600.0);
  ASSERT_TRUE(writer);
  const QString autosave = writer->autosavePath();
  writer.reset();
  // Damaged after the crash (a full disk, a bad sector): it cannot be loaded.
  {
    QFile damaged(autosave);
    ASSERT_TRUE(damaged.open(QIODevice::WriteOnly | QIODevice::Truncate));
    damaged.write(R"({"format": "cablecell", "version": 1, "platf)");
  }
  const QByteArray damaged_bytes = file_bytes(autosave);

  auto reader = make_window();
  EXPECT_FALSE(reader->recover(autosave));
  EXPECT_TRUE(log_mentions(*reader, QStringLiteral("Could not recover")));
  EXPECT_EQ(file_bytes(autosave), damaged_bytes);
  EXPECT_TRUE(MainWindow::pendingRecoveries().contains(autosave));  // offered again next time
  // What the designer does next: it opens the cell file the autosave belongs to.
  ASSERT_TRUE(reader->openFile(cell_file));
  set_mass(*reader, 2700.0);
  reader->autosaveNow();
  EXPECT_NE(reader->autosavePath(), autosave);
  EXPECT_TRUE(reader->close());  // discarding this window's edits, not the left-over ones
  EXPECT_FALSE(QFile::exists(reader->autosavePath()));
  EXPECT_EQ(file_bytes(autosave), damaged_bytes);
  EXPECT_TRUE(MainWindow::pendingRecoveries().contains(autosave));
}

TEST_F(AutosaveTest, ASecondWindowOnTheSameFileLeavesTheFirstWindowsAutosave) {
  const QString cell_file = plain_cell();
  auto first = make_window();
  ASSERT_TRUE(first->openFile(cell_file));
  EXPECT_TRUE(warnings_.isEmpty());
  set_mass(*first, 2600.0);
  first->autosaveNow();
  const QString first_autosave = first->autosavePath();
  ASSERT_TRUE(QFile::exists(first_autosave));
  // Its window lives: it is not offered.
  EXPECT_FALSE(MainWindow::pendingRecoveries().contains(first_autosave));

  auto second = make_window();
  ASSERT_TRUE(second->openFile(cell_file));
  EXPECT_TRUE(QFile::exists(first_autosave));
  EXPECT_TRUE(log_mentions(*second, QStringLiteral("also open in another Cablecell window")));
  ASSERT_EQ(warnings_.size(), 1);
  EXPECT_TRUE(warnings_[0].contains(QStringLiteral("cell.json"))) << warnings_[0].toStdString();
  // Nor can it be taken from its living window.
  EXPECT_FALSE(second->recover(first_autosave));
  EXPECT_TRUE(QFile::exists(first_autosave));
  EXPECT_DOUBLE_EQ(second->document()->cell().platform.mass, testing::paper_cell().platform.mass);
  set_mass(*second, 2700.0);
  second->autosaveNow();
  const QString second_autosave = second->autosavePath();
  EXPECT_NE(second_autosave, first_autosave);
  EXPECT_TRUE(second->close());  // its own edits discarded
  second.reset();
  EXPECT_FALSE(QFile::exists(second_autosave));
  EXPECT_TRUE(QFile::exists(first_autosave));

  first.reset();  // the first window's process dies
  EXPECT_TRUE(MainWindow::pendingRecoveries().contains(first_autosave));
  auto third = make_window();
  ASSERT_TRUE(third->recover(first_autosave)) << last_log(*third);
  EXPECT_DOUBLE_EQ(third->document()->cell().platform.mass, 2600.0);
  EXPECT_EQ(warnings_.size(), 1);  // the file is no longer open anywhere else
}

TEST_F(AutosaveTest, SaveAsksBeforeReplacingAFileChangedOnDisk) {
  const QString cell_file = plain_cell();
  auto window = autosaved_window(cell_file, 2600.0);
  ASSERT_TRUE(window);
  const QString autosave = window->autosavePath();
  // Another program rewrites the file in place, keeping its size: only the content tells.
  QByteArray theirs = file_bytes(cell_file);
  const qsizetype at = theirs.indexOf("et al. 2014");
  ASSERT_GE(at, 0);
  theirs.replace(at, 11, "et al. 2015");
  {
    QFile out(cell_file);
    ASSERT_TRUE(out.open(QIODevice::ReadWrite));
    ASSERT_EQ(out.write(theirs), theirs.size());
  }

  overwrite_ = false;
  EXPECT_FALSE(window->saveTo(cell_file));
  ASSERT_EQ(overwrite_questions_.size(), 1);
  EXPECT_EQ(overwrite_questions_[0], QFileInfo(cell_file).absoluteFilePath());
  EXPECT_EQ(file_bytes(cell_file), theirs);
  EXPECT_TRUE(window->document()->isModified());
  EXPECT_TRUE(QFile::exists(autosave));
  // With nobody to ask (no answer given, test mode), the answer is no as well.
  window->askOverwriteChangedFile = nullptr;
  EXPECT_FALSE(window->saveTo(cell_file));
  EXPECT_EQ(file_bytes(cell_file), theirs);
  EXPECT_TRUE(QFile::exists(autosave));

  // Told to, it replaces the file; once this window wrote it, the next save asks nothing.
  answer_overwrite(*window);
  overwrite_ = true;
  ASSERT_TRUE(window->saveTo(cell_file));
  EXPECT_EQ(overwrite_questions_.size(), 2);
  EXPECT_DOUBLE_EQ(saved_mass(cell_file), 2600.0);
  EXPECT_FALSE(QFile::exists(autosave));
  set_mass(*window, 2700.0);
  ASSERT_TRUE(window->saveTo(cell_file));
  EXPECT_EQ(overwrite_questions_.size(), 2);
  EXPECT_DOUBLE_EQ(saved_mass(cell_file), 2700.0);
}

TEST_F(AutosaveTest, TheSecondOfTwoWindowsToSaveIsAsked) {
  const QString cell_file = plain_cell();
  auto first = make_window();
  auto second = make_window();
  ASSERT_TRUE(first->openFile(cell_file));
  ASSERT_TRUE(second->openFile(cell_file));
  set_mass(*first, 2600.0);
  set_mass(*second, 2700.0);
  ASSERT_TRUE(first->saveTo(cell_file));
  EXPECT_TRUE(overwrite_questions_.isEmpty());
  second->autosaveNow();
  overwrite_ = false;
  EXPECT_FALSE(second->saveTo(cell_file));
  EXPECT_EQ(overwrite_questions_.size(), 1);
  EXPECT_DOUBLE_EQ(saved_mass(cell_file), 2600.0);
  EXPECT_TRUE(second->document()->isModified());
  EXPECT_TRUE(QFile::exists(second->autosavePath()));
}

TEST_F(AutosaveTest, AFailedSaveKeepsTheAutosave) {
  const QString cell_file = plain_cell();
  auto window = autosaved_window(cell_file, 2600.0);
  ASSERT_TRUE(window);
  const QString autosave = window->autosavePath();
  // A folder where the file should be, then a folder that does not exist.
  EXPECT_FALSE(window->saveTo(cells_.path()));
  EXPECT_FALSE(window->saveTo(cells_.filePath(QStringLiteral("missing/cell.json"))));
  EXPECT_TRUE(log_mentions(*window, QStringLiteral("Could not save")));
  EXPECT_TRUE(QFile::exists(autosave));
  EXPECT_TRUE(window->document()->isModified());
  EXPECT_EQ(window->document()->filePath(), QFileInfo(cell_file).absoluteFilePath());
  // A save that works ends the autosave's job.
  ASSERT_TRUE(window->saveTo(cells_.filePath(QStringLiteral("elsewhere.json"))));
  EXPECT_FALSE(QFile::exists(autosave));
}

TEST_F(AutosaveTest, ASaveRefusedForAReadOnlyFileKeepsTheAutosave) {
  const QString cell_file = plain_cell();
  auto window = autosaved_window(cell_file, 2600.0);
  ASSERT_TRUE(window);
  const QString autosave = window->autosavePath();
  // Refused by the model from the permission bits, as an editor would, even when run as root.
  ASSERT_TRUE(QFile::setPermissions(cell_file, QFileDevice::ReadOwner | QFileDevice::ReadGroup));
  const QByteArray before = file_bytes(cell_file);
  EXPECT_FALSE(window->saveTo(cell_file));
  EXPECT_TRUE(log_mentions(*window, QStringLiteral("read-only"))) << last_log(*window);
  EXPECT_EQ(file_bytes(cell_file), before);
  EXPECT_TRUE(QFile::exists(autosave));
  EXPECT_TRUE(window->document()->isModified());
  EXPECT_TRUE(overwrite_questions_.isEmpty());
}

TEST_F(AutosaveTest, RecoveryIsOfferedRightAfterTheWriterDied) {
  const QString cell_file = plain_cell();
  int out[2];
  ASSERT_EQ(::pipe(out), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addclose(&actions, out[1]);
  std::vector<std::string> args{CABLECELL_AUTOSAVE_WRITER, QCoreApplication::organizationName().toStdString(),
                                QCoreApplication::applicationName().toStdString(), cell_file.toStdString(),
                                "2700"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ASSERT_EQ(spawned, 0) << std::strerror(spawned);
  const Reaper reaper{pid};
  std::string printed;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(out[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    printed.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(out[0]);
  // Dead but not yet reaped, as a crashed designer is until its parent collects it: its process
  // id still answers kill(pid, 0).
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT), 0);
  ASSERT_EQ(info.si_code, CLD_EXITED);
  ASSERT_EQ(info.si_status, 0) << printed;
  ASSERT_EQ(::kill(pid, 0), 0);
  const QString autosave = QString::fromLocal8Bit(printed).trimmed().split(QLatin1Char('\n')).last();
  ASSERT_TRUE(QFile::exists(autosave)) << printed;

  EXPECT_TRUE(MainWindow::pendingRecoveries().contains(autosave));
  auto window = make_window();
  ASSERT_TRUE(window->recover(autosave)) << last_log(*window);
  EXPECT_DOUBLE_EQ(window->document()->cell().platform.mass, 2700.0);
  EXPECT_EQ(window->document()->filePath(), QFileInfo(cell_file).absoluteFilePath());
  EXPECT_TRUE(warnings_.isEmpty());  // the dead window no longer has the file open
  // This window's now: kept, and offered to nobody, until its content is saved.
  EXPECT_TRUE(QFile::exists(window->autosavePath()));
  EXPECT_FALSE(MainWindow::pendingRecoveries().contains(window->autosavePath()));
  ASSERT_TRUE(window->saveTo(cell_file)) << last_log(*window);
  EXPECT_TRUE(overwrite_questions_.isEmpty());
  EXPECT_DOUBLE_EQ(saved_mass(cell_file), 2700.0);
  EXPECT_FALSE(QFile::exists(autosave));
  EXPECT_FALSE(QFile::exists(window->autosavePath()));
}

}  // namespace
}  // namespace cablecell::widgets
