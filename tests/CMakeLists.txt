find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Where the real sample data lives; tests skip (with a message) when it is absent.
if(EXISTS "${STRIA_SHARED_DATA_DIR}")
  message(STATUS "Stria shared sample data: ${STRIA_SHARED_DATA_DIR}")
else()
  message(WARNING "Stria shared sample data not found at ${STRIA_SHARED_DATA_DIR}: real-data tests will skip")
endif()

add_library(stria_test_support STATIC support/test_support.cpp support/child_process.cpp
            support/board_stations.cpp)
target_include_directories(stria_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(stria_test_support PUBLIC stria_core GTest::gtest)
target_compile_definitions(stria_test_support PUBLIC
  STRIA_SHARED_DATA_DIR="${STRIA_SHARED_DATA_DIR}"
  STRIA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  STRIA_BINARY="$<TARGET_FILE:stria>")

# One GoogleTest executable per module folder: tests/<module>/*_test.cpp.
set(STRIA_TEST_MODULES geometry camera robot stripe galvo handeye target scan sim devices io ops app)
foreach(module IN LISTS STRIA_TEST_MODULES)
  file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp")
  if(test_sources)
    add_executable(${module}_tests ${test_sources})
    target_link_libraries(${module}_tests PRIVATE stria_test_support GTest::gtest_main)
    add_dependencies(${module}_tests stria)
    gtest_discover_tests(${module}_tests
      TEST_PREFIX "${module}."
      DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT 900)
  endif()
endforeach()

# Tests through real device protocols on loopback (Aravis against a fake GigE Vision camera,
# the virtual cell out of process). GigE Vision's control port (UDP 3956) takes one camera per
# interface, so these never run in parallel with each other.
file(GLOB cell_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cell/*.cpp")
if(cell_test_sources)
  add_executable(cell_tests ${cell_test_sources})
  target_link_libraries(cell_tests PRIVATE stria_test_support GTest::gtest_main)
  add_dependencies(cell_tests stria)
  gtest_discover_tests(cell_tests
    TEST_PREFIX "cell."
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 900 RESOURCE_LOCK gige_loopback)
endif()

# GUI tests: Qt Test + GoogleTest driving the workbench on the virtual rig. VTK needs a real X
# server (Mesa llvmpipe under Xvfb; the offscreen platform does not render VTK), so ctest runs
# every GUI test, and their discovery, under xvfb-run.
file(GLOB gui_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gui/*_test.cpp")
if(gui_test_sources)
  add_executable(gui_tests ${gui_test_sources} gui/gui_test_main.cpp gui/gui_test_support.cpp)
  set_target_properties(gui_tests PROPERTIES AUTOMOC ON
    CROSSCOMPILING_EMULATOR "xvfb-run;-a;-s;-screen 0 1600x1000x24")
  target_link_libraries(gui_tests PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,stria_gui>"
                        stria_test_support Qt5::Test GTest::gtest)
  vtk_module_autoinit(TARGETS gui_tests MODULES ${VTK_LIBRARIES})
  gtest_discover_tests(gui_tests
    TEST_PREFIX "gui."
    DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900)
endif()

# Google Benchmark programs: measurements, not tests. Built, not run by ctest.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE stria_core benchmark::benchmark benchmark::benchmark_main)
endforeach()

# Labels for a short loop: `ctest -L quick` runs every test not named in tests/slow_tests.txt
# (measured on 2 cores, see that file); `ctest -L slow` the others; CI runs everything. The
# labels are set when ctest reads the tests, after the GoogleTest discovery files above.
set(STRIA_TEST_TARGETS)
foreach(module IN LISTS STRIA_TEST_MODULES ITEMS cell gui)
  if(TARGET ${module}_tests)
    list(APPEND STRIA_TEST_TARGETS ${module}_tests)
  endif()
endforeach()
configure_file(label_tests.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/label_tests.cmake" @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             "${CMAKE_CURRENT_BINARY_DIR}/label_tests.cmake")
