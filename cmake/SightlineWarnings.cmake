# Warnings are errors on the project's own code only; third-party headers come in as SYSTEM.
function(sightline_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(SIGHTLINE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's flow analysis under -fsanitize reports false "maybe uninitialized" inside
    # libstdc++'s <regex> and <functional>; the Release build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
