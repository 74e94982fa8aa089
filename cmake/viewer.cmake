# engine/: the OpenGL renderer (GL through a loaded function table), cameras, offscreen contexts, screenshots,
# with the shaders of shaders/ embedded at build time. Included by CMakeLists.txt when QUADLAYOUT_BUILD_VIEWER.
find_package(PkgConfig REQUIRED)
pkg_check_modules(QL_IMGUI QUIET IMPORTED_TARGET imgui)
pkg_check_modules(QL_GLFW QUIET IMPORTED_TARGET glfw3)
pkg_check_modules(QL_STB QUIET IMPORTED_TARGET stb)
find_path(QL_GLM_INCLUDE_DIR glm/glm.hpp)
find_path(QL_GLCOREARB_INCLUDE_DIR GL/glcorearb.h)

if(NOT QL_IMGUI_FOUND OR NOT QL_GLFW_FOUND OR NOT QL_STB_FOUND OR NOT QL_GLM_INCLUDE_DIR OR NOT QL_GLCOREARB_INCLUDE_DIR)
  message(WARNING "viewer disabled: needs imgui, glfw3, stb (pkg-config), glm and GL/glcorearb.h")
  return()
endif()

# Shaders as string literals: regenerated whenever a shader or the script changes.
file(GLOB QL_SHADER_FILES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.geom
  ${CMAKE_SOURCE_DIR}/shaders/*.frag ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
set(QL_SHADER_CPP ${CMAKE_BINARY_DIR}/generated/shader_sources.cpp)
add_custom_command(
  OUTPUT ${QL_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders -DOUT=${QL_SHADER_CPP}
          -P ${CMAKE_SOURCE_DIR}/engine/embed_shaders.cmake
  DEPENDS ${QL_SHADER_FILES} ${CMAKE_SOURCE_DIR}/engine/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

file(GLOB QL_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/engine/*.cpp)
add_library(quadlayout_engine STATIC ${QL_ENGINE_SOURCES} ${QL_SHADER_CPP})
target_include_directories(quadlayout_engine PUBLIC ${CMAKE_SOURCE_DIR} ${QL_GLM_INCLUDE_DIR} ${QL_GLCOREARB_INCLUDE_DIR})
# GLFW and ImGui are used by engine/glfw_window.* and by the app's viewer files; GL itself is never linked:
# every GL call goes through a table loaded from the active context (glfw or dlopen'ed OSMesa).
target_link_libraries(quadlayout_engine PUBLIC quadlayout_util PkgConfig::QL_IMGUI PkgConfig::QL_GLFW PkgConfig::QL_STB
  ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_features(quadlayout_engine PUBLIC cxx_std_17)
target_compile_definitions(quadlayout_engine PUBLIC GLFW_INCLUDE_NONE QL_HAVE_VIEWER=1)

# app/scene: what each stage of the method draws (meshes, polylines, colours, captions) and headless rendering;
# app/viewer: the ImGui viewer, its state, files and worker thread. Both are libraries so that the executable and
# the tests link the same objects.
file(GLOB QL_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/scene/*.cpp)
add_library(quadlayout_scene STATIC ${QL_SCENE_SOURCES})
target_link_libraries(quadlayout_scene PUBLIC quadlayout_algo quadlayout_engine)
file(GLOB QL_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/viewer/*.cpp)
add_library(quadlayout_viewer STATIC ${QL_VIEWER_SOURCES})
target_link_libraries(quadlayout_viewer PUBLIC quadlayout_scene)
