# The page `selfsim view` writes (docs/viewer.md): viewer/src bundled with three.js by esbuild,
# from the npm packages of viewer/package-lock.json (`npm ci` in the build folder), and compiled
# into the selfsim binary as two strings. Without node and npm the binary says it has no viewer.
set(viewer_out ${PROJECT_BINARY_DIR}/viewer)
find_program(SELFSIM_NODE node)
find_program(SELFSIM_NPM npm)
set(SELFSIM_VIEWER_NODE_MODULES ${viewer_out}/npm/node_modules)
if(SELFSIM_BUILD_VIEWER AND NOT SELFSIM_UNIT_TESTS_ONLY AND SELFSIM_NODE AND SELFSIM_NPM)
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/src/*)
  # npm ci in the build folder: the source tree gets no node_modules.
  add_custom_command(
    OUTPUT ${viewer_out}/npm/installed.stamp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${viewer_out}/npm
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/viewer/package.json
            ${PROJECT_SOURCE_DIR}/viewer/package-lock.json ${viewer_out}/npm/
    COMMAND ${SELFSIM_NPM} ci --prefix ${viewer_out}/npm --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${viewer_out}/npm/installed.stamp
    DEPENDS ${PROJECT_SOURCE_DIR}/viewer/package.json ${PROJECT_SOURCE_DIR}/viewer/package-lock.json
    COMMENT "viewer: npm ci (three.js, esbuild, playwright-core)"
    VERBATIM)
  add_custom_command(
    OUTPUT ${viewer_out}/viewer_page.cpp ${viewer_out}/viewer.js ${viewer_out}/page.html
    COMMAND ${SELFSIM_NODE} ${PROJECT_SOURCE_DIR}/viewer/build.mjs ${SELFSIM_VIEWER_NODE_MODULES}
            ${viewer_out}
    DEPENDS ${viewer_out}/npm/installed.stamp ${PROJECT_SOURCE_DIR}/viewer/build.mjs ${viewer_sources}
    COMMENT "viewer: bundling viewer/src with esbuild"
    VERBATIM)
  target_sources(selfsim PRIVATE ${viewer_out}/viewer_page.cpp)
  # GCC and clang take literals of any length; clang's -Wpedantic would still say so.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set_source_files_properties(${viewer_out}/viewer_page.cpp PROPERTIES COMPILE_OPTIONS
      -Wno-overlength-strings)
  endif()
  set(SELFSIM_VIEWER_BUILT ON)
else()
  if(SELFSIM_BUILD_VIEWER AND NOT SELFSIM_UNIT_TESTS_ONLY)
    message(WARNING "node or npm not found: `selfsim view` is built without its page (docs/viewer.md)")
  endif()
  target_sources(selfsim PRIVATE ${PROJECT_SOURCE_DIR}/cmake/viewer_page_absent.cpp)
  set(SELFSIM_VIEWER_BUILT OFF)
endif()
