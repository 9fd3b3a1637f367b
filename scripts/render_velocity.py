"""Renders the speed |v| of a run folder's particles to a PNG with ParaView (docs/visualise.md).

    pvpython scripts/render_velocity.py RUN_FOLDER [--time T] [--out FILE.png]
                                         [--x0 X0 --x1 X1 --y0 Y0 --y1 Y1] [--vmax V]

RUN_FOLDER is any run folder with snapshots (sph_run, bridge_scour, validate's runs); the
snapshot nearest T (default: the last) is drawn as Point Gaussian splats of one particle
spacing, coloured by speed [m/s] (scale 0 to the 99.5th percentile unless --vmax), walls in
grey, with a colour bar and the time in the title.
Needs ParaView's Python (Debian: python3-paraview; run with pvpython, or python3 if the module
is on the path).
"""
import argparse
import json
import os
import sys

import numpy as np
from paraview import servermanager, simple
from vtkmodules.util.numpy_support import vtk_to_numpy


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", help="run folder holding snapshots.xdmf")
    ap.add_argument("--time", type=float, help="simulated time [s] (default: the last snapshot)")
    ap.add_argument("--out", help="PNG to write (default RUN/velocity_tT.png)")
    for k in ("x0", "x1", "y0", "y1"):
        ap.add_argument("--" + k, type=float, help="view window [m] (default: all particles)")
    ap.add_argument("--vmax", type=float,
                    help="top of the colour scale [m/s] (default: the 99.5th percentile)")
    ap.add_argument("--size", default="1600x700", help="image size in pixels, WxH")
    a = ap.parse_args()

    run = os.path.abspath(a.run)  # the XDMF3 reader resolves the HDF5 files against it
    xdmf = os.path.join(run, "snapshots.xdmf")
    if not os.path.isfile(xdmf):
        sys.exit(f"render_velocity: error: {xdmf} not found (run with output.snapshots = true)")
    dx = 0.01
    try:
        with open(os.path.join(run, "run.json")) as f:
            dx = json.load(f)["config"]["discretisation"]["dx"]
    except (OSError, KeyError, ValueError):
        pass  # a splat of 1 cm then

    reader = simple.Xdmf3ReaderS(FileName=[xdmf])
    times = list(reader.TimestepValues) or [0.0]
    t = times[-1] if a.time is None else min(times, key=lambda s: abs(s - a.time))
    # |v| from the velocity vector; fluid (kind 0) and walls (kind 1) drawn apart.
    speed = simple.Calculator(Input=reader, ResultArrayName="speed", Function="mag(v)")
    fluid = simple.Threshold(Input=speed, Scalars=["POINTS", "kind"], LowerThreshold=0,
                             UpperThreshold=0)
    walls = simple.Threshold(Input=speed, Scalars=["POINTS", "kind"], LowerThreshold=1,
                             UpperThreshold=1)

    w, h = (int(v) for v in a.size.lower().split("x"))
    view = simple.CreateView("RenderView")
    view.ViewSize = [w, h]
    view.ViewTime = t
    view.UseColorPaletteForBackground = 0  # ParaView 5.10+: else the palette overrides it
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    view.CameraParallelProjection = 1

    shown = simple.Show(fluid, view)
    shown.SetRepresentationType("Point Gaussian")
    shown.GaussianRadius = 0.5 * dx
    shown.ShaderPreset = "Plain circle"
    simple.ColorBy(shown, ("POINTS", "speed"))
    lut = simple.GetColorTransferFunction("speed")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    fluid.UpdatePipeline(t)
    hi = fluid.PointData["speed"].GetRange()[1]
    # The scale's top: the 99.5th percentile, so that a few splash droplets do not wash it out.
    grid = servermanager.Fetch(fluid)
    if grid.IsA("vtkMultiBlockDataSet"):
        grid = grid.GetBlock(0)
    speeds = vtk_to_numpy(grid.GetPointData().GetArray("speed"))
    top = a.vmax if a.vmax else max(float(np.percentile(speeds, 99.5)) if speeds.size else 0, 1e-9)
    lut.RescaleTransferFunction(0.0, top)
    bar = simple.GetScalarBar(lut, view)
    bar.Title = "speed [m/s]"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Upper Right Corner"
    bar.RangeLabelFormat = "%-#.2g"
    shown.SetScalarBarVisibility(view, True)

    ws = simple.Show(walls, view)
    ws.SetRepresentationType("Point Gaussian")
    ws.GaussianRadius = 0.5 * dx
    ws.ShaderPreset = "Plain circle"
    ws.AmbientColor = ws.DiffuseColor = [0.55, 0.55, 0.55]
    simple.ColorBy(ws, None)

    title = simple.Text(Text=f"{os.path.basename(run)}: t = {t:.2f} s")
    ts = simple.Show(title, view)
    ts.Color = [0, 0, 0]
    ts.WindowLocation = "Upper Center"

    view.ResetCamera()
    if None not in (a.x0, a.x1, a.y0, a.y1):
        cx, cy = 0.5 * (a.x0 + a.x1), 0.5 * (a.y0 + a.y1)
        view.CameraPosition = [cx, cy, 10]
        view.CameraFocalPoint = [cx, cy, 0]
        view.CameraViewUp = [0, 1, 0]
        view.CameraParallelScale = 0.5 * max(a.y1 - a.y0, (a.x1 - a.x0) * h / w)
    out = a.out or os.path.join(run, f"velocity_t{t:g}.png")
    simple.SaveScreenshot(out, view, ImageResolution=[w, h])
    print(f"render_velocity: {out} (t = {t:.3f} s, speed 0 ... {hi:.3g} m/s, scale to {top:.3g} m/s, "
          f"{fluid.GetDataInformation().GetNumberOfPoints()} fluid particles)")


if __name__ == "__main__":
    main()
