// One QApplication per test program, made before the first test and destroyed after the last
// (gtest_main provides main()). Settings and autosaves go to Qt's test locations.
#pragma once

#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

namespace cablecell::testing {

class QtApplicationEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("CablecellTests"));
    QApplication::setApplicationName(QStringLiteral("cablecell-tests"));
    app_ = new QApplication(argc_, argv_);
  }
  void TearDown() override {
    delete app_;
    app_ = nullptr;
  }

 private:
  int argc_ = 1;
  char name_[16] = "widgets_test";
  char* argv_[2] = {name_, nullptr};
  QApplication* app_ = nullptr;
};

// Registered during static initialisation, before gtest_main runs the tests.
inline ::testing::Environment* const qt_environment =
    ::testing::AddGlobalTestEnvironment(new QtApplicationEnvironment);

}  // namespace cablecell::testing
