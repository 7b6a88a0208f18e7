// The names of the model's enumerations as the file format and the command line write them.
#pragma once

#include "cablecell/model/cell.hpp"

namespace cablecell::model {

const char* to_string(CableModel model);  // "straight", "hefty", "catenary"
const char* to_string(EnergyMode mode);   // "absolute", "motoring", "regenerative"

}  // namespace cablecell::model
