# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (clang only): preset `fuzz`, run by `packaging/dev.sh fuzz SECONDS` on the
# seed corpora in tests/fuzz/corpus/<name>/. Binaries land in build-fuzz/bin.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "TENSORCAL_FUZZ needs clang; fuzz targets skipped")
  return()
endif()
set(TENSORCAL_FUZZ_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
# The library is instrumented for coverage; each target adds libFuzzer's main.
target_compile_options(tensorcal_core PRIVATE -fsanitize=fuzzer-no-link ${TENSORCAL_FUZZ_FLAGS})
foreach(name log calfile protocol header calvalidate import)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE tensorcal_core)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${TENSORCAL_FUZZ_FLAGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${TENSORCAL_FUZZ_FLAGS})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  tensorcal_target_defaults(fuzz_${name})
endforeach()
