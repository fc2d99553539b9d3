#!/usr/bin/env bash
# Builds silimp with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ and runs every test there (after scripts/setup.sh has
# installed what is needed). Any memory error or undefined behaviour fails
# the test that met it. Leak checking is off: OpenCASCADE's readers and
# registries, fontconfig and a dlopen'd library keep memory to the end of
# the process, and a suppression list wide enough for them would hide ours.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILIMP_SANITIZE=address,undefined \
  -DSILIMP_NATIVE=OFF -DSILIMP_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=0:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j2 "$@"
