# A project of one's own against an installed gaitgen (tests/install/check_install.sh builds it):
# find_package(gaitgen) and the runtime target, nothing of the source or build tree.
cmake_minimum_required(VERSION 3.18)
project(gaitgen_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(gaitgen REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gaitgen::runtime)
