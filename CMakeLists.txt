# selfsim: choosing physical actions by what they make people see and believe.
cmake_minimum_required(VERSION 3.25)
project(selfsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SELFSIM_BUILD_TESTS "Build the tests" ON)
option(SELFSIM_BUILD_BENCH "Build the benchmarks" ON)
option(SELFSIM_BUILD_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(SELFSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SELFSIM_UNIT_TESTS_ONLY "Build only the libraries and unit tests (sanitizer runs)" OFF)
option(SELFSIM_BUILD_VIEWER "Build the page of `selfsim view` (needs node and npm)" ON)

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

if(SELFSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(ompl REQUIRED)  # OMPL 1.5 exports variables, not targets
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(Threads REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)  # robot meshes (STL, COLLADA, OBJ); private to the engine

set(SELFSIM_WARNINGS -Wall -Wextra -Wpedantic)

# selfsim_module(NAME DEPS...): one library per folder, sources found by glob so that adding a
# file needs no edit here. Public headers are installed under include/selfsim/NAME/.
function(selfsim_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS;PRIVATE_INCLUDES" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.hpp)
  add_library(selfsim_${name} SHARED ${sources} ${headers})
  add_library(selfsim::${name} ALIAS selfsim_${name})
  set_target_properties(selfsim_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME selfsim_${name})
  target_include_directories(selfsim_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/selfsim>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(selfsim_${name} PRIVATE ${SELFSIM_WARNINGS})
  if(SELFSIM_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # libFuzzer's coverage in the modules themselves, so the fuzz targets (fuzz/) link them
    # rather than compiling every source a second time; other executables run them unfuzzed.
    target_compile_options(selfsim_${name} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  target_link_libraries(selfsim_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  if(ARG_PRIVATE_INCLUDES)
    target_include_directories(selfsim_${name} SYSTEM PRIVATE ${ARG_PRIVATE_INCLUDES})
  endif()
  foreach(header ${headers})
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${header})
    get_filename_component(folder ${relative} DIRECTORY)
    install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/selfsim/${folder})
  endforeach()
  install(TARGETS selfsim_${name} EXPORT selfsimTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# Layers: each module may use only the ones before it.
selfsim_module(dsl PUBLIC_DEPS nlohmann_json::nlohmann_json)
selfsim_module(engine
  PUBLIC_DEPS selfsim::dsl Eigen3::Eigen
  PRIVATE_DEPS fcl urdfdom::urdfdom_model tinyxml2::tinyxml2 assimp::assimp ${CMAKE_DL_LIBS})
selfsim_module(planners
  PUBLIC_DEPS selfsim::engine
  PRIVATE_DEPS fcl ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system
  PRIVATE_INCLUDES ${OMPL_INCLUDE_DIRS})
selfsim_module(actions PUBLIC_DEPS selfsim::planners)

add_library(selfsim_umbrella INTERFACE)
add_library(selfsim::selfsim ALIAS selfsim_umbrella)
set_target_properties(selfsim_umbrella PROPERTIES EXPORT_NAME selfsim)
target_link_libraries(selfsim_umbrella INTERFACE selfsim_dsl selfsim_engine selfsim_planners selfsim_actions)
install(TARGETS selfsim_umbrella EXPORT selfsimTargets)
install(FILES include/selfsim/selfsim.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/selfsim)

# The command line. The sanitizer build (SELFSIM_UNIT_TESTS_ONLY) runs no test of it, so it
# does not build it: its sources, each with CLI11, are a fifth of that build.
if(NOT SELFSIM_UNIT_TESTS_ONLY)
  file(GLOB cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.cpp)
  add_executable(selfsim ${cli_sources})
  target_link_libraries(selfsim PRIVATE selfsim::selfsim CLI11::CLI11)
  target_compile_options(selfsim PRIVATE ${SELFSIM_WARNINGS})
  target_compile_definitions(selfsim PRIVATE SELFSIM_VERSION="${PROJECT_VERSION}")
  install(TARGETS selfsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  include(cmake/viewer.cmake)  # the page of `selfsim view`, built from viewer/ with npm
endif()
install(DIRECTORY robots examples DESTINATION ${CMAKE_INSTALL_DATADIR}/selfsim)

# The package config, for find_package(selfsim).
include(CMakePackageConfigHelpers)
install(EXPORT selfsimTargets NAMESPACE selfsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/selfsim)
configure_package_config_file(cmake/selfsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/selfsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/selfsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/selfsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/selfsimConfig.cmake ${PROJECT_BINARY_DIR}/selfsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/selfsim)

if(SELFSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SELFSIM_BUILD_BENCH AND NOT SELFSIM_UNIT_TESTS_ONLY)
  add_subdirectory(bench)
endif()
if(SELFSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
