# SPDX-License-Identifier: GPL-3.0-or-later
# The cell description: plain C++20 + Eigen + nlohmann-json. No Qt, no VTK.
file(GLOB CABLECELL_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB CABLECELL_EXAMPLE_CELLS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/cells/*.json)

# The example cells are compiled into the library so that `cablecell example` and the GUI's
# Examples menu work from any install location.
set(CABLECELL_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp)
# The list travels '|'-separated: a ';' would split the shell command.
string(REPLACE ";" "|" CABLECELL_EXAMPLE_LIST "${CABLECELL_EXAMPLE_CELLS}")
add_custom_command(
  OUTPUT ${CABLECELL_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CABLECELL_EMBEDDED} "-DINPUTS=${CABLECELL_EXAMPLE_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${CABLECELL_EXAMPLE_CELLS} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding example cells"
  VERBATIM)

add_library(cablecell_model STATIC ${CABLECELL_MODEL_SOURCES} ${CABLECELL_EMBEDDED})
add_library(Cablecell::model ALIAS cablecell_model)
target_include_directories(cablecell_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cablecell_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
set_target_properties(cablecell_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
cablecell_warnings(cablecell_model)
