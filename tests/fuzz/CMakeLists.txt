# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (clang only): configure with CC=clang-14 CXX=clang++-14 -DCABLECELL_FUZZ=ON
# (the preset `fuzz`). packaging/run-sanitizers.sh seeds, runs and replays them.
# libFuzzer steers by the code coverage it sees, and -fsanitize=fuzzer instruments only the fuzz
# targets themselves: the code they exercise needs the coverage instrumentation too.
foreach(library cablecell_model cablecell_compute cablecell_analysis cablecell_cli)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
set(CABLECELL_FUZZERS cell_loader_fuzzer cli_arguments_fuzzer mesh_reader_fuzzer controller_config_fuzzer
    trajectory_fuzzer command_fuzzer)
foreach(name IN LISTS CABLECELL_FUZZERS)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # fuzz_support.hpp copies the meshes that seed cells name from tests/data.
  target_compile_definitions(${name} PRIVATE CABLECELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  cablecell_warnings(${name})
endforeach()
target_link_libraries(cell_loader_fuzzer PRIVATE cablecell_model)
target_link_libraries(mesh_reader_fuzzer PRIVATE cablecell_model)
target_link_libraries(cli_arguments_fuzzer PRIVATE cablecell_cli)
target_link_libraries(command_fuzzer PRIVATE cablecell_cli)
target_link_libraries(controller_config_fuzzer PRIVATE cablecell_analysis)
target_link_libraries(trajectory_fuzzer PRIVATE cablecell_compute)
add_custom_target(fuzzers DEPENDS ${CABLECELL_FUZZERS})
