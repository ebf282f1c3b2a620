cmake_minimum_required(VERSION 3.25)
project(MoMaskStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # see BUILD-NOTES: the sentencepiece module needs -fPIC executables
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(MOMASK_BUILD_APP "Build the desktop app (GLFW, ImGui, OpenGL)" ON)
option(MOMASK_BUILD_TESTS "Build the GoogleTest suites" ON)
# The libFuzzer harnesses of tests/fuzz over the torch-free readers, with ASan + UBSan, instead of
# the product (clang only; scripts/fuzz.sh configures build-fuzz/ with it and runs them).
option(MOMASK_FUZZ "Build only momask_engine and the fuzz harnesses (clang, libFuzzer, ASan, UBSan)" OFF)

# Warnings for our own code only (third-party headers come in as SYSTEM).
add_library(momask_warnings INTERFACE)
target_compile_options(momask_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(MOMASK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOMASK_FUZZ needs clang (CXX=clang++-14): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(engine)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(Torch REQUIRED)   # imported targets are directory-scoped: found here for every room

add_subdirectory(engine)
if(MOMASK_BUILD_APP)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(MOMASK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
