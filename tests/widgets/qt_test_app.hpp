// SPDX-License-Identifier: GPL-3.0-or-later
// The QApplication of a widget test program (offscreen platform, set by CMake).
#pragma once

#include "qt_application.hpp"

namespace cablecell::testing {

// Registered during static initialisation, before gtest_main runs the tests.
inline ::testing::Environment* const qt_environment =
    ::testing::AddGlobalTestEnvironment(new QtApplicationEnvironment(QStringLiteral("cablecell-tests")));

}  // namespace cablecell::testing
