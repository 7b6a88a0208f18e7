// SPDX-License-Identifier: GPL-3.0-or-later
// Sets one property of one element (Tiled's ChangeValue shape): a drag pushes one command per
// step with the same drag id, and they merge into one undo step; a drag that ends where it
// started leaves nothing on the stack.
#pragma once

#include "widgets/document/element.hpp"

#include <QUndoCommand>
#include <QVariant>

namespace cablecell::widgets {

class CellDocument;

class ChangePropertyCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0x6365;  // one id for all property commands; mergeWith decides

  ChangePropertyCommand(CellDocument* document, ElementRef ref, QString key, QVariant before, QVariant after,
                        int drag, const QString& text);

  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return drag_ != 0 ? kId : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  CellDocument* document_;
  ElementRef ref_;
  QString key_;
  QVariant before_;
  QVariant after_;
  int drag_;
};

}  // namespace cablecell::widgets
