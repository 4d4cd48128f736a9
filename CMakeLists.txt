# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.22)
project(TensorCal VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Calibration of cross-shaped magnetic gradient tensor arrays")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Build-tree programs get their build RPATH exactly: the built-in chrpath pads it with empty
# entries (room for the install RPATH), which the loader reads as the current directory.
# Installing then relinks (the preinstall target; cpack runs it, `cmake --install` needs it
# built first). tests/scripts/test_runpath.sh checks.
set(CMAKE_NO_BUILTIN_CHRPATH ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/packaging/cmake)

option(TENSORCAL_BUILD_UI "Build the Qt GUI and its tests" ON)
option(TENSORCAL_BUILD_TESTS "Build tests and benchmarks" ON)
option(TENSORCAL_WERROR "Treat warnings as errors" OFF)
option(TENSORCAL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TENSORCAL_FUZZ "Build libFuzzer targets (clang only)" OFF)

include(TensorCalWarnings)
include(TensorCalStaticCeres)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
tensorcal_static_ceres_deps()

add_subdirectory(core)
if(TENSORCAL_BUILD_UI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets SerialPort Svg PrintSupport Concurrent Test LinguistTools)
  find_package(Qwt 6.2 REQUIRED)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  add_subdirectory(resources)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(TENSORCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(packaging/CMakeLists.txt OPTIONAL)
