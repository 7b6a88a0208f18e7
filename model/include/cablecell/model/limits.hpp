// The most cables and reconfiguration parameters a cell may have: validation refuses more, and
// the compute library sizes its fixed-capacity vectors by them (compute/types.hpp).
#pragma once

namespace cablecell::model {

inline constexpr int kMaxCellCables = 16;
inline constexpr int kMaxCellParameters = 16;

}  // namespace cablecell::model
