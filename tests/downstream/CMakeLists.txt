# A project outside the tree that uses an installed tptdg through find_package.
cmake_minimum_required(VERSION 3.25)
project(tptdg_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tptdg 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE tptdg::solver tptdg::render)
