// SPDX-License-Identifier: GPL-3.0-or-later
// The name a cell gets when it is saved under a new name: the one extension the MIME type's glob
// and the designer's dialogs know.
#include "cablecell/model/cell_io.hpp"

#include <gtest/gtest.h>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;

TEST(CellFileName, TheExtensionIsCablecellJson) { EXPECT_EQ(kCellFileExtension, ".cablecell.json"); }

TEST(CellFileName, AddsTheExtensionToABareName) {
  EXPECT_EQ(with_cell_file_extension("New cell"), fs::path("New cell.cablecell.json"));
  EXPECT_EQ(with_cell_file_extension("paper-2014"), fs::path("paper-2014.cablecell.json"));
  EXPECT_EQ(with_cell_file_extension("/home/me/cells/hall"), fs::path("/home/me/cells/hall.cablecell.json"));
}

TEST(CellFileName, ReplacesAPlainJsonOrCablecellExtension) {
  EXPECT_EQ(with_cell_file_extension("/tmp/cell.json"), fs::path("/tmp/cell.cablecell.json"));
  EXPECT_EQ(with_cell_file_extension("hall.cablecell"), fs::path("hall.cablecell.json"));
}

TEST(CellFileName, KeepsANameThatHasIt) {
  EXPECT_EQ(with_cell_file_extension("/tmp/hall.cablecell.json"), fs::path("/tmp/hall.cablecell.json"));
}

TEST(CellFileName, KeepsOtherDotsInTheName) {
  EXPECT_EQ(with_cell_file_extension("hall v1.2"), fs::path("hall v1.2.cablecell.json"));
  EXPECT_EQ(with_cell_file_extension("hall.txt"), fs::path("hall.txt.cablecell.json"));
}

TEST(CellFileName, AnExtensionAloneIsANameToo) {
  // ".json" alone is a hidden file's name, not an extension: nothing is left to keep.
  EXPECT_EQ(with_cell_file_extension(".json"), fs::path(".json.cablecell.json"));
  EXPECT_EQ(with_cell_file_extension(""), fs::path(""));
  EXPECT_EQ(with_cell_file_extension("/tmp/"), fs::path("/tmp/"));
}

}  // namespace
}  // namespace cablecell::model
