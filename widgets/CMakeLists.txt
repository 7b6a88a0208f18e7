# SPDX-License-Identifier: GPL-3.0-or-later
# Qt6 widgets, the VTK 3D view (through our own QOpenGLWidget bridge), undo commands.
# GLOBAL: the widget and render tests (tests/) link these imported targets too.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGLWidgets OpenGL Concurrent Charts Svg Test GLOBAL)
# Debian's VTK config needs MPI::MPI_C (docs/building.md, "CMake").
find_package(MPI COMPONENTS C QUIET GLOBAL)
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED GLOBAL)
endif()
# Never GUISupportQt/RenderingQt/ViewsQt: Debian built them against Qt5.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor FiltersSources FiltersCore
  FiltersGeneral FiltersModeling InteractionStyle InteractionWidgets RenderingCore RenderingOpenGL2
  RenderingFreeType RenderingAnnotation IOGeometry IOImage ImagingCore GLOBAL)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE CABLECELL_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(cablecell_widgets STATIC ${CABLECELL_WIDGETS_SOURCES})
target_include_directories(cablecell_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cablecell_widgets PUBLIC cablecell_analysis Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL
  Qt6::Concurrent Qt6::Charts Qt6::Svg ${VTK_LIBRARIES})
cablecell_warnings(cablecell_widgets)
vtk_module_autoinit(TARGETS cablecell_widgets MODULES ${VTK_LIBRARIES})
