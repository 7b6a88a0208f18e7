# SPDX-License-Identifier: GPL-3.0-or-later
# What a user runs, assembled once for the command line and the designer: the workcell built from
# a cell (geometry, interference, feasibility, the options of its analysis settings), the jobs
# (performance set, bounds, offline optimum, trajectory study, one pose, controller package) and
# their writers (report folder, CSV, SVG plots). C++20 over compute and model. No Qt, no VTK.
file(GLOB CABLECELL_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(cablecell_analysis STATIC ${CABLECELL_ANALYSIS_SOURCES})
add_library(Cablecell::analysis ALIAS cablecell_analysis)
target_include_directories(cablecell_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cablecell_analysis PUBLIC cablecell_compute cablecell_model)
set_target_properties(cablecell_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)
cablecell_warnings(cablecell_analysis)
# The controller package's setpoints must be the same bits whatever the CPU (compute/CMakeLists.txt).
target_compile_options(cablecell_analysis PRIVATE -ffp-contract=off)
