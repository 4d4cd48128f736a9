# SPDX-License-Identifier: GPL-3.0-or-later
# Links Ceres' own dependencies (glog, gflags, SuiteSparse, LAPACK/ATLAS, gfortran) from their
# static archives. Mapping and relocating those ~20 shared libraries was 1.1 ms of every
# tensorcal-cli start (a fifth of a 360-sample calibrate); static libstdc++ on the CLI saves
# another 0.4 ms. Falls back to Ceres' own link interface when an archive is missing or the
# static set does not link (probe below), so other Debian set-ups still build.
option(TENSORCAL_STATIC_CERES_DEPS "Link Ceres' dependencies statically when possible" ON)
set(TENSORCAL_STATIC_CERES_PROBE ${CMAKE_CURRENT_LIST_DIR}/static_ceres_probe/probe.cpp)

function(tensorcal_static_ceres_deps)
  if(NOT TENSORCAL_STATIC_CERES_DEPS OR TENSORCAL_SANITIZE OR TENSORCAL_FUZZ
     OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    return()
  endif()
  set(archives)
  foreach(name glog gflags spqr cholmod amd camd ccolamd colamd suitesparseconfig cxsparse
               lapack f77blas blas atlas)
    find_library(TENSORCAL_STATIC_${name} NAMES lib${name}.a)
    if(NOT TENSORCAL_STATIC_${name})
      message(STATUS "static Ceres dependencies: lib${name}.a not found, linking shared")
      return()
    endif()
    list(APPEND archives ${TENSORCAL_STATIC_${name}})
  endforeach()
  foreach(name gfortran quadmath gomp)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${name}.a
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${path}" OR NOT EXISTS "${path}")
      message(STATUS "static Ceres dependencies: lib${name}.a not found, linking shared")
      return()
    endif()
    list(APPEND archives ${path})
  endforeach()
  # libunwind's archive is not position independent and metis ships none: both stay shared.
  find_library(TENSORCAL_UNWIND NAMES libunwind.so.8 unwind)
  find_library(TENSORCAL_METIS NAMES metis libmetis.so.5)
  if(NOT TENSORCAL_UNWIND OR NOT TENSORCAL_METIS)
    message(STATUS "static Ceres dependencies: libunwind or libmetis not found, linking shared")
    return()
  endif()
  get_target_property(ceres_location Ceres::ceres LOCATION)
  set(libs Threads::Threads -Wl,--start-group ${archives} -Wl,--end-group ${TENSORCAL_UNWIND}
           ${TENSORCAL_METIS} ${CMAKE_DL_LIBS} rt)
  try_compile(linked ${CMAKE_BINARY_DIR}/static_ceres_probe
              SOURCES ${TENSORCAL_STATIC_CERES_PROBE}
              CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=/usr/include/eigen3"
              LINK_LIBRARIES ${ceres_location} ${libs}
              CXX_STANDARD 20
              OUTPUT_VARIABLE probe_log)
  if(NOT linked)
    message(STATUS "static Ceres dependencies: probe did not link, linking shared")
    return()
  endif()
  get_target_property(glog_defs glog::glog INTERFACE_COMPILE_DEFINITIONS)
  if(glog_defs)
    set_property(TARGET Ceres::ceres APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS ${glog_defs})
  endif()
  set_property(TARGET Ceres::ceres PROPERTY INTERFACE_LINK_LIBRARIES ${libs} Eigen3::Eigen)
  set(TENSORCAL_STATIC_CERES_ACTIVE ON PARENT_SCOPE)
  message(STATUS "static Ceres dependencies: on")
endfunction()
