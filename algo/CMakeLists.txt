# algo/: the library, one static library per part. Each part links only the parts below it:
#   core <- mesh <- candidates <- arrangement <- solve <- pipeline <- output
# (core: errors, exact rationals and decimals, the thread team; util/ below them all). tests/check_layering.py checks that no
# source includes a higher part. quadlayout_algo is every part together.
function(ql_algo_part name)
  cmake_parse_arguments(P "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(quadlayout_${name} STATIC ${sources})
  target_include_directories(quadlayout_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_features(quadlayout_${name} PUBLIC cxx_std_17)
  target_link_libraries(quadlayout_${name} PUBLIC ${P_DEPENDS})
endfunction()

ql_algo_part(core DEPENDS quadlayout_util Threads::Threads)
ql_algo_part(mesh DEPENDS quadlayout_core OpenMeshCore Eigen3::Eigen)
target_compile_definitions(quadlayout_mesh PUBLIC _USE_MATH_DEFINES)
ql_algo_part(candidates DEPENDS quadlayout_mesh)
ql_algo_part(arrangement DEPENDS quadlayout_candidates)
ql_algo_part(solve DEPENDS quadlayout_arrangement ${LEMON_LIBRARY} ${GLPK_LIBRARY} Threads::Threads)
target_include_directories(quadlayout_solve PUBLIC ${GLPK_INCLUDE_DIR} ${LEMON_INCLUDE_DIR})
ql_algo_part(pipeline DEPENDS quadlayout_solve)
ql_algo_part(output DEPENDS quadlayout_pipeline)

add_library(quadlayout_algo INTERFACE)
target_link_libraries(quadlayout_algo INTERFACE quadlayout_output)
