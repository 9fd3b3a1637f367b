#!/usr/bin/env bash
# ParaView's own XDMF readers open a run folder: a short dam break (6 snapshots) read by the legacy
# XDMF reader and both XDMF3 readers, checked against the HDF5 files (read_xdmf_paraview.py).
#   test_xdmf_paraview.sh SPH_RUN SOURCE_DIR WORK
set -eu
sph_run=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
command -v pvpython > /dev/null || { echo "FAIL: pvpython not found (scripts/install_deps.sh installs python3-paraview)"; exit 1; }
"$sph_run" "$src/configs/dam_break.toml" --output "$work/run" --set discretisation.dx=0.02 \
  --end-time 0.1 --threads 1 -q > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
# pvpython prints its own progress and warnings on stderr; the script's verdict is the last line.
pvpython "$src/tests/visual/read_xdmf_paraview.py" "$work/run" > "$work/pv.log" 2>&1 || {
  grep -v "^\s*$" "$work/pv.log" | tail -30; exit 1; }
grep -E "^(XDMFReader|Xdmf3Reader|PASS)" "$work/pv.log"
