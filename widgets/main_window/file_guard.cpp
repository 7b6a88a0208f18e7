// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/main_window/file_guard.hpp"

#include "widgets/main_window/autosave.hpp"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>

namespace cablecell::widgets {

QByteArray file_fingerprint(const QString& file) {
  if (!QFileInfo(file).isFile()) return {};
  QFile in(file);
  if (!in.open(QIODevice::ReadOnly)) return {};
  QCryptographicHash hash(QCryptographicHash::Sha256);
  if (!hash.addData(&in)) return {};
  return hash.result();
}

OpenFileLock::OpenFileLock() = default;
OpenFileLock::~OpenFileLock() = default;

bool OpenFileLock::claim(const QString& file, qint64* holder) {
  const QFileInfo info(file);
  // One file reached by two paths (a link, "..") is one file.
  const QString key = info.exists() ? info.canonicalFilePath() : info.absoluteFilePath();
  if (lock_ && key == file_) return true;
  release();
  if (file.isEmpty()) return true;
  QDir().mkpath(Autosave::folder());
  const QString name =
      QString::fromLatin1(QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex().left(16));
  auto lock = std::make_unique<QLockFile>(Autosave::folder() + QStringLiteral("/open-") + name +
                                          QStringLiteral(".lock"));
  // Held as long as the file is open: only a dead holder makes it stale, never its age.
  lock->setStaleLockTime(0);
  if (lock->tryLock(0)) {
    file_ = key;
    lock_ = std::move(lock);
    return true;
  }
  // A lock that cannot be made at all (a read-only folder) says nothing about other windows.
  if (lock->error() != QLockFile::LockFailedError) return true;
  if (holder) {
    qint64 pid = 0;
    *holder = lock->getLockInfo(&pid, nullptr, nullptr) ? pid : 0;
  }
  return false;
}

void OpenFileLock::release() {
  lock_.reset();
  file_.clear();
}

}  // namespace cablecell::widgets
