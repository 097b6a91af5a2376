cmake_minimum_required(VERSION 3.25)
project(OrigamicStudio VERSION 0.1.0
        DESCRIPTION "Origamic-architecture pop-up cards from 3D models"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ORIGAMIC_BUILD_TESTS "Build the unit tests" ON)
option(ORIGAMIC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ORIGAMIC_WERROR "Treat warnings as errors" OFF)
option(ORIGAMIC_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(ORIGAMIC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; the fuzz preset)" OFF)
set(ORIGAMIC_TEST_MESH_DIR "${CMAKE_BINARY_DIR}/test-meshes" CACHE PATH
    "Folder holding the unpacked libcgal-demo meshes (cow.off, elephant.off, ...)")

# One place for warning and sanitizer flags, applied to every project target.
add_library(origamic_options INTERFACE)
target_compile_options(origamic_options INTERFACE -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 in C++20 reports overlapping memcpy in std::string's operator+ (a known false
  # positive of its -Wrestrict on "(" + s): with -Werror it would stop the build, not find a bug.
  target_compile_options(origamic_options INTERFACE -Wno-restrict)
endif()
if(ORIGAMIC_WERROR)
  target_compile_options(origamic_options INTERFACE -Werror)
endif()
if(ORIGAMIC_SANITIZE)
  target_compile_options(origamic_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(origamic_options INTERFACE -fsanitize=address,undefined)
endif()
if(ORIGAMIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ORIGAMIC_FUZZ needs clang (the fuzz preset uses clang++-15 from Debian's clang-15)")
  endif()
  # Every library is instrumented for coverage and checked; only the fuzz executables link libFuzzer's main.
  # A sanitizer report must stop the run, so the fuzzer keeps the input that caused it.
  target_compile_options(origamic_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(origamic_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
endif()

set(ORIGAMIC_SAMPLE_MODEL "${CMAKE_SOURCE_DIR}/resources/models/bunny.obj")

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(packaging)

if(ORIGAMIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
