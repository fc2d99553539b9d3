#!/usr/bin/env bash
# Builds silimp with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ (the CMake preset asan) and runs every test there (after scripts/setup.sh has
# installed what is needed). Any memory error or undefined behaviour fails
# the test that met it. Leak checking is off: OpenCASCADE's readers and
# registries, fontconfig and a dlopen'd library keep memory to the end of
# the process, and a suppression list wide enough for them would hide ours.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan "$@"
