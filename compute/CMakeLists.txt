# SPDX-License-Identifier: GPL-3.0-or-later
# Kinematics, dynamics, cable models, tension distribution, interference, bounds, offline and
# online optimisation, trajectories, energy. C++20 + Eigen + NLopt + FCL + oneTBB. No Qt, no VTK.
# The tension distribution, one file per algorithm, in src/tension/ with its private headers.
file(GLOB CABLECELL_COMPUTE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/tension/*.cpp)
add_library(cablecell_compute STATIC ${CABLECELL_COMPUTE_SOURCES})
add_library(Cablecell::compute ALIAS cablecell_compute)
target_include_directories(cablecell_compute PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cablecell_compute PUBLIC cablecell_model PRIVATE NLopt::nlopt fcl TBB::tbb Threads::Threads)
set_target_properties(cablecell_compute PROPERTIES POSITION_INDEPENDENT_CODE ON)
cablecell_warnings(cablecell_compute)
# Several paths promise the same bits (warm and cold solves, one wrench or four in vector lanes):
# a build for a CPU with FMA must not fuse a * b + c in some of them and not in others.
target_compile_options(cablecell_compute PRIVATE -ffp-contract=off)
