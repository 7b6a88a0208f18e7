# libFuzzer targets (clang only): configure with CC=clang-14 CXX=clang++-14 -DCABLECELL_FUZZ=ON.
foreach(name cell_loader_fuzzer cli_arguments_fuzzer)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(cell_loader_fuzzer PRIVATE cablecell_model)
target_link_libraries(cli_arguments_fuzzer PRIVATE cablecell_cli)
