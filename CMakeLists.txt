# Periskin: a simulated iCub learns its peripersonal space through whole-body skin.
#
# Every dependency is a Debian 12 package (see README, "Dependencies"); nothing is vendored.
cmake_minimum_required(VERSION 3.25)
project(periskin VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PERISKIN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PERISKIN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PERISKIN_WERROR "Treat compiler warnings as errors" OFF)

# Warnings are on everywhere and kept clean.
add_library(periskin_warnings INTERFACE)
target_compile_options(periskin_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wcast-align
                                                   -Woverloaded-virtual)
# GCC 12's -Wrestrict misfires on std::string concatenation at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(periskin_warnings INTERFACE -Wno-restrict)
endif()
if(PERISKIN_WERROR)
  target_compile_options(periskin_warnings INTERFACE -Werror)
endif()

# ---- dependencies (Debian packages) -------------------------------------------------------------
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)   # static lib with GLFW+OpenGL3 backends; adds -lstb
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)        # stb_image_write / stb_truetype
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # double precision, like the engine
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d features2d video videoio)

# Where run-time data (shaders/, assets/, scenes/) is found when running from the build tree.
set(PERISKIN_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(engine)
add_subdirectory(app)

if(PERISKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY shaders assets scenes DESTINATION share/periskin)
