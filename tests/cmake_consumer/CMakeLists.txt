# A project outside nashgrid that finds the installed package and links the solvers alone.
# Used by tests/cmake_consumer/check_install.sh.
cmake_minimum_required(VERSION 3.25)
project(nashgrid_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(nashgrid REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE nashgrid::equilibrium)
# docs/equilibrium.md's example, built against the installed package as a user would.
add_executable(solve_four_ways ${NASHGRID_EXAMPLE})
target_link_libraries(solve_four_ways PRIVATE nashgrid::equilibrium)
# One file that includes every installed header: each must find what it includes among the
# installed ones (check_install.sh writes the file).
add_library(all_headers OBJECT ${NASHGRID_ALL_HEADERS})
target_link_libraries(all_headers PRIVATE nashgrid::nashgrid)
