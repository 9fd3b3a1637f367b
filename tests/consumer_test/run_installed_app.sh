#!/usr/bin/env bash
# The installed apps: installs BUILD into WORK/prefix, checks what lands in bin/ and
# share/libsph/, moves the prefix elsewhere (a relocated install must still work), then runs the
# installed bridge_scour from an unrelated folder on its default scene, coarse and short, and
# checks that it completed and read its scene and plotting script from the moved prefix.
# usage: run_installed_app.sh BUILD WORK
set -eu
build=$1; work=$2
rm -rf "$work"; mkdir -p "$work/elsewhere"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
fail() { echo "FAIL: $*"; exit 1; }
for f in bin/sph_run bin/validate bin/bridge_scour bin/scour_sweep bin/convergence bin/sph_bench; do
  [ -x "$work/prefix/$f" ] || fail "$f not installed"
done
share=$work/prefix/share/libsph
for f in configs/bridge_scour.toml configs/dam_break.toml configs/scour_sweep.toml \
  scripts/plot_bridge.py scripts/plot_sweep.py scripts/plot_validation.py \
  scripts/plot_convergence.py scripts/scour_sweep.slurm tests/data/lethe_martin_moyce_n2eq2.txt; do
  [ -s "$share/$f" ] || fail "share/libsph/$f not installed"
done
# libsph.so is found through $ORIGIN/../lib, never through the build tree.
runpath=$(readelf -d "$work/prefix/bin/bridge_scour" | grep -E 'RUNPATH|RPATH' || true)
echo "$runpath" | grep -q '\$ORIGIN/../lib' || fail "bridge_scour's run path is not \$ORIGIN/../lib: $runpath"
case $runpath in *"$(cd "$build" && pwd)"*) fail "bridge_scour's run path points into the build tree: $runpath" ;; esac
mv "$work/prefix" "$work/moved"
prefix=$work/moved
cd "$work/elsewhere"
# --dx: the spacing (a shorthand for --set discretisation.dx), as the issue gives the command.
rc=0
OMP_NUM_THREADS=1 "$prefix/bin/bridge_scour" --dx 0.16 --end-time 0.2 \
  --output out --quiet > "$work/bridge_scour.log" 2>&1 || rc=$?
[ "$rc" = 0 ] || { cat "$work/bridge_scour.log"; fail "installed bridge_scour exited with $rc"; }
[ -s out/summary.json ] || fail "no out/summary.json"
[ -s out/run.json ] || fail "no out/run.json"
scene=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["scene"])' out/run.json)
case $scene in
  "$prefix/share/libsph/configs/bridge_scour.toml") ;;
  *) fail "the installed bridge_scour read the scene $scene, not the moved prefix's" ;;
esac
if grep -q "plotting failed" "$work/bridge_scour.log"; then
  grep "plotting failed" "$work/bridge_scour.log"
  python3 -c 'import matplotlib' 2> /dev/null && fail "plot_bridge.py not run from the prefix"
fi
echo "installed: bridge_scour ran from $work/elsewhere on $scene"
