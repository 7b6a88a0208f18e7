# SPDX-License-Identifier: GPL-3.0-or-later
# The command line (no Qt), then the executable that opens the designer when run without
# arguments (GUI builds) and runs the command line otherwise.
file(GLOB CABLECELL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(cablecell_cli STATIC ${CABLECELL_CLI_SOURCES})
target_include_directories(cablecell_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cablecell_cli PUBLIC cablecell_analysis PRIVATE TBB::tbb)
target_compile_definitions(cablecell_cli PRIVATE CABLECELL_VERSION="${PROJECT_VERSION}")
cablecell_warnings(cablecell_cli)

if(CABLECELL_GUI)
  file(GLOB CABLECELL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.hpp)
  add_executable(cablecell main.cpp ${CABLECELL_APP_SOURCES})
  target_link_libraries(cablecell PRIVATE cablecell_cli cablecell_widgets)
  target_compile_definitions(cablecell PRIVATE CABLECELL_WITH_GUI=1)
else()
  add_executable(cablecell main.cpp)
  target_link_libraries(cablecell PRIVATE cablecell_cli)
endif()
cablecell_warnings(cablecell)
install(TARGETS cablecell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page and the completions are kept under packaging/ and installed from there (a cross
# build never runs what it builds); this tool writes them from the option tables, and
# tests/cli/generated_files_test.cpp fails when the kept copies differ.
add_executable(cablecell_docgen docgen.cpp)
set_target_properties(cablecell_docgen PROPERTIES OUTPUT_NAME cablecell-docgen)
target_link_libraries(cablecell_docgen PRIVATE cablecell_cli)
cablecell_warnings(cablecell_docgen)
add_custom_target(update-generated-files
  COMMAND $<TARGET_FILE:cablecell_docgen> man > ${PROJECT_SOURCE_DIR}/packaging/cablecell.1
  COMMAND $<TARGET_FILE:cablecell_docgen> bash > ${PROJECT_SOURCE_DIR}/packaging/completion/cablecell.bash
  COMMAND $<TARGET_FILE:cablecell_docgen> zsh > ${PROJECT_SOURCE_DIR}/packaging/completion/_cablecell
  DEPENDS cablecell_docgen
  COMMENT "Writing packaging/cablecell.1 and packaging/completion/ from the option tables")
