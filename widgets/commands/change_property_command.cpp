// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/commands/change_property_command.hpp"

#include "widgets/document/cell_document.hpp"

namespace cablecell::widgets {

ChangePropertyCommand::ChangePropertyCommand(CellDocument* document, ElementRef ref, QString key,
                                             QVariant before, QVariant after, int drag, const QString& text)
    : document_(document),
      ref_(std::move(ref)),
      key_(std::move(key)),
      before_(std::move(before)),
      after_(std::move(after)),
      drag_(drag) {
  setText(text);
  setObsolete(before_ == after_);
}

void ChangePropertyCommand::undo() { document_->applyProperty(ref_, key_, before_); }
void ChangePropertyCommand::redo() { document_->applyProperty(ref_, key_, after_); }

bool ChangePropertyCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const ChangePropertyCommand*>(other);
  if (!next || next->drag_ != drag_ || drag_ == 0 || next->ref_ != ref_ || next->key_ != key_) return false;
  after_ = next->after_;
  // QUndoStack deletes an obsolete command after the merge: a drag back to the start is no edit.
  setObsolete(after_ == before_);
  return true;
}

}  // namespace cablecell::widgets
