# libFuzzer targets (clang): built when SELFSIM_BUILD_FUZZ is on.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SELFSIM_BUILD_FUZZ needs clang (libFuzzer); no fuzz targets are built")
  return()
endif()

# The dsl sources are compiled into the target itself, so that libFuzzer's coverage
# instrumentation sees the parser (the shared library is built without it).
file(GLOB dsl_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/dsl/*.cpp)
add_executable(fuzz_goal_parser fuzz_goal_parser.cpp ${dsl_sources})
target_include_directories(fuzz_goal_parser PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_goal_parser PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(fuzz_goal_parser PRIVATE -fsanitize=fuzzer ${SELFSIM_WARNINGS})
target_link_options(fuzz_goal_parser PRIVATE -fsanitize=fuzzer)
