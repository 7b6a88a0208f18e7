// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/main_window/autosave.hpp"

#include "cablecell/model/cell_io.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>
#include <QUuid>

#include <string>

namespace cablecell::widgets {

namespace {

const QString kOriginSuffix = QStringLiteral(".origin");

std::unique_ptr<QLockFile> lock_for(const QString& autosave) {
  auto lock = std::make_unique<QLockFile>(autosave + QStringLiteral(".lock"));
  // Held for the writer's whole life: only a dead owner makes it stale, never its age.
  lock->setStaleLockTime(0);
  return lock;
}

QString holder_of(const QLockFile& lock) {
  qint64 pid = 0;
  return lock.getLockInfo(&pid, nullptr, nullptr) ? QString::number(pid) : QStringLiteral("?");
}

struct Origin {
  QString original_file;
  QString base_dir;
  QByteArray original_content;
};

Origin read_origin(const QString& autosave) {
  Origin origin;
  QFile in(autosave + kOriginSuffix);
  if (in.open(QIODevice::ReadOnly)) {
    const QByteArray text = in.readAll();
    const QJsonObject json = QJsonDocument::fromJson(text).object();
    if (!json.isEmpty()) {
      origin.original_file = json.value(QStringLiteral("file")).toString();
      origin.base_dir = json.value(QStringLiteral("base_dir")).toString();
      origin.original_content =
          QByteArray::fromHex(json.value(QStringLiteral("fingerprint")).toString().toLatin1());
    } else {
      // Earlier designers wrote two lines: their process id, then the original file.
      const QList<QByteArray> lines = text.split('\n');
      if (lines.size() > 1) origin.original_file = QString::fromUtf8(lines[1]);
    }
  }
  if (origin.base_dir.isEmpty()) {
    origin.base_dir =
        QFileInfo(origin.original_file.isEmpty() ? autosave : origin.original_file).absolutePath();
  }
  return origin;
}

QString problems_text(const model::Problems& problems) {
  QStringList lines;
  for (const auto& p : problems) lines << QString::fromStdString(p.to_string());
  return lines.join(QLatin1Char('\n'));
}

}  // namespace

Autosave::Autosave()
    : path_(folder() + QStringLiteral("/%1-%2.json")
                           .arg(QCoreApplication::applicationPid())
                           .arg(QUuid::createUuid().toString(QUuid::Id128).left(12))),
      // A cell never saved resolves relative mesh paths against the working folder.
      base_dir_(QDir::currentPath()) {}

Autosave::~Autosave() = default;

QString Autosave::folder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

bool Autosave::write(const model::Cell& cell, const QString& original_file,
                     const QByteArray& original_content, QString* error) {
  QDir().mkpath(QFileInfo(path_).absolutePath());
  if (!lock_) {
    auto lock = lock_for(path_);
    if (!lock->tryLock(0)) {
      if (error) *error = tr("cannot lock %1 (held by process %2)").arg(lock->fileName(), holder_of(*lock));
      return false;
    }
    lock_ = std::move(lock);
  }
  QJsonObject origin;
  origin.insert(QStringLiteral("pid"), QCoreApplication::applicationPid());
  origin.insert(QStringLiteral("file"), original_file);
  origin.insert(QStringLiteral("base_dir"),
                original_file.isEmpty() ? base_dir_ : QFileInfo(original_file).absolutePath());
  origin.insert(QStringLiteral("fingerprint"), QString::fromLatin1(original_content.toHex()));
  std::string why;
  // The origin first: a cell found without it would resolve its mesh paths in the wrong folder.
  if (!model::write_file_atomically(std::filesystem::path((path_ + kOriginSuffix).toStdString()),
                                    QJsonDocument(origin).toJson().toStdString(), &why) ||
      !model::save_cell(cell, std::filesystem::path(path_.toStdString()), &why)) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  return true;
}

void Autosave::remove() {
  // The cell first, so that a crash half way leaves no autosave without its origin.
  QFile::remove(path_);
  QFile::remove(path_ + kOriginSuffix);
  lock_.reset();
}

std::optional<RecoveredCell> Autosave::take_over(const QString& file, QString* error) {
  const QString absolute = QFileInfo(file).absoluteFilePath();
  const auto fail = [error](const QString& why) {
    if (error) *error = why;
    return std::nullopt;
  };
  if (absolute == path_) return fail(tr("%1 is this window's own autosave").arg(absolute));
  auto lock = lock_for(absolute);
  if (!lock->tryLock(0)) {
    return fail(tr("%1 belongs to a Cablecell window that is still open (process %2)")
                    .arg(absolute, holder_of(*lock)));
  }
  if (!QFileInfo(absolute).isFile()) return fail(tr("%1 is not an autosave file").arg(absolute));
  QFile in(absolute);
  if (!in.open(QIODevice::ReadOnly)) return fail(tr("%1: %2").arg(absolute, in.errorString()));
  const std::string text = in.readAll().toStdString();
  const Origin origin = read_origin(absolute);
  auto loaded = model::cell_from_json_text(text, std::filesystem::path(origin.base_dir.toStdString()));
  if (!loaded.ok()) return fail(tr("%1:\n%2").arg(absolute, problems_text(loaded.problems)));
  remove();
  path_ = absolute;
  base_dir_ = origin.base_dir;
  lock_ = std::move(lock);
  return RecoveredCell{std::move(*loaded.value), origin.original_file, origin.original_content};
}

QStringList Autosave::pending() {
  QStringList out;
  const QDir dir(folder());
  for (const QString& name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Time)) {
    const QString file = dir.filePath(name);
    // Taken only to see whether the writer lives; released at once.
    if (lock_for(file)->tryLock(0)) out << file;
  }
  return out;
}

bool Autosave::discard(const QString& file) {
  const auto lock = lock_for(file);
  if (!lock->tryLock(0)) return false;
  QFile::remove(file);
  QFile::remove(file + kOriginSuffix);
  return true;
}

}  // namespace cablecell::widgets
