# Benchmarks, run on demand (`scripts/bench.sh`): each reports ratios against a baseline measured
# in the same run. Each bench/*.cpp is one executable.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE selfsim::selfsim fcl ${OMPL_LIBRARIES})
  target_include_directories(${name} SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE SELFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
