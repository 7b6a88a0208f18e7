// SPDX-License-Identifier: GPL-3.0-or-later
// A window's autosave: its unsaved cell, kept in the application data folder until the content is
// safely elsewhere (saved by the user, or taken over by a window that autosaves it again).
//
// Each autosave belongs to the window that wrote it: a QLockFile beside it is held while that
// window lives, so no other designer process offers, takes or deletes it. When the process dies,
// even as a zombie not yet reaped by its parent, QLockFile finds the lock stale and the autosave
// can be recovered. Beside the cell, an ".origin" file records the file it belongs to and the
// folder its relative mesh paths resolve against, so it loads from the autosave folder.
#pragma once

#include "cablecell/model/cell.hpp"

#include <QByteArray>
#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

class QLockFile;

namespace cablecell::widgets {

// What a left-over autosave holds.
struct RecoveredCell {
  model::Cell cell;
  QString original_file;        // the cell file it belongs to; empty for a cell never saved
  QByteArray original_content;  // fingerprint of that file when the writer last read or wrote it
};

class Autosave {
  Q_DECLARE_TR_FUNCTIONS(Autosave)

 public:
  Autosave();
  // Releases the lock and keeps the files: a window that goes without being closed loses nothing.
  ~Autosave();
  Autosave(const Autosave&) = delete;
  Autosave& operator=(const Autosave&) = delete;

  static QString folder();
  [[nodiscard]] QString path() const { return path_; }

  // Writes the cell atomically and holds its lock. `original_file` is the cell file the edit
  // belongs to (empty: never saved), `original_content` that file's fingerprint as last read or
  // written (file_fingerprint()).
  bool write(const model::Cell& cell, const QString& original_file, const QByteArray& original_content,
             QString* error);
  // Deletes this window's autosave, never another's.
  void remove();

  // Makes a left-over autosave this window's own, after loading it with the folder its mesh
  // paths resolve against; this window's previous autosave is deleted. On failure (the writer
  // lives, the file cannot be read or loaded) nothing changes and nothing is deleted.
  std::optional<RecoveredCell> take_over(const QString& file, QString* error);

  // Autosaves whose writer is gone, newest first.
  static QStringList pending();
  // Deletes a left-over autosave the user chose not to recover; false (and nothing deleted)
  // while its writer lives.
  static bool discard(const QString& file);

 private:
  QString path_;
  QString base_dir_;  // where relative mesh paths resolve when there is no original file
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace cablecell::widgets
