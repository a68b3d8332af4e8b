# libFuzzer targets (clang): built when SELFSIM_BUILD_FUZZ is on. scripts/fuzz.sh runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SELFSIM_BUILD_FUZZ needs clang (libFuzzer); no fuzz targets are built")
  return()
endif()

# The module sources are compiled again here, with libFuzzer's coverage instrumentation, so
# that the fuzzer sees inside the parsers and loaders (the shared libraries are built without
# it). Object libraries: each source is compiled once for all the targets.
file(GLOB dsl_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/dsl/*.cpp)
file(GLOB_RECURSE engine_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/*.cpp)
add_library(fuzz_dsl OBJECT ${dsl_sources})
target_include_directories(fuzz_dsl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_dsl PUBLIC nlohmann_json::nlohmann_json)
add_library(fuzz_engine OBJECT ${engine_sources})
target_link_libraries(fuzz_engine PUBLIC fuzz_dsl Eigen3::Eigen fcl urdfdom::urdfdom_model
  tinyxml2::tinyxml2 assimp::assimp)
foreach(library fuzz_dsl fuzz_engine)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${SELFSIM_WARNINGS})
endforeach()

# fuzz_NAME from fuzz_NAME.cpp, linked with the instrumented modules it uses.
function(selfsim_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${SELFSIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE SELFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

selfsim_fuzz_target(fuzz_goal_parser fuzz_dsl)
selfsim_fuzz_target(fuzz_event_script fuzz_engine fuzz_dsl)
selfsim_fuzz_target(fuzz_scene fuzz_engine fuzz_dsl)
selfsim_fuzz_target(fuzz_tree fuzz_engine fuzz_dsl)
selfsim_fuzz_target(fuzz_urdf fuzz_engine fuzz_dsl)
