#!/usr/bin/env bash
# libsph as a subproject: configures and builds PROJECT (tests/consumer_test/subproject), which does
# add_subdirectory(SOURCE) and links sph::sph, in WORK; runs its executable; and checks that
# libsph built its library only: its options off, no test, app or benchmark binary in the tree.
# The consumer sets no build type, so libsph compiles unoptimised, as fast as it can.
# usage: run_subproject.sh SOURCE PROJECT WORK
set -eu
source=$1; project=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
# SPH_NATIVE=ON: -march=native must reach libsph's own compile lines, not the consumer's, nor
# sph::sph's exported interface.
cmake -S "$project" -B "$work/build" -DLIBSPH_SOURCE="$source" -DSPH_NATIVE=ON > "$work/configure.log"
for opt in SPH_BUILD_TESTS SPH_BUILD_APPS; do
  grep -qx "$opt:BOOL=OFF" "$work/build/CMakeCache.txt" ||
    { echo "FAIL: $opt is not OFF in a subproject: $(grep "^$opt:" "$work/build/CMakeCache.txt")"; exit 1; }
done
grep -q -- '-march=native' "$work/build/libsph/libsph/CMakeFiles/sph.dir/flags.make" ||
  { echo "FAIL: SPH_NATIVE=ON did not reach libsph's own compile flags"; exit 1; }
if grep -l -- '-march=native' "$work/build/CMakeFiles/subproject_consumer.dir/flags.make" \
  "$work"/build/libsph/libsph/CMakeFiles/Export/*/libsphTargets*.cmake; then
  echo "FAIL: -march=native leaked to the consumer or to sph::sph's exported interface"; exit 1
fi
cmake --build "$work/build" -j2 > "$work/build.log"
"$work/build/subproject_consumer" "$source/configs/dam_break.toml"
found=$(find "$work/build" -type f \( -name unit_tests -o -name validation_tests -o -name sph_run \
  -o -name bridge_scour -o -name sph_bench -o -name 'CTestTestfile.cmake' \) | head -5)
[ -z "$found" ] || { echo "FAIL: libsph as a subproject built tests or apps: $found"; exit 1; }
ls "$work"/build/libsph/libsph/libsph.so* > /dev/null ||
  { echo "FAIL: no libsph.so in the subproject's build tree"; exit 1; }
echo "subproject: sph::sph built and linked, no tests or apps built"
