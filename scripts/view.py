#!/usr/bin/python3
"""Draws a muscle-emg run with ParaView, headless: the fibers coloured by Vm over the
semi-transparent volume coloured by phi_e, seen from the side, at a time with action potentials
travelling (or --time), colour ranges over the whole run; saves PNGs and a ParaView state. The
time shown is one at which both fields were written (--time snaps to the nearest such), and the
label says which time each field is of (Vm at t, phi_e of the last 3D solve at or before t while
animating); the electrodes of emg.h5 are black dots and a ruler gives the scale. Works on mesh-file
runs (summary.json's `fibers` holds the file's fiber counts).

  scripts/view.py RUN_DIR [--time MS] [--output PNG] [--animate [FRAMES_DIR] [--every N]] [--size W H]

Writes RUN_DIR/view.png (or --output), RUN_DIR/view.pvsm (open the same view in the GUI:
paraview --state=RUN_DIR/view.pvsm) and with --animate a PNG per output step in FRAMES_DIR
(default RUN_DIR/frames). Runs itself under `xvfb-run pvbatch` when there is no display
(apt-get install --no-install-recommends paraview python3-paraview xvfb xauth). The pipeline is
build() below; scripts/view_state.py builds the same in the ParaView GUI.
"""
import argparse
import json
import os
import random
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

SIDE = (0.55, 0.83, 0.0)  # camera direction from the muscle's centre: across the fibers (z)
VM_COLOURS = "Inferno (matplotlib)"  # resting fibers dark, action potentials bright
PHI_COLOURS = "Cool to Warm"  # phi_e diverging around 0
VOLUME_OPACITY = 0.3


def series(xdmf):
    """[(time, {field: (h5 file, dataset)})] of the temporal collection in an XDMF file."""
    steps = []
    for grid in ET.parse(xdmf).getroot().iter("Grid"):
        time = grid.find("Time")
        if time is None:
            continue
        fields = {}
        for attribute in grid.findall("Attribute"):
            file, dataset = attribute.find("DataItem").text.strip().split(":", 1)
            fields[attribute.get("Name")] = (os.path.join(os.path.dirname(xdmf), file), dataset)
        steps.append((float(time.get("Value")), fields))
    return steps


