#!/usr/bin/env bash
# Builds the test programs that run threads (core's parallel loops, the
# prepared scene, strokes, importance, rendering views in parallel) with
# ThreadSanitizer into build-tsan/ (the CMake preset tsan) and runs them.
# Not part of CI: the build costs as much as the AddressSanitizer one.
# oneTBB's own library is not instrumented; a report inside it alone is
# TSan not seeing its synchronisation, one that names silimp code is ours.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(test_core test_prepared test_strokes test_importance test_render)
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j"$(nproc)" --target "${targets[@]}"
# The tests that compare one thread with two, render views in parallel, or
# share the allocator between threads (every parallel loop runs on two).
ctest --preset tsan -R "AllocateBlock.IsThreadSafe|Generate.SameStrokesOnOneAndTwoThreads|\
MeshImportance.IndependentOfOrientationAndThreads|SceneImportance.OneAndTwoThreadsGiveIdenticalResults|\
SharedData.TeapotMapsAreFiniteNormalisedAndThreadIndependent|SceneRenderer\." "$@"
