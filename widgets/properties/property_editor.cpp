// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/properties/property_editor.hpp"

#include "cablecell/model/units.hpp"
#include "widgets/document/cell_document.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

namespace cablecell::widgets {

PropertyEditor::PropertyEditor(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("propertyEditor"));
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(this);
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  title_->setWordWrap(true);
  layout->addWidget(title_);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  form_host_ = new QWidget(scroll);
  form_ = new QFormLayout(form_host_);
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  scroll->setWidget(form_host_);
  layout->addWidget(scroll, 1);
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("propertyError"));
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color: #b00020;"));
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->hide();
  layout->addWidget(error_);
  rebuild();
}

void PropertyEditor::setDocument(CellDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  element_ = {};
  if (document_) {
    connect(document_, &CellDocument::cellReset, this, [this] {
      if (!element_exists(document_->cell(), element_)) element_ = {};
      rebuild();
    });
    connect(document_, &CellDocument::propertyChanged, this, [this](const ElementRef& ref, const QString&) {
      if (ref == element_) refreshValues();
    });
  }
  rebuild();
}

void PropertyEditor::setElement(const ElementRef& ref) {
  if (ref == element_) return;
  element_ = ref;
  error_->hide();
  rebuild();
}

QWidget* PropertyEditor::editorFor(const QString& key) const {
  const auto it = editors_.find(key);
  return it == editors_.end() ? nullptr : it->second;
}

QString PropertyEditor::lastError() const {
  return error_->isVisible() || !error_->text().isEmpty() ? error_->text() : QString();
}

QString PropertyEditor::displayText(const PropertyInfo& info, const QVariant& value) const {
  switch (info.type) {
    case PropertyType::Number: {
      const double si = value.toDouble();
      return QString::number(info.degrees ? model::degrees_from_radians(si) : si, 'g', 10);
    }
    case PropertyType::Integer:
      return QString::number(value.toInt());
    default:
      return value.toString();
  }
}

QString PropertyEditor::limitsText(const PropertyInfo& info) {
  const auto shown = [&](double si) {
    return QString::number(info.degrees ? model::degrees_from_radians(si) : si, 'g', 10);
  };
  QString text;
  if (std::isfinite(info.min)) text += QString("%1 %2").arg(info.min_exclusive ? ">" : ">=", shown(info.min));
  if (std::isfinite(info.max)) {
    if (!text.isEmpty()) text += ", ";
    text += QString("%1 %2").arg(info.max_exclusive ? "<" : "<=", shown(info.max));
  }
  return text.isEmpty() ? text : "\n" + tr("must be %1").arg(text);
}

void PropertyEditor::rebuild() {
  while (form_->rowCount() > 0) form_->removeRow(0);
  editors_.clear();
  infos_.clear();
  if (!document_ || !element_.valid()) {
    title_->setText(tr("Select an element in the tree or the 3D view."));
    return;
  }
  const model::Cell& cell = document_->cell();
  title_->setText(
      QString("%1: %2").arg(QString::fromLatin1(kind_name(element_.kind)), element_label(cell, element_)));
  for (const PropertyInfo& info : element_properties(cell, element_)) {
    infos_[info.key] = info;
    QWidget* editor = nullptr;
    const QString key = info.key;
    switch (info.type) {
      case PropertyType::Number:
      case PropertyType::Integer:
      case PropertyType::Text: {
        auto* line = new QLineEdit(form_host_);
        connect(line, &QLineEdit::editingFinished, this, [this, line, key] {
          if (line->isModified()) {
            line->setModified(false);
            commit(key, line->text());
          }
        });
        editor = line;
        break;
      }
      case PropertyType::Choice: {
        auto* combo = new QComboBox(form_host_);
        combo->addItems(info.choices);
        connect(combo, &QComboBox::activated, this,
                [this, combo, key](int) { commit(key, combo->currentText()); });
        editor = combo;
        break;
      }
      case PropertyType::Bool: {
        auto* check = new QCheckBox(form_host_);
        connect(check, &QCheckBox::clicked, this,
                [this, key](bool on) { commit(key, on ? QStringLiteral("true") : QStringLiteral("false")); });
        editor = check;
        break;
      }
    }
    editor->setObjectName(key);
    QString tip = info.pointer;
    tip += limitsText(info);
    editor->setToolTip(tip);
    editors_[key] = editor;
    QWidget* field = editor;
    if (!info.unit.isEmpty()) {
      field = new QWidget(form_host_);
      auto* row = new QHBoxLayout(field);
      row->setContentsMargins(0, 0, 0, 0);
      row->addWidget(editor, 1);
      auto* unit = new QLabel(info.unit, field);
      unit->setMinimumWidth(40);
      row->addWidget(unit);
    }
    form_->addRow(info.label, field);
  }
  refreshValues();
}

void PropertyEditor::refreshValues() {
  if (!document_) return;
  for (const auto& [key, editor] : editors_) {
    const auto value = property_value(document_->cell(), element_, key);
    if (!value) continue;
    const PropertyInfo& info = infos_[key];
    const QSignalBlocker blocker(editor);
    if (auto* line = qobject_cast<QLineEdit*>(editor)) {
      line->setText(displayText(info, *value));
      line->setModified(false);
    } else if (auto* combo = qobject_cast<QComboBox*>(editor)) {
      combo->setCurrentText(value->toString());
    } else if (auto* check = qobject_cast<QCheckBox*>(editor)) {
      check->setChecked(value->toBool());
    }
  }
}

void PropertyEditor::showError(const QString& message) {
  error_->setText(message);
  error_->setVisible(!message.isEmpty());
}

bool PropertyEditor::commit(const QString& key, const QString& text, QString* error) {
  QString reason;
  bool applied = false;
  const auto it = infos_.find(key);
  if (!document_ || it == infos_.end()) {
    reason = tr("no property \"%1\" here").arg(key);
  } else {
    const PropertyInfo& info = it->second;
    QVariant value;
    switch (info.type) {
      case PropertyType::Number:
      case PropertyType::Integer: {
        bool ok = false;
        // Accept both the C locale and the user's (a decimal comma).
        double typed = text.trimmed().toDouble(&ok);
        if (!ok) typed = locale().toDouble(text.trimmed(), &ok);
        if (!ok) {
          reason = tr("%1 (%2): \"%3\" is not a number").arg(info.label, info.pointer, text);
          break;
        }
        value = info.degrees ? model::radians_from_degrees(typed) : typed;
        break;
      }
      case PropertyType::Bool:
        value = text == QLatin1String("true");
        break;
      default:
        value = text;
        break;
    }
    if (reason.isEmpty()) applied = document_->setProperty(element_, key, value, &reason);
  }
  if (applied) {
    showError({});
  } else {
    showError(tr("Not applied: %1").arg(reason));
    emit editRefused(reason, element_);
    refreshValues();
  }
  if (error) *error = reason;
  return applied;
}

}  // namespace cablecell::widgets
