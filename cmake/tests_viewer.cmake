# Tests of engine/ and the viewer: render (headless OSMesa goldens), ui (ImGui logic without a renderer, the
# worker thread), gui (the real window under Xvfb). Included by CMakeLists.txt after the test setup.
if(NOT TARGET quadlayout_engine)
  return()
endif()

# ---- render: golden images and engine behaviour, through OSMesa -------------
file(GLOB QL_TEST_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/render/*.cpp)
add_executable(test_render ${QL_TEST_RENDER_SOURCES})
target_link_libraries(test_render PRIVATE quadlayout_cli GTest::gtest GTest::gtest_main)
target_compile_definitions(test_render PRIVATE
  QL_MESH_DIR="${QUADLAYOUT_MESH_DIR}"
  QL_BINARY="$<TARGET_FILE:quadlayout>"
  QL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  QL_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/render/golden"
  QL_RENDER_OUTPUT_DIR="${CMAKE_BINARY_DIR}/render_test_output")
add_dependencies(test_render quadlayout)
# Under AddressSanitizer, LeakSanitizer's exit-time scan of dynamic TLS crashes ("Tracer caught signal 11") in
# processes that dlopen OSMesa/LLVM (GCC 12's libsanitizer): the render tests scan without TLS, with the
# project's Mesa suppressions (the same file test.sh passes to the other suites).
set(QL_RENDER_TEST_ENV "")
if(QUADLAYOUT_SANITIZE)
  set(QL_RENDER_TEST_ENV ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:use_tls=0")
endif()
gtest_discover_tests(test_render PROPERTIES LABELS render ${QL_RENDER_TEST_ENV} DISCOVERY_TIMEOUT 60)

# ---- ui: the UI models and widgets through hand-driven ImGui frames (no GL) --------------------------------
add_executable(test_ui ${CMAKE_SOURCE_DIR}/tests/ui/test_ui_state.cpp ${CMAKE_SOURCE_DIR}/tests/ui/test_ui_frames.cpp
  ${CMAKE_SOURCE_DIR}/tests/ui/test_ui_picking.cpp)
target_link_libraries(test_ui PRIVATE quadlayout_viewer GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_ui PROPERTIES LABELS ui DISCOVERY_TIMEOUT 60)

# The worker thread on its own (small enough for a ThreadSanitizer build: -DQUADLAYOUT_TSAN=ON).
add_executable(test_worker ${CMAKE_SOURCE_DIR}/tests/ui/test_worker.cpp)
target_link_libraries(test_worker PRIVATE quadlayout_viewer GTest::gtest GTest::gtest_main)
target_compile_definitions(test_worker PRIVATE QL_MESH_DIR="${QUADLAYOUT_MESH_DIR}")
gtest_discover_tests(test_worker PROPERTIES LABELS ui DISCOVERY_TIMEOUT 60)

# ---- gui: the real window under Xvfb (skipped without Xvfb and without a display) --------------------------
add_test(NAME gui_smoke
  COMMAND sh ${CMAKE_SOURCE_DIR}/tests/ui/gui_smoke.sh $<TARGET_FILE:quadlayout> ${CMAKE_BINARY_DIR}/gui_smoke)
set_tests_properties(gui_smoke PROPERTIES LABELS gui TIMEOUT 240 SKIP_RETURN_CODE 77)
