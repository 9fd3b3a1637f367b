"""Reads a run folder's snapshots.xdmf with ParaView's own XDMF readers (the legacy XDMF reader and
both XDMF3 readers) and checks, against the HDF5 files themselves (h5py), that every reader sees
every snapshot at its time, one vertex cell per particle, each point field with its components,
the particle id as the global id, and the same values.

usage: pvpython read_xdmf_paraview.py RUN_FOLDER   (or python3 with python3-paraview)
"""
import glob
import os
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

folder = sys.argv[1]
xdmf = os.path.join(folder, "snapshots.xdmf")
snapshots = sorted(glob.glob(os.path.join(folder, "snapshot_*.h5")))
if len(snapshots) < 2:
    sys.exit(f"FAIL: {folder} holds {len(snapshots)} snapshots, the test needs at least 2")
truth = []
for f in snapshots:
    with h5py.File(f, "r") as h:
        fields = {k: h[k][()] for k in h.keys() if k != "connectivity"}
        truth.append((float(h.attrs["time"]), fields))

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def unstructured(data):
    """The dataset a reader produced: a grid, or the one grid of a multiblock."""
    if data.IsA("vtkMultiBlockDataSet"):
        it = data.NewIterator()
        it.InitTraversal()
        blocks = []
        while not it.IsDoneWithTraversal():
            blocks.append(it.GetCurrentDataObject())
            it.GoToNextItem()
        check(len(blocks) == 1, f"one block per time, got {len(blocks)}")
        return blocks[0]
    return data


for name in ("XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT"):
    reader = getattr(simple, name)(**({"FileNames": [xdmf]} if name == "XDMFReader" else {"FileName": [xdmf]}))
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    want = [t for t, _ in truth]
    check(len(times) == len(want) and np.allclose(times, want, rtol=0, atol=1e-12),
          f"{name}: times {times} against the snapshots' {want}")
    for t, fields in truth:
        reader.UpdatePipeline(t)
        grid = unstructured(sm.Fetch(reader))
        n = len(fields["rho"])
        check(grid.GetNumberOfPoints() == n, f"{name} t={t}: {grid.GetNumberOfPoints()} points, want {n}")
        check(grid.GetNumberOfCells() == n, f"{name} t={t}: {grid.GetNumberOfCells()} cells, want {n}")
        pts = vtk_to_numpy(grid.GetPoints().GetData())
        check(np.array_equal(pts[:, :2], fields["x"]), f"{name} t={t}: positions differ")
        pd = grid.GetPointData()
        for key, values in fields.items():
            if key == "x":
                continue
            arr = pd.GetArray(key)
            if arr is None and key == "id":
                arr = pd.GetGlobalIds()
            if arr is None:
                check(False, f"{name} t={t}: no point field '{key}'")
                continue
            got = vtk_to_numpy(arr)
            comps = 1 if values.ndim == 1 else values.shape[1]
            have = arr.GetNumberOfComponents()
            # A 2D vector may come as a 3D one with z = 0 (what VTK's vectors are).
            check(have == comps or (comps == 2 and have == 3),
                  f"{name} t={t}: '{key}' has {have} components, want {comps}")
            got = got.reshape(len(values), have) if have > 1 else got
            if have == 3 and comps == 2:
                check(not got[:, 2].any(), f"{name} t={t}: '{key}' has a non-zero z component")
                got = got[:, :2]
            check(np.array_equal(got, values), f"{name} t={t}: '{key}' values differ")
        ids = pd.GetGlobalIds()
        check(ids is not None and np.array_equal(vtk_to_numpy(ids), fields["id"]),
              f"{name} t={t}: the particle id is not the global id")
        vec = pd.GetVectors()
        check(vec is not None and vec.GetName() == "v", f"{name} t={t}: 'v' is not the vector field")
    print(f"{name}: {len(times)} times, {grid.GetNumberOfCells()} cells at the last, fields "
          f"{sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays()))}")
    simple.Delete(reader)

if failures:
    print("FAIL:\n  " + "\n  ".join(failures[:20]))
    sys.exit(1)
print(f"PASS: {len(truth)} snapshots read by XDMFReader, Xdmf3ReaderS and Xdmf3ReaderT")
