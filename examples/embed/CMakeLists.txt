# An embedding controller outside selfsim: loads a scene, feeds events and world snapshots, and
# asks what each person believes, through the installed package (find_package(selfsim)).
cmake_minimum_required(VERSION 3.25)
project(selfsim_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(selfsim REQUIRED)
add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE selfsim::selfsim)
