# A project outside selfsim that uses the installed package: proves find_package(selfsim) works.
cmake_minimum_required(VERSION 3.25)
project(selfsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(selfsim REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE selfsim::selfsim)
