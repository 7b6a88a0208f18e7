// SPDX-License-Identifier: GPL-3.0-or-later
// The example cells embedded in the binary (sources in resources/cells/).
#pragma once

#include "cablecell/model/cell.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cablecell::model {

// Names: "paper-2014", "paper-2014-movable-cranes".
std::vector<std::string> example_names();
// The JSON text of an example, or empty when the name is unknown.
std::string_view example_json(std::string_view name);
// The parsed example; throws std::logic_error if the embedded text is invalid (a build defect).
Cell example_cell(std::string_view name);

}  // namespace cablecell::model
