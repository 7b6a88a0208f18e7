# SPDX-License-Identifier: GPL-3.0-or-later
# Strict warnings for our own targets only (not for Eigen, VTK or Qt headers, which are SYSTEM).
function(cablecell_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wsign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference
      -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 false positives on Eigen's fixed-capacity (max-size) matrices: it cannot see that
      # the run-time size is bounded by the capacity (GCC bugs 106199, 107986).
      target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-array-bounds -Wno-restrict)
    endif()
    if(CABLECELL_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
