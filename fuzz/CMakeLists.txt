# libFuzzer targets (clang): built when SELFSIM_BUILD_FUZZ is on. scripts/fuzz.sh runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SELFSIM_BUILD_FUZZ needs clang (libFuzzer); no fuzz targets are built")
  return()
endif()

# The modules are built with libFuzzer's coverage instrumentation when SELFSIM_BUILD_FUZZ is on
# (-fsanitize=fuzzer-no-link, in the top-level CMakeLists.txt), so the fuzzer sees inside the
# parsers and loaders of the shared libraries the targets link.

# fuzz_NAME from fuzz_NAME.cpp, linked with the instrumented modules it uses.
function(selfsim_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${SELFSIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE SELFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

selfsim_fuzz_target(fuzz_goal_parser selfsim::dsl)
selfsim_fuzz_target(fuzz_event_script selfsim::engine)
selfsim_fuzz_target(fuzz_scene selfsim::engine)
selfsim_fuzz_target(fuzz_tree selfsim::engine)
selfsim_fuzz_target(fuzz_urdf selfsim::engine)
selfsim_fuzz_target(fuzz_mesh selfsim::engine)
