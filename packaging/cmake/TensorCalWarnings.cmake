# SPDX-License-Identifier: GPL-3.0-or-later
# Project-wide warning and sanitizer flags, applied per target with tensorcal_target_defaults().
function(tensorcal_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(TENSORCAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(TENSORCAL_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                              -fno-sanitize-recover=undefined)
    # GCC 12 reports false maybe-uninitialized in libstdc++ (std::regex, std::function) once
    # the sanitizers instrument it; the default build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
