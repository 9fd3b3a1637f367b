#!/usr/bin/env bash
# sph_run on the dam-break scene, shortened: the run folder holds snapshots readable by h5py
# with the documented datasets, an XDMF index of all of them, timeseries.csv and run.json.
set -eu
run=$1; src=$2; work=$3
rm -rf "$work"
"$run" "$src/configs/dam_break.toml" --output "$work" --set discretisation.dx=0.02 --end-time 0.05 -q
test -f "$work/run.json" && test -f "$work/timeseries.csv" && test -f "$work/snapshots.xdmf"
grep -q '"completed": true' "$work/run.json"
grep -q '"git_hash"' "$work/run.json"
n=$(ls "$work"/snapshot_*.h5 | wc -l)
[ "$n" -ge 3 ] || { echo "only $n snapshots"; exit 1; }
[ "$(grep -c '<Grid Name=' "$work/snapshots.xdmf")" -ge "$n" ] || { echo "XDMF does not index every snapshot"; exit 1; }
# Refuses to overwrite a finished run without --overwrite, and leaves it intact.
if "$run" "$src/configs/dam_break.toml" --output "$work" --end-time 0.01 -q 2>/dev/null; then
  echo "overwrote a non-empty folder"; exit 1
fi
grep -q '"completed": true' "$work/run.json"
if /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
  /usr/bin/python3 - "$work" <<'PY'
import glob, sys, h5py
files = sorted(glob.glob(sys.argv[1] + "/snapshot_*.h5"))
for f in files:
    h = h5py.File(f, "r")
    n = h["x"].shape[0]
    assert h["x"].shape == (n, 2) and h["v"].shape == (n, 3) and not h["v"][:, 2].any(), f
    for k in ("rho", "p", "phase", "kind"):
        assert h[k].shape == (n,), (f, k)
    assert h["kind"].dtype.kind == "i" and set(h["kind"][:]) <= {0, 1}
    assert "time" in h.attrs
    # Units on every dataset, the phase names, one vertex per particle, ids 0 ... N-1 (nothing
    # is removed in this scene, so every particle keeps the id it was created with).
    assert h["x"].attrs["units"] == b"m" and h["v"].attrs["units"] == b"m/s", f
    assert h["rho"].attrs["units"] == b"kg/m^3" and h["p"].attrs["units"] == b"Pa", f
    assert h.attrs["time_units"] == b"s" and len(h.attrs["phase_names"]) >= 1, f
    assert (h["connectivity"][:] == range(n)).all(), f
    assert sorted(h["id"][:]) == list(range(n)), f
t = [h5py.File(f, "r").attrs["time"] for f in files]
assert t == sorted(t) and t[0] == 0.0, t
print("ok:", len(files), "snapshots, times", t[0], "...", t[-1], "s")
PY
fi
echo "ok run folder"
