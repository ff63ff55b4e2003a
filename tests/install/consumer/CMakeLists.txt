# A downstream project of an installed sinew (tests/install/downstream_consumer.sh).
cmake_minimum_required(VERSION 3.25)
project(sinew-consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(sinew 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sinew::app)