def statistics(run):
    """Vm (fibers) and |phi_e| (99th percentile on the volume's surface) ranges over the whole run and the output time at which the most fibers carry
    a travelling action potential (partly above, partly below the middle of the Vm range)."""
    import h5py
    import numpy as np

    summary = json.load(open(os.path.join(run, "summary.json")))
    # The fiber grid as run (a mesh file's counts); older summaries only echo the scenario's keys.
    grid = summary.get("fibers") or summary["scenario"]["fibers"]
    nx, ny = grid["count_x"], grid["count_y"]
    fibers = series(os.path.join(run, "fibers.xdmf"))
    volume = series(os.path.join(run, "volume.xdmf"))
    files = {}

    def read(location):
        file, dataset = location
        if file not in files:
            files[file] = h5py.File(file, "r")
        return files[file][dataset][()]

    vm = [read(fields["Vm"]).reshape(-1, ny, nx) for _, fields in fibers]  # [k, j, i]
    vm_range = (min(float(v.min()) for v in vm), max(float(v.max()) for v in vm))
    middle = 0.5 * (vm_range[0] + vm_range[1])
    travelling = [int(np.sum((v.max(axis=0) > middle) & (v.min(axis=0) < middle))) for v in vm]
    # Show a time at which both fields exist: phi_e is solved every volume.dt, the fibers written
    # every output.interval; elsewhere ParaView would draw the last phi_e before t under t's label.
    volume_times = np.array([t for t, _ in volume])
    both = [n for n, (t, _) in enumerate(fibers) if volume_times.size and np.min(np.abs(volume_times - t)) < 1e-9]
    best = max(both or range(len(fibers)), key=lambda n: travelling[n])
    # phi_e where it is seen: on the volume's outer surface (the nodes of hexahedron faces that
    # belong to one element only), symmetric about 0.
    hexes = read((volume[0][1]["phi_e"][0], "/mesh/topology")) if volume else np.zeros((0, 8), int)
    faces = np.sort(hexes[:, [[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]]
                    .reshape(-1, 4), axis=1)
    unique, count = np.unique(faces, axis=0, return_counts=True)
    surface = np.unique(unique[count == 1])
    values = np.abs(np.concatenate([read(fields["phi_e"])[surface] for _, fields in volume if "phi_e" in fields]))
    # The 99th percentile over the run: the few nodes where fibers end at the surface would
    # otherwise wash out the rest.
    phi = max(float(np.percentile(values, 99)) if values.size else 0.0, 1e-6)
    electrodes = []
    if os.path.exists(os.path.join(run, "emg.h5")):
        with h5py.File(os.path.join(run, "emg.h5"), "r") as f:
            if "electrodes/position" in f:
                electrodes = f["electrodes/position"][()].tolist()
    return {"vm_range": vm_range, "phi_e_range": (-phi, phi), "time": fibers[best][0], "electrodes": electrodes,
            "travelling_fibers": travelling[best], "fibers": nx * ny, "times": [t for t, _ in fibers],
            "travelling": travelling, "common": both,
            "volume_dt": float(np.median(np.diff(volume_times))) if volume_times.size > 1 else 0.0}


def build(run, stats, size=(1600, 700)):
    """The ParaView pipeline and view for RUN with the ranges of STATS (from statistics()), in
    the active ParaView session (pvbatch, pvpython or the GUI); SIZE None keeps the view's."""
    import numpy as np
    import paraview.simple as pv

    fibers = pv.Xdmf3ReaderT(registrationName="fibers.xdmf", FileName=[os.path.join(run, "fibers.xdmf")])
    volume = pv.Xdmf3ReaderT(registrationName="volume.xdmf", FileName=[os.path.join(run, "volume.xdmf")])
    view = pv.GetActiveViewOrCreate("RenderView")
    if size:  # not in the GUI, whose window sets it
        view.ViewSize = list(size)
    view.Background = [1, 1, 1]
    view.UseColorPaletteForBackground = 0
    view.OrientationAxesVisibility = 0  # it would sit on the Vm legend

    def colour(display, field, preset, value_range, title):
        pv.ColorBy(display, ("POINTS", field))
        lut = pv.GetColorTransferFunction(field)
        lut.ApplyPreset(preset, True)
        lut.AutomaticRescaleRangeMode = "Never"  # Play must not rescale to one step's range
        lut.RescaleTransferFunction(*value_range)
        pv.GetOpacityTransferFunction(field).RescaleTransferFunction(*value_range)
        display.SetScalarBarVisibility(view, True)
        bar = pv.GetScalarBar(lut, view)
        bar.Title, bar.ComponentTitle = title, ""
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        return bar

    shown = pv.Show(volume, view)
    shown.Representation = "Surface"
    shown.Opacity = VOLUME_OPACITY
    colour(shown, "phi_e", PHI_COLOURS, stats["phi_e_range"], "phi_e on the surface [mV]").WindowLocation = (
        "Lower Right Corner")
    lines = pv.Show(fibers, view)
    lines.LineWidth = 3
    lines.RenderLinesAsTubes = 1
    colour(lines, "Vm", VM_COLOURS, stats["vm_range"], "Vm [mV]").WindowLocation = "Lower Left Corner"
    for field in ("Vm", "phi_e"):
        bar = pv.GetScalarBar(pv.GetColorTransferFunction(field), view)
        bar.Orientation = "Horizontal"
        bar.ScalarBarLength = 0.3
        bar.RangeLabelFormat = "%-#.1f"

    every = f"solved every {stats['volume_dt']:g} ms" if stats.get("volume_dt") else "one solve"
    clock = pv.Show(pv.AnnotateTimeFilter(
        fibers, Format="t = {time:.2f} ms: Vm at t; phi_e of the last 3D solve at or before t (" + every + ")"),
        view)
    clock.Color = [0, 0, 0]
    clock.WindowLocation = "Upper Left Corner"

    if stats.get("electrodes"):
        # The electrodes of emg.h5 as black dots (needles inside, grids on the skin): the points
        # of a poly-line source drawn as points (a plain source, so that view.pvsm reloads it).
        points = pv.PolyLineSource(registrationName="electrodes",
                                   Points=[c for x in stats["electrodes"] for c in x])
        dots = pv.Show(points, view)
        dots.Representation = "Points"
        dots.ColorArrayName = ["POINTS", ""]
        dots.AmbientColor = dots.DiffuseColor = [0, 0, 0]
        dots.PointSize = 7
        dots.RenderPointsAsSpheres = 1

    pv.Render(view)  # the first render resets the camera: set it after that
    # From the side: across the fibers (z horizontal in the picture), the whole muscle in view.
    (x0, x1, y0, y1, z0, z1) = volume.GetDataInformation().GetBounds()
    centre = [(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2]
    view.CameraFocalPoint = centre
    view.CameraPosition = [c + 10 * (z1 - z0) * d for c, d in zip(centre, SIDE)]
    view.CameraViewUp = [-SIDE[1], SIDE[0], 0.0]
    view.CameraParallelProjection = 0
    view.ResetCamera(False)
    pv.GetActiveCamera().Zoom(1.4)
    # A scale bar: a ruler of a round length along the fibers under the muscle.
    length = float(10 ** np.floor(np.log10((z1 - z0 if z1 - z0 > 1e-6 else 1e-6) / 2)))
    ruler = pv.Ruler(registrationName="scale", Point1=[x0, y0, z0], Point2=[x0, y0, z0 + length])
    bar = pv.Show(ruler, view)
    bar.Color = [0, 0, 0]
    bar.LabelFormat = "%-#.3g cm"

    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = stats["time"]
    view.ViewTime = stats["time"]
    return view


def render(args):
    import paraview.simple as pv

    run = os.path.abspath(args.run)
    stats = statistics(run)
    if args.time is not None:
        # The nearest time at which both fields were written (all fiber times if phi_e never matches).
        steps = stats["common"] or range(len(stats["times"]))
        step = min(steps, key=lambda n: abs(stats["times"][n] - args.time))
        stats["time"], stats["travelling_fibers"] = stats["times"][step], stats["travelling"][step]
    view = build(run, stats, size=args.size)
    output = args.output or os.path.join(run, "view.png")
    pv.Render(view)
    pv.SaveScreenshot(output, view, ImageResolution=list(args.size))
    pv.SaveState(os.path.join(run, "view.pvsm"))
    lo, hi = stats["vm_range"]
    print(f"view: {output} at t = {stats['time']:g} ms ({stats['travelling_fibers']} of {stats['fibers']} fibers "
          f"with an action potential travelling), Vm {lo:.1f}..{hi:.1f} mV, "
          f"phi_e {stats['phi_e_range'][0]:.3g}..{stats['phi_e_range'][1]:.3g} mV")
    print(f"view: the same in the GUI: paraview --state={os.path.join(run, 'view.pvsm')}")
    if args.animate is not None:
        frames = args.animate or os.path.join(run, "frames")
        os.makedirs(frames, exist_ok=True)
        pv.SaveAnimation(os.path.join(frames, "view.png"), view, ImageResolution=list(args.size),
                         FrameWindow=[0, len(stats["times"]) - 1], FrameStride=args.every)
        count = len(range(0, len(stats["times"]), args.every))
        print(f"view: {count} frames in {frames}/view.*.png "
              f"(a film: ffmpeg -pattern_type glob -i '{frames}/view.*.png' view.mp4)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="a run's output directory (fibers.xdmf, volume.xdmf, summary.json)")
    parser.add_argument("--time", type=float, help="output time to show [ms] (default: the most APs travelling)")
    parser.add_argument("--output", help="the PNG (default RUN/view.png)")
    parser.add_argument("--animate", nargs="?", const="", help="also a PNG per output step in this folder (default RUN/frames)")
    parser.add_argument("--every", type=int, default=1, metavar="N", help="with --animate: every N-th output step")
    parser.add_argument("--size", type=int, nargs=2, default=(1600, 700), metavar=("W", "H"))
    args = parser.parse_args()
    if any(a == "" for a in sys.argv[1:]):
        parser.error("an empty argument (pvpython crashes on one)")
    for name in ("fibers.xdmf", "volume.xdmf", "summary.json"):
        if not os.path.isfile(os.path.join(args.run, name)):
            parser.error(f"{args.run}: no {name} (is it a muscle-emg output directory?)")
    if not os.environ.get("DISPLAY") and not os.environ.get("MUSCLE_EMG_VIEW_XVFB"):
        # ParaView renders through X here (no EGL/OSMesa): a private X server for this call.
        for tool in ("xvfb-run", "xauth", "pvbatch"):
            if not shutil.which(tool):
                sys.exit(f"view.py: {tool} not found: apt-get install --no-install-recommends paraview python3-paraview xvfb xauth")
        env = dict(os.environ, MUSCLE_EMG_VIEW_XVFB="1")
        screen = f"-screen 0 {args.size[0]}x{args.size[1]}x24"
        # -a from a random server number: sessions that all start at :99 race for it.
        server = ["-a", "-n", str(random.randint(100, 999))]
        sys.exit(subprocess.run(["xvfb-run", *server, "-s", screen, "pvbatch", os.path.abspath(__file__)] + sys.argv[1:],
                                env=env).returncode)
    render(args)


if __name__ == "__main__":
    main()
