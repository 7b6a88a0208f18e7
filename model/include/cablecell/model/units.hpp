// SPDX-License-Identifier: GPL-3.0-or-later
// Degrees in files and on screen, radians inside. Everyone converts with these two functions so
// that an angle typed or read in degrees becomes the same radian value everywhere (and a cell
// saved after loading gives back the same bits).
#pragma once

namespace cablecell::model {

// The conversion the loader uses: degrees · π / 180, in that order (tests/support/paper_cell.hpp
// builds its angles the same way, so the bundled examples compare exactly).
double radians_from_degrees(double degrees);

// The shortest decimal degree value d with radians_from_degrees(d) == radians when one exists
// close by (always for angles that came from degrees); otherwise the nearest one, which comes
// back within one unit in the last place of the radian value.
double degrees_from_radians(double radians);

}  // namespace cablecell::model
