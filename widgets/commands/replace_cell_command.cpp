// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/commands/replace_cell_command.hpp"

#include "widgets/document/cell_document.hpp"

namespace cablecell::widgets {

ReplaceCellCommand::ReplaceCellCommand(CellDocument* document, model::Cell before, model::Cell after,
                                       int drag, const QString& text)
    : document_(document), before_(std::move(before)), after_(std::move(after)), drag_(drag) {
  setText(text);
  setObsolete(before_ == after_);
}

void ReplaceCellCommand::undo() { document_->applyCell(before_); }
void ReplaceCellCommand::redo() { document_->applyCell(after_); }

bool ReplaceCellCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const ReplaceCellCommand*>(other);
  if (!next || drag_ == 0 || next->drag_ != drag_) return false;
  after_ = next->after_;
  setObsolete(after_ == before_);
  return true;
}

}  // namespace cablecell::widgets
