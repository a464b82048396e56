# A project outside the tree that uses an installed tptdg through find_package. It sets no C++
# standard of its own: the tptdg:: targets require C++20 of their users.
cmake_minimum_required(VERSION 3.25)
project(tptdg_downstream LANGUAGES CXX)
find_package(tptdg 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE tptdg::figures)
