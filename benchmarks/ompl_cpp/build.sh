#!/bin/sh
# Compile car_anchor.cpp against the system OMPL (Debian: apt-get install libompl-dev g++
# pkg-config). Usage: build.sh [OUT_DIR]  (default: benchmarks/ompl_cpp/build, ignored by git).
#
# Only OMPL's compile flags come from pkg-config: on Debian bookworm `pkg-config --libs ompl`
# names the unversioned Boost .so files (and "-L_link_dirs-NOTFOUND"), which libompl-dev does
# not pull in; libompl.so links its Boost libraries itself, so -lompl is enough.
# -ffp-contract=off keeps the validity rule's arithmetic that of the numba kernel (no fused
# multiply-adds), so the two agree bit for bit; -march=native as numba compiles for the host.
# No -DNDEBUG: Debian builds libompl with its assertions on, and the headers should match it.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here/build}
mkdir -p "$out"
cxx=${CXX:-g++}
# shellcheck disable=SC2046
$cxx -O2 -march=native -ffp-contract=off $(pkg-config --cflags ompl) \
    "$here/car_anchor.cpp" -o "$out/car_anchor.tmp" -lompl
mv "$out/car_anchor.tmp" "$out/car_anchor"
echo "$out/car_anchor"
