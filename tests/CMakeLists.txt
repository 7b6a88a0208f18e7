# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)
# valijson (libvalijson-dev, header only) checks files against the JSON Schemas in docs/schema/.
find_path(VALIJSON_INCLUDE_DIR valijson/validator.hpp)
if(NOT VALIJSON_INCLUDE_DIR)
  message(FATAL_ERROR "valijson not found: the schema tests need it (apt-get install libvalijson-dev, "
                      "packaging/debian-packages.txt); CABLECELL_TESTS=OFF builds without the tests")
endif()

# One executable per test file: a newcomer finds a failing test by its file name, and a broken
# file does not stop the others from building.
function(cablecell_add_tests folder)
  cmake_parse_arguments(ARG "" "LABEL" "LIBRARIES;ENVIRONMENT;INCLUDES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source IN LISTS sources)
    get_filename_component(stem ${source} NAME_WE)
    set(target ${folder}_${stem})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gmock GTest::gtest_main)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${ARG_INCLUDES})
    target_compile_definitions(${target} PRIVATE
      CABLECELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      CABLECELL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      CABLECELL_BINARY="$<$<TARGET_EXISTS:cablecell>:$<TARGET_FILE:cablecell>>"
      CABLECELL_BINARY_HAS_GUI=$<BOOL:${CABLECELL_GUI}>)
    cablecell_warnings(${target})
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${folder}." PROPERTIES LABELS ${ARG_LABEL}
      ENVIRONMENT "${ARG_ENVIRONMENT}" DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

cablecell_add_tests(model LABEL model LIBRARIES cablecell_model)
# The compute tests also check what the library keeps private: the tension distribution's building
# blocks (compute/src/tension/*.hpp) and the parallel loop (compute/src/parallel_for.hpp).
cablecell_add_tests(compute LABEL compute LIBRARIES cablecell_compute TBB::tbb fcl NLopt::nlopt
  INCLUDES ${PROJECT_SOURCE_DIR}/compute/src)
cablecell_add_tests(analysis LABEL analysis LIBRARIES cablecell_analysis TBB::tbb fcl NLopt::nlopt)
cablecell_add_tests(cli LABEL cli LIBRARIES cablecell_cli)
# The JSON Schemas of the cell file and of config.json against the loader, the reader and the export.
cablecell_add_tests(schema LABEL schema LIBRARIES cablecell_analysis TBB::tbb fcl NLopt::nlopt)
foreach(target schema_cell_schema_test schema_config_schema_test)
  target_include_directories(${target} SYSTEM PRIVATE ${VALIJSON_INCLUDE_DIR})
  # Errors in a schema throw instead of aborting the test program.
  target_compile_definitions(${target} PRIVATE VALIJSON_USE_EXCEPTIONS=1)
endforeach()
# The export test runs `cablecell export`.
if(TARGET cablecell)
  add_dependencies(schema_config_schema_test cablecell)
endif()
if(CABLECELL_GUI)
  cablecell_add_tests(widgets LABEL widgets LIBRARIES cablecell_widgets Qt6::Test
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  # A designer process that autosaves and dies without cleaning up: the autosave test recovers it.
  add_executable(autosave_writer widgets/autosave_writer.cpp)
  target_link_libraries(autosave_writer PRIVATE cablecell_widgets)
  cablecell_warnings(autosave_writer)
  add_dependencies(widgets_autosave_test autosave_writer)
  target_compile_definitions(widgets_autosave_test PRIVATE
    CABLECELL_AUTOSAVE_WRITER="$<TARGET_FILE:autosave_writer>")
  # Render tests need a real GL context: the test command runs them under Xvfb (label render).
  cablecell_add_tests(render LABEL render LIBRARIES cablecell_widgets Qt6::Test
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
elseif(CABLECELL_TSAN)
  # ThreadSanitizer over the designer's job runner: the runner, its panel and the document it
  # reports to, built instrumented against Debian's Qt (which is not): what TSan checks is the
  # runner's own state shared with the worker threads and the results handed back.
  find_package(Qt6 6.4 QUIET COMPONENTS Widgets Concurrent Test)
  if(Qt6_FOUND)
    set(widgets_dir ${PROJECT_SOURCE_DIR}/widgets)
    add_executable(widgets_job_runner_test widgets/job_runner_test.cpp
      ${widgets_dir}/jobs/job_runner.cpp ${widgets_dir}/jobs/job_runner.hpp
      ${widgets_dir}/jobs/jobs_panel.cpp ${widgets_dir}/jobs/jobs_panel.hpp
      ${widgets_dir}/document/cell_document.cpp ${widgets_dir}/document/cell_document.hpp
      ${widgets_dir}/document/properties.cpp
      ${widgets_dir}/commands/change_property_command.cpp ${widgets_dir}/commands/replace_cell_command.cpp)
    set_target_properties(widgets_job_runner_test PROPERTIES AUTOMOC ON)
    target_include_directories(widgets_job_runner_test PRIVATE ${PROJECT_SOURCE_DIR} support)
    target_link_libraries(widgets_job_runner_test PRIVATE cablecell_analysis Qt6::Widgets Qt6::Concurrent
      Qt6::Test GTest::gtest GTest::gtest_main)
    target_compile_definitions(widgets_job_runner_test PRIVATE CABLECELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(widgets_job_runner_test DISCOVERY_MODE PRE_TEST TEST_PREFIX "widgets."
      PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen" DISCOVERY_TIMEOUT 60)
  endif()
endif()

# The desktop entry, the AppStream metainfo and the MIME type, installed into a temporary
# XDG_DATA_HOME: a cell that `cablecell example -o` writes resolves to the cell type.
if(TARGET cablecell)
  add_test(NAME packaging.DesktopFilesAndMimeType
    COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/test-desktop-files.sh
            ${PROJECT_SOURCE_DIR}/packaging/linux/cablecell-mime.xml
            ${PROJECT_SOURCE_DIR}/packaging/linux/cablecell.desktop
            ${PROJECT_SOURCE_DIR}/packaging/linux/cablecell.metainfo.xml $<TARGET_FILE:cablecell>)
  set_tests_properties(packaging.DesktopFilesAndMimeType PROPERTIES LABELS packaging)
endif()

# The packager's options: without tests and benchmarks the build needs neither GoogleTest nor
# Google Benchmark (configures twice, headless, in temporary folders).
add_test(NAME packaging.BuildOptionsForPackagers
  COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/test-build-options.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(packaging.BuildOptionsForPackagers PROPERTIES LABELS packaging)

# Every source file names its licence (packaging/licence-headers.py lists the ones that do not).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND)
  add_test(NAME repository.EverySourceFileNamesItsLicence
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/packaging/licence-headers.py)
  set_tests_properties(repository.EverySourceFileNamesItsLicence PROPERTIES LABELS repository)
endif()
