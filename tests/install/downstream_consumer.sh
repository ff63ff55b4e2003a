#!/bin/sh
# install/downstream-consumer: `cmake --install` of this build into a temporary prefix, which
# holds the six tools and nothing of the tests' or benchmarks'; then tests/install/consumer, a
# downstream project, configured against that prefix alone with find_package(sinew), built
# with this build's compiler and generator, and run on the sample BVH.
#   downstream_consumer.sh CMAKE BUILD_DIR SOURCE_DIR GENERATOR MAKE_PROGRAM CXX_COMPILER
set -eu
cmake=$1 build=$2 source=$3 generator=$4 make_program=$5 cxx=$6
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

fail() { echo "downstream-consumer: $*" >&2; exit 1; }
# Runs a step quietly, showing its output when it fails.
step() { "$@" >"$work/log" 2>&1 || { cat "$work/log" >&2; fail "failed: $*"; }; }

step "$cmake" --install "$build" --prefix "$prefix"
tools=$(cd "$prefix/bin" && LC_ALL=C ls | tr '\n' ' ')
[ "$tools" = "hull-gen mocap-to-vectors pose-query rig-import simulate train-controller " ] ||
    fail "bin/ holds: $tools"
[ -f "$prefix/include/sinew/lib/motion/vector_chain.h" ] || fail "no include/sinew/lib/motion/vector_chain.h"

step "$cmake" -S "$source/tests/install/consumer" -B "$work/build" -G "$generator" \
    -DCMAKE_MAKE_PROGRAM="$make_program" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix"
grep -qx "sinew_DIR:PATH=$prefix/.*" "$work/build/CMakeCache.txt" || fail "sinew was not found in $prefix"
step "$cmake" --build "$work/build"

out=$("$work/build/consumer" "$source/samples/forefinger/forefinger.bvh") || fail "the consumer failed"
expected="308 frames; frames 41 and 42 differ by 0.005986 rad"
[ "$out" = "$expected" ] || fail "the consumer printed '$out', not '$expected'"
echo "$out"
