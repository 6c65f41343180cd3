# A project outside serl that uses its installed package, as code on a robot would.
cmake_minimum_required(VERSION 3.25)
project(serl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(serl REQUIRED)
add_executable(robot_app robot_app.cc)
target_link_libraries(robot_app PRIVATE serl::controller_io)
