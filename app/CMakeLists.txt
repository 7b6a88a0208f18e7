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
