// SPDX-License-Identifier: GPL-3.0-or-later
// The properties of the selected element with their units. A typed value goes through
// CellDocument::setProperty: refused values (limits, model::validate) are not applied, the
// field returns to the current value and the reason is shown under the form.
#pragma once

#include "widgets/document/element.hpp"
#include "widgets/document/properties.hpp"

#include <QPointer>
#include <QWidget>

#include <map>

class QFormLayout;
class QLabel;
class QScrollArea;

namespace cablecell::widgets {

class CellDocument;

class PropertyEditor : public QWidget {
  Q_OBJECT

 public:
  explicit PropertyEditor(QWidget* parent = nullptr);
  void setDocument(CellDocument* document);
  [[nodiscard]] const ElementRef& element() const { return element_; }
  // The editor widget of a property (QLineEdit, QComboBox or QCheckBox), named by its key.
  [[nodiscard]] QWidget* editorFor(const QString& key) const;
  // Applies text as typed (degrees for angles); false and the reason when refused.
  bool commit(const QString& key, const QString& text, QString* error = nullptr);
  [[nodiscard]] QString lastError() const;
  // The limits as each field's tooltip states them, in the unit typed ("\nmust be > 0, <= 10000");
  // empty for a field without limits.
  [[nodiscard]] static QString limitsText(const PropertyInfo& info);

 public slots:
  void setElement(const cablecell::widgets::ElementRef& ref);

 signals:
  void editRefused(const QString& reason, const cablecell::widgets::ElementRef& ref);

 private:
  void rebuild();
  void refreshValues();
  void showError(const QString& message);
  [[nodiscard]] QString displayText(const PropertyInfo& info, const QVariant& value) const;

  CellDocument* document_ = nullptr;  // outlives this widget (the window owns both)
  ElementRef element_;
  QLabel* title_ = nullptr;
  QWidget* form_host_ = nullptr;
  QFormLayout* form_ = nullptr;
  QLabel* error_ = nullptr;
  std::map<QString, PropertyInfo> infos_;
  std::map<QString, QWidget*> editors_;
};

}  // namespace cablecell::widgets
