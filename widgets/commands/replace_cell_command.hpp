// SPDX-License-Identifier: GPL-3.0-or-later
// A structural edit kept as the whole cell before and after: adding or removing an element,
// or a handle drag that moves several fields at once. Cells are small (kilobytes), so storing
// both is simpler and safer than an inverse operation per kind of edit.
#pragma once

#include "cablecell/model/cell.hpp"

#include <QUndoCommand>

namespace cablecell::widgets {

class CellDocument;

class ReplaceCellCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0x6366;

  ReplaceCellCommand(CellDocument* document, model::Cell before, model::Cell after, int drag,
                     const QString& text);

  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return drag_ != 0 ? kId : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  CellDocument* document_;
  model::Cell before_;
  model::Cell after_;
  int drag_;
};

}  // namespace cablecell::widgets
