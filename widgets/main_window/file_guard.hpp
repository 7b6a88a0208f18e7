// SPDX-License-Identifier: GPL-3.0-or-later
// Guards a cell file against a second writer: another designer window that has it open (a lock
// keyed by the file's path in the autosave folder), or any program that changed it since this
// window read or wrote it (a fingerprint of its content).
#pragma once

#include <QByteArray>
#include <QString>

#include <memory>

class QLockFile;

namespace cablecell::widgets {

// SHA-256 of the file's bytes; empty when it cannot be read (missing, not a regular file).
// The content, not the modification time: a rewrite within the clock's resolution still shows.
QByteArray file_fingerprint(const QString& file);

// Marks a cell file as open in this window while the window has it open.
class OpenFileLock {
 public:
  OpenFileLock();
  ~OpenFileLock();
  OpenFileLock(const OpenFileLock&) = delete;
  OpenFileLock& operator=(const OpenFileLock&) = delete;

  // Claims `file` for this window, releasing the file claimed before. False when a live designer
  // window (of this process or another) has it open; `holder` is then that window's process id.
  bool claim(const QString& file, qint64* holder = nullptr);
  void release();

 private:
  QString file_;
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace cablecell::widgets
