cmake_minimum_required(VERSION 3.18)
project(quadlayout VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADLAYOUT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(QUADLAYOUT_TSAN "Build with the thread sanitizer" OFF)
option(QUADLAYOUT_BUILD_TESTS "Build the tests" ON)
option(QUADLAYOUT_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(QUADLAYOUT_BUILD_VIEWER "Build engine/ and the viewer parts of the app" ON)

add_compile_options(-Wall -Wextra)
# QUADLAYOUT_SANITIZED tells tests that time their code that it runs several times slower.
if(QUADLAYOUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(QUADLAYOUT_SANITIZED)
endif()
if(QUADLAYOUT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  add_compile_definitions(QUADLAYOUT_SANITIZED)
endif()

find_package(OpenMesh REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLPK_PC QUIET glpk)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(LEMON_INCLUDE_DIR lemon/matching.h REQUIRED)
find_library(LEMON_LIBRARY NAMES lemon REQUIRED)
find_package(Threads REQUIRED)

# Folder of the shared test meshes (read by tests and benchmarks, never copied).
set(QUADLAYOUT_MESH_DIR "${CMAKE_SOURCE_DIR}/../shared/meshes" CACHE PATH "Folder of the real test meshes")

# ---- util and algo: the library (no OpenGL, no ImGui) -----------------------
add_subdirectory(util)
add_subdirectory(algo)

if(QUADLAYOUT_BUILD_VIEWER)
  include(cmake/viewer.cmake OPTIONAL)
endif()

# ---- app: the quadlayout executable ----------------------------------------
# app/cli is the command line (a library, so that the tests link its option parsing, and main.cpp);
# app/scene (what a stage draws) and app/viewer (the ImGui viewer) are libraries of their own
# (cmake/viewer.cmake).
file(GLOB QL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/cli/*.cpp)
list(REMOVE_ITEM QL_CLI_SOURCES ${CMAKE_SOURCE_DIR}/app/cli/main.cpp)
if(TARGET quadlayout_viewer)
  add_library(quadlayout_cli STATIC ${QL_CLI_SOURCES})
  target_link_libraries(quadlayout_cli PUBLIC quadlayout_viewer quadlayout_algo)
else()
  list(REMOVE_ITEM QL_CLI_SOURCES ${CMAKE_SOURCE_DIR}/app/cli/render_command.cpp
    ${CMAKE_SOURCE_DIR}/app/cli/render_options.cpp)
  add_library(quadlayout_cli STATIC ${QL_CLI_SOURCES} ${CMAKE_SOURCE_DIR}/app/no_viewer/no_viewer.cpp)
  target_link_libraries(quadlayout_cli PUBLIC quadlayout_algo)
endif()
add_executable(quadlayout ${CMAKE_SOURCE_DIR}/app/cli/main.cpp)
target_link_libraries(quadlayout PRIVATE quadlayout_cli)

# ---- tests -----------------------------------------------------------------
if(QUADLAYOUT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB QL_TEST_ALGO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/algo/*.cpp)
  list(REMOVE_ITEM QL_TEST_ALGO_SOURCES ${CMAKE_SOURCE_DIR}/tests/algo/test_mesh_fuzz.cpp)
  add_executable(test_algo ${QL_TEST_ALGO_SOURCES})
  target_link_libraries(test_algo PRIVATE quadlayout_algo GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_algo PRIVATE
    QL_MESH_DIR="${QUADLAYOUT_MESH_DIR}"
    QL_BINARY="$<TARGET_FILE:quadlayout>"
    QL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(test_algo quadlayout)
  gtest_discover_tests(test_algo PROPERTIES LABELS algo DISCOVERY_TIMEOUT 60)
  # The one-way dependencies of the parts (tests/layering/check_layering.sh), and that a back edge is caught.
  add_test(NAME layering COMMAND sh ${CMAKE_SOURCE_DIR}/tests/layering/check_layering.sh ${CMAKE_SOURCE_DIR})
  add_test(NAME layering_self_test COMMAND sh ${CMAKE_SOURCE_DIR}/tests/layering/check_layering.sh --self-test)
  set_tests_properties(layering layering_self_test PROPERTIES LABELS algo)
  # The fuzz test of mesh input on its own (ctest -L fuzz): seeded mutated files through the loader and the binary.
  add_executable(test_fuzz ${CMAKE_SOURCE_DIR}/tests/algo/test_mesh_fuzz.cpp)
  target_link_libraries(test_fuzz PRIVATE quadlayout_algo GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_fuzz PRIVATE QL_BINARY="$<TARGET_FILE:quadlayout>")
  add_dependencies(test_fuzz quadlayout)
  gtest_discover_tests(test_fuzz PROPERTIES LABELS fuzz TIMEOUT 300 DISCOVERY_TIMEOUT 60)
  # The ThreadSanitizer build's own test (ctest -L tsan): the solver and the zig-zag search on several threads,
  # small meshes, from the algo libraries up to the pipeline only, so that test.sh builds little under TSan
  # (QL_BUILD_TARGETS=test_tsan).
  if(QUADLAYOUT_TSAN)
    add_executable(test_tsan ${CMAKE_SOURCE_DIR}/tests/algo/test_parallel_bnb.cpp
                             ${CMAKE_SOURCE_DIR}/tests/algo/test_warm_start.cpp
                             ${CMAKE_SOURCE_DIR}/tests/algo/test_work_team.cpp
                             ${CMAKE_SOURCE_DIR}/tests/algo/test_zigzag_threads.cpp
                             ${CMAKE_SOURCE_DIR}/tests/algo/test_overlap_threads.cpp)
    target_link_libraries(test_tsan PRIVATE quadlayout_pipeline GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_tsan PRIVATE QL_MESH_DIR="${QUADLAYOUT_MESH_DIR}")
    gtest_discover_tests(test_tsan PROPERTIES LABELS tsan DISCOVERY_TIMEOUT 60)
  endif()
  include(cmake/tests_viewer.cmake OPTIONAL)
endif()

# ---- benchmarks ------------------------------------------------------------
if(QUADLAYOUT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB QL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${QL_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE quadlayout_algo benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE QL_MESH_DIR="${QUADLAYOUT_MESH_DIR}")
  endforeach()
endif()
