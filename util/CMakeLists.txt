# util/: small helpers with no project dependency, shared by algo/ and engine/ (files read and written whole).
file(GLOB QL_UTIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(quadlayout_util STATIC ${QL_UTIL_SOURCES})
target_include_directories(quadlayout_util PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(quadlayout_util PUBLIC cxx_std_17)
