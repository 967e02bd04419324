#!/usr/bin/env bash
# Builds the framework, plugins, command and tests with AddressSanitizer and
# UndefinedBehaviorSanitizer into build-sanitize/ (the benchmarks are built by the test
# stage) and runs the test suite under them. Any sanitizer report fails the run (-fno-sanitize-recover=all, halt_on_error).
# Usage: scripts/sanitize.sh          (build directory: $SANITIZE_BUILD_DIR, default ./build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${SANITIZE_BUILD_DIR:-build-sanitize}

# Optimisation -O1 (ASan's recommendation) and line tables only (-g1, inlined frames
# included), asserts on (no NDEBUG): the cold build takes 276 s instead of 444 s with
# RelWithDebInfo's "-O2 -g -DNDEBUG", the suite 120 s instead of 95 s. An initial-cache
# file, because bootstrap.sh splits CMAKE_EXTRA_ARGS at blanks.
mkdir -p "$build_dir"
flags_file="$(cd "$build_dir" && pwd)/sanitize-flags.cmake"
cat >"$flags_file" <<'FLAGS'
# Written by scripts/sanitize.sh.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1" CACHE STRING "scripts/sanitize.sh: -O1, line tables, asserts on" FORCE)
FLAGS
BUILD_DIR="$build_dir" BUILD_TYPE=RelWithDebInfo \
  CMAKE_EXTRA_ARGS="-DREACHGRASP_SANITIZE=ON -DREACHGRASP_BUILD_BENCHMARKS=OFF -C $flags_file ${CMAKE_EXTRA_ARGS:-}" scripts/bootstrap.sh

# Leak checking is on (the default on Linux x86_64, made explicit); the options reach
# every process the tests spawn (the e2e tests run build-sanitize/bin/reachgrasp).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# The out_of_tree_plugin test builds examples/out_of_tree_hand against the installed
# (sanitized) package with a fresh CMake configure, which reads CXXFLAGS and LDFLAGS:
# the example must be built with the same sanitizers, because Eigen allocates
# differently under __SANITIZE_ADDRESS__ (handmade_aligned_malloc instead of malloc),
# so Eigen objects must not cross between ASan and non-ASan code.
sanitize_flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
export CXXFLAGS="$sanitize_flags${CXXFLAGS:+ $CXXFLAGS}" LDFLAGS="$sanitize_flags${LDFLAGS:+ $LDFLAGS}"
cd "$build_dir"
echo "== ctest under ASan+UBSan ($build_dir)"
# The whole suite but the SAH searches of the e2e tests (sah_examples_test.cpp and the
# SAH runs of the determinism test: walks of 10-90 s each in Release, several times that
# under ASan): the code they run, the reachability criterion, the SAH's bodies and the
# IK with its hinges, is exercised under the sanitizers by the conformance suites
# (SahReachability, SahHandTest, Ik/*). And hostile_inputs, 142 runs of the command judged
# by their exit status: its paths are the e2e tests', which run here. And the R^6
# agreement of the FC plugins on 10 000 mesh grasps (qhull's 6-D hulls: 44 s in Release);
# the known R^6 answers run here through the same plugin code. And the sampled spatial ICR
# guarantee on three meshes (its oracle enumerates C(16, 6) hyperplanes per grasp); the
# exhaustive one on a small mesh runs the same code here. And the SAH's walk on a sphere
# (9 s in Release): its solid's queries run here in Solids.* and the 3-D walk in
# SpatialExample. And the hands' searches on the YCB scans and the mug (SahYcb, SahMug, SahTable; UrdfHand's): the mesh
# solid's queries run here in MeshSolid.*.
ctest --output-on-failure -j"${JOBS:-2}" -E 'SahExample|SahSpatialExample|SahYcb|SahMug|SahTable|SahObjects|Determinism.*sah|hostile_inputs|IkConformance.*urdf|UrdfHand\.|FcSixDimensions\.PluginsAgree|SpatialIcr\.Sampled'
