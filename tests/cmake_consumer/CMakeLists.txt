# A project outside nashgrid that finds the installed package and links the solvers alone.
# Used by tests/cmake_consumer/check_install.sh.
cmake_minimum_required(VERSION 3.25)
project(nashgrid_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(nashgrid REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE nashgrid::equilibrium)
