// SPDX-License-Identifier: GPL-3.0-or-later
// One QApplication per Qt test program, made before the first test and destroyed after the
// last (gtest_main provides main()). Settings and autosaves go to Qt's test locations.
// Each test program registers one environment (widgets: qt_test_app.hpp, render: render_app.hpp).
#pragma once

#include <QApplication>
#include <QStandardPaths>
#include <QString>

#include <gtest/gtest.h>

namespace cablecell::testing {

class QtApplicationEnvironment : public ::testing::Environment {
 public:
  explicit QtApplicationEnvironment(QString application_name)
      : application_name_(std::move(application_name)) {}
  void SetUp() override {
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("CablecellTests"));
    QApplication::setApplicationName(application_name_);
    before_application();
    app_ = new QApplication(argc_, argv_);
  }
  void TearDown() override {
    delete app_;
    app_ = nullptr;
  }

 protected:
  // What must happen before the QApplication exists (e.g. the default surface format).
  virtual void before_application() {}

 private:
  QString application_name_;
  int argc_ = 1;
  char name_[16] = "qt_test";
  char* argv_[2] = {name_, nullptr};
  QApplication* app_ = nullptr;
};

}  // namespace cablecell::testing
