# Compiler flags shared by every silimp target (added through silimp_options).
include(CheckCXXCompilerFlag)
add_library(silimp_options INTERFACE)
target_compile_options(silimp_options INTERFACE -Wall -Wextra -Wno-missing-field-initializers)
if(SILIMP_NATIVE)
  check_cxx_compiler_flag(-march=native SILIMP_HAS_MARCH_NATIVE)
  if(SILIMP_HAS_MARCH_NATIVE)
    target_compile_options(silimp_options INTERFACE -march=native)
  endif()
endif()

# SILIMP_SANITIZE=address,undefined builds everything instrumented
# (scripts/sanitize.sh, run by CI): undefined behaviour stops the program
# instead of being reported and carried on.
set(SILIMP_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(SILIMP_SANITIZE)
  # -Wno-maybe-uninitialized: GCC 12 warns inside libstdc++'s <regex> once
  # the sanitizers change what it inlines.
  target_compile_options(silimp_options INTERFACE -fsanitize=${SILIMP_SANITIZE} -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=all
                                                  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(silimp_options INTERFACE -fsanitize=${SILIMP_SANITIZE})
endif()

# SILIMP_FUZZ: every library carries libFuzzer's coverage instrumentation;
# the harnesses link libFuzzer itself (tests/fuzz).
if(SILIMP_FUZZ)
  target_compile_options(silimp_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
