cmake_minimum_required(VERSION 3.25)
project(serl VERSION 0.1.0 LANGUAGES CXX)

# Release by default: training speed is part of correctness for this project.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries go into the Python module too, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SERL_NATIVE "Compile for the host's vector instructions (-march=native)" ON)
option(SERL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SERL_BUILD_BENCH "Build the timing programs in bench/" ON)
option(SERL_SANITIZE "Build serl with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SERL_FUZZ "Link the fuzz harnesses with libFuzzer (clang; implies SERL_SANITIZE)" OFF)
# Off where the whole tree is instrumented already (SERL_SANITIZE, SERL_FUZZ).
include(CMakeDependentOption)
cmake_dependent_option(SERL_SANITIZED_LOADERS
  "Also build the text loaders with ASan and UBSan, and run their fuzz harnesses on them" ON
  "SERL_BUILD_TESTS;NOT SERL_SANITIZE;NOT SERL_FUZZ" OFF)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SerlDependencies)
include(SerlTargets)

add_subdirectory(kinematics)
add_subdirectory(agents)
add_subdirectory(control)
add_subdirectory(dynamics)
add_subdirectory(curriculum)
add_subdirectory(apps)
include(SerlInstall)
if(SERL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SERL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
