// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/units.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

namespace cablecell::model {

// degrees · π overflows beyond about 5.7e307 degrees: there the constant ratio keeps a finite
// angle finite (such an angle is refused by validation, with its value, not as inf).
double radians_from_degrees(double degrees) {
  const double product = degrees * std::numbers::pi;
  return std::isfinite(product) || !std::isfinite(degrees) ? product / 180.0
                                                           : degrees * (std::numbers::pi / 180.0);
}

double degrees_from_radians(double radians) {
  if (!std::isfinite(radians)) return radians * 180.0;
  const double product = radians * 180.0;
  const double nearest =
      std::isfinite(product) ? product / std::numbers::pi : radians * (180.0 / std::numbers::pi);
  // Prefer the shortest decimal that maps back exactly: a file then reads "70", not 70.00000000000001.
  char buffer[40];
  for (int precision = 1; precision <= 17; ++precision) {
    const auto [end, ec] =
        std::to_chars(buffer, buffer + sizeof buffer, nearest, std::chars_format::general, precision);
    if (ec != std::errc()) continue;
    double candidate = 0;
    std::from_chars(buffer, end, candidate);
    if (radians_from_degrees(candidate) == radians) return candidate;
  }
  // Degrees are ~57 times coarser in ulps than radians: search the neighbours for an exact image.
  double up = nearest;
  double down = nearest;
  for (int step = 0; step < 64; ++step) {
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, -INFINITY);
    if (radians_from_degrees(up) == radians) return up;
    if (radians_from_degrees(down) == radians) return down;
  }
  return nearest;
}

}  // namespace cablecell::model
