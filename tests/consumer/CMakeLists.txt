# A C++ user of geoik: finds the installed package and builds against it.
cmake_minimum_required(VERSION 3.16)
project(geoik_consumer LANGUAGES CXX)
find_package(geoik 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE geoik::geoik)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wdouble-promotion -Werror)
