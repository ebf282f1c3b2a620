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

# Warnings for our own code only (third-party headers come in as SYSTEM).
add_library(momask_warnings INTERFACE)
target_compile_options(momask_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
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
