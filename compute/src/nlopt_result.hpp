// SPDX-License-Identifier: GPL-3.0-or-later
// The name a result of NLopt's optimize() is reported by in the offline and trajectory optima.
#pragma once

#include <nlopt.hpp>

#include <string>

namespace cablecell::compute {

inline std::string nlopt_result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval-reached";
    case nlopt::FTOL_REACHED:
      return "ftol-reached";
    case nlopt::XTOL_REACHED:
      return "xtol-reached";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval-reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime-reached";
    default:
      return "nlopt-" + std::to_string(static_cast<int>(r));
  }
}

}  // namespace cablecell::compute
