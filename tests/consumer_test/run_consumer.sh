#!/usr/bin/env bash
# Installs libsph from BUILD into WORK/prefix, then configures and builds the CMake project
# PROJECT against it and runs each EXECUTABLE it names (each must exit 0); the licence and
# CITATION.cff must be installed with it.
# usage: run_consumer.sh BUILD PROJECT WORK EXECUTABLE...
set -eu
build=$1; project=$2; work=$3; shift 3
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
# The licence a user needs to link the library travels with it.
for f in LICENSE CITATION.cff; do
  [ -s "$work/prefix/share/doc/libsph/$f" ] || { echo "FAIL: $f not installed in share/doc/libsph"; exit 1; }
done
cmake -S "$project" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j2 > "$work/build.log"
for exe in "$@"; do "$work/build/$exe"; done
