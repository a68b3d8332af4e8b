# A user's own action built against an installed selfsim as a plugin (the repository's tests
# build it too), and a controller that loads it through the API.
cmake_minimum_required(VERSION 3.25)
project(selfsim_custom_action LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(selfsim REQUIRED)
add_library(selfsim_wave MODULE wave.cpp)
target_link_libraries(selfsim_wave PRIVATE selfsim::selfsim)
add_executable(custom_action_example run_wave.cpp)
target_link_libraries(custom_action_example PRIVATE selfsim::selfsim)
