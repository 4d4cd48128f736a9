# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal_core: the headless library. Eigen and Ceres only; never Qt.
# One folder per concern under src/ (model, io, calibration, positioning, acquisition, simulation).
file(GLOB_RECURSE TENSORCAL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tensorcal_core STATIC ${TENSORCAL_CORE_SOURCES})
target_include_directories(tensorcal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tensorcal_core PUBLIC Eigen3::Eigen PRIVATE Ceres::ceres nlohmann_json::nlohmann_json Threads::Threads)
# Boost.Math (headers only): the chi-square quantiles of the outlier test.
find_package(Boost 1.71 REQUIRED)
target_link_libraries(tensorcal_core PRIVATE Boost::headers)
target_compile_definitions(tensorcal_core PRIVATE TENSORCAL_VERSION="${PROJECT_VERSION}")
set_target_properties(tensorcal_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_link_libraries(tensorcal_core PRIVATE PkgConfig::NETTLE)  # SHA-256 for provenance
tensorcal_target_defaults(tensorcal_core)
# The instrument register (core/src/register): the SQLite C library.
find_package(SQLite3 REQUIRED)
target_link_libraries(tensorcal_core PRIVATE SQLite::SQLite3)
