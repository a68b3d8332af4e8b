# Unit tests: one Catch2 executable per module, each test case registered with ctest.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(selfsim_catch_main OBJECT catch_main.cpp)
target_link_libraries(selfsim_catch_main PUBLIC Catch2::Catch2)

foreach(module dsl engine planners actions)
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(test_sources)
    add_executable(selfsim_${module}_tests ${test_sources} $<TARGET_OBJECTS:selfsim_catch_main>)
    target_link_libraries(selfsim_${module}_tests PRIVATE selfsim::${module} Catch2::Catch2)
    target_compile_definitions(selfsim_${module}_tests PRIVATE
      SELFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    catch_discover_tests(selfsim_${module}_tests
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      TEST_PREFIX "${module}: "
      PROPERTIES LABELS unit)
  endif()
endforeach()

# The user's own action of examples/custom_action: a plugin built against the library, loaded
# through the API by the example's controller and run in a tree.
add_library(selfsim_wave MODULE ${PROJECT_SOURCE_DIR}/examples/custom_action/wave.cpp)
target_link_libraries(selfsim_wave PRIVATE selfsim::actions)
add_executable(custom_action_example ${PROJECT_SOURCE_DIR}/examples/custom_action/run_wave.cpp)
target_link_libraries(custom_action_example PRIVATE selfsim::actions)
add_test(NAME "example: custom_action" COMMAND custom_action_example $<TARGET_FILE:selfsim_wave>
  ${PROJECT_SOURCE_DIR}/examples/competitive_game/scene.json
  ${PROJECT_SOURCE_DIR}/examples/custom_action/wave.json)
set_tests_properties("example: custom_action" PROPERTIES LABELS unit)

# The command line, end to end: golden files and exit statuses (not run in the sanitizer build).
if(NOT SELFSIM_UNIT_TESTS_ONLY)
  # Plugins the loader must refuse (tests/plugins/bad_plugin.cpp, one per BAD_PLUGIN value).
  set(bad_plugins "")
  foreach(kind no_entry wrong_abi throws taken_name)
    list(LENGTH bad_plugins index)
    math(EXPR value "${index} + 1")
    add_library(selfsim_bad_plugin_${kind} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/plugins/bad_plugin.cpp)
    target_compile_definitions(selfsim_bad_plugin_${kind} PRIVATE BAD_PLUGIN=${value})
    target_link_libraries(selfsim_bad_plugin_${kind} PRIVATE selfsim::actions)
    list(APPEND bad_plugins $<TARGET_FILE:selfsim_bad_plugin_${kind}>)
  endforeach()

  file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
  foreach(script ${cli_tests})
    get_filename_component(test_name ${script} NAME_WE)
    add_test(NAME "cli: ${test_name}" COMMAND bash ${script} $<TARGET_FILE:selfsim> ${PROJECT_SOURCE_DIR}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties("cli: ${test_name}" PROPERTIES LABELS cli)
  endforeach()
  # --plugin on simulate and plan: the example's plugin loaded, the bad ones refused.
  add_test(NAME "cli: plugins" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugins/plugins.sh
    $<TARGET_FILE:selfsim> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:selfsim_wave> ${bad_plugins}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("cli: plugins" PROPERTIES LABELS cli)
  # The custom_action example's tree for seeds 1 to 100 (issue 10).
  add_test(NAME "cli: custom_action_every_seed"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugins/custom_action_every_seed.sh
    $<TARGET_FILE:selfsim> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:selfsim_wave>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("cli: custom_action_every_seed" PROPERTIES LABELS cli)
endif()

# The one-way rules of README.md's layout tables (modules and engine rooms).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "layout: includes follow README.md, files under 500 lines" COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties("layout: includes follow README.md, files under 500 lines" PROPERTIES LABELS unit)

# The viewer's page in headless Chromium (tests/viewer/, label browser). Without node, the npm
# packages or Chromium it fails: a CI that cannot run it must not pass.
if(NOT SELFSIM_UNIT_TESTS_ONLY)
  if(SELFSIM_VIEWER_BUILT)
    add_test(NAME "browser: view of the decoy plan" COMMAND ${SELFSIM_NODE}
      ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.mjs $<TARGET_FILE:selfsim> ${PROJECT_SOURCE_DIR}
      ${SELFSIM_VIEWER_NODE_MODULES} ${PROJECT_BINARY_DIR}/viewer/test)
  else()
    add_test(NAME "browser: view of the decoy plan" COMMAND sh -c
      "echo 'FAIL: selfsim was built without the viewer (SELFSIM_BUILD_VIEWER off, or no node and npm; docs/viewer.md)'; exit 1")
  endif()
  set_tests_properties("browser: view of the decoy plan" PROPERTIES LABELS browser TIMEOUT 120)
endif()
