# SPDX-License-Identifier: GPL-3.0-or-later
# Every tests/core/**/test_*.cpp is one GoogleTest executable, every tests/ui/**/test_*.cpp one
# QtTest. The folders mirror core/src and ui.
find_package(GTest REQUIRED)
include(GoogleTest)

set(TENSORCAL_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(TENSORCAL_SHARED_DATA ${CMAKE_SOURCE_DIR}/../shared/data)

function(tensorcal_core_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE tensorcal_core GTest::gtest_main Ceres::ceres
                                        nlohmann_json::nlohmann_json Threads::Threads)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/core/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE TENSORCAL_TEST_DATA="${TENSORCAL_TEST_DATA}"
                                             TENSORCAL_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  tensorcal_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
endfunction()

function(tensorcal_ui_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE tensorcal_ui Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # ui/pty_fixture.h
  target_compile_definitions(${name} PRIVATE TENSORCAL_TEST_DATA="${TENSORCAL_TEST_DATA}"
                                             TENSORCAL_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  tensorcal_target_defaults(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ui TIMEOUT 600
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;HOME=${CMAKE_BINARY_DIR}/test-home")
endfunction()

file(GLOB_RECURSE CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(t ${CORE_TESTS})
  tensorcal_core_test(${t})
endforeach()

if(TENSORCAL_BUILD_UI)
  file(GLOB_RECURSE UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/test_*.cpp)
  foreach(t ${UI_TESTS})
    tensorcal_ui_test(${t})
  endforeach()
endif()

# Scripted checks (CLI end-to-end, comparisons): tests/scripts/test_*.sh, run with bash.
file(GLOB SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_*.sh)
foreach(t ${SCRIPT_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${t} ${CMAKE_BINARY_DIR}/bin ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS script TIMEOUT 600)
endforeach()

# Benchmarks are built, not run as tests.
find_package(benchmark QUIET)
file(GLOB BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
if(benchmark_FOUND)
  foreach(b ${BENCHES})
    get_filename_component(name ${b} NAME_WE)
    if(name MATCHES "^bench_ui_" AND NOT TENSORCAL_BUILD_UI)
      continue()
    endif()
    add_executable(${name} ${b})
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/core/src ${CMAKE_CURRENT_SOURCE_DIR})  # io/row_cells.h, core/random_draw.h
    target_link_libraries(${name} PRIVATE tensorcal_core benchmark::benchmark Threads::Threads)
    if(TENSORCAL_BUILD_UI AND name MATCHES "^bench_ui_")
      target_link_libraries(${name} PRIVATE tensorcal_ui)
    endif()
    tensorcal_target_defaults(${name})
  endforeach()
endif()

if(TENSORCAL_FUZZ)
  add_subdirectory(fuzz)
endif()
