"""check_view.py RUN PNG (under pvbatch): the picture scripts/view.py drew is not blank: it holds
pixels of both ends of the run's Vm range (resting fibers and action-potential peaks, as seen
through the semi-transparent volume) and of the phi_e colours; the ParaView state view.py saved
(RUN/view.pvsm) and the GUI's Python state (scripts/view_state.py) draw the same picture."""
import os
import sys

import numpy as np
import paraview.simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

run, png = sys.argv[1], sys.argv[2]
scripts = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../scripts")
sys.path.insert(0, scripts)
import view  # noqa: E402

stats = view.statistics(run)


def pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    return vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(float)


def colour(preset, value_range, value):
    lut = pv.GetColorTransferFunction("check_" + preset.split()[0])
    lut.ApplyPreset(preset, True)
    lut.RescaleTransferFunction(*value_range)
    rgb = [0.0, 0.0, 0.0]
    lut.GetClientSideObject().GetColor(value, rgb)
    return 255 * np.array(rgb)


picture = pixels(png)
size = [int(s) for s in os.environ.get("VIEW_SIZE", "1600 700").split()]
# view.py puts the colour legends into the lower corners: leave out the bottom rows (the first
# rows of the PNG as VTK reads it), where the legends show both ends of every range anyway.
muscle = picture[int(0.17 * size[1]) * size[0]:]
alpha = view.VOLUME_OPACITY
grey = colour(view.PHI_COLOURS, stats["phi_e_range"], 0.0)  # the volume's surface where phi_e ~ 0
lo, hi = stats["vm_range"]
counts = {}
for end, values in (("low", np.linspace(lo, lo + 0.1 * (hi - lo), 5)), ("high", np.linspace(hi - 0.2 * (hi - lo), hi, 5))):
    # Fibers of these Vm as seen through the volume (lit tubes: brighter and darker shades too).
    seen = [(1 - alpha) * shade * colour(view.VM_COLOURS, stats["vm_range"], v) + alpha * grey
            for v in values for shade in (0.8, 1.0, 1.2)]
    distance = np.min([np.linalg.norm(muscle - c, axis=1) for c in seen], axis=0)
    counts[end] = int(np.sum(distance < 30))
background = int(np.sum(np.all(picture == 255, axis=1)))
print(f"check_view: {png}: {picture.shape[0]} pixels, {background} background; beside the legends "
      f"{counts['low']} show Vm at the low end of its range (rest), {counts['high']} at the high end "
      f"(action potentials); {len(np.unique(picture, axis=0))} colours; most APs travel at t = {stats['time']} ms; Vm {lo:.1f}..{hi:.1f} mV")
assert stats["travelling_fibers"] > 0, "no time with an action potential travelling"
assert counts["low"] > 500 and counts["high"] > 200, f"Vm ends missing from the picture: {counts}"
assert background < 0.9 * picture.shape[0], "the picture is mostly background"


def same(path, what):
    other = pixels(path)
    equal = np.mean(np.linalg.norm(other - picture, axis=1) < 10)
    print(f"check_view: {what}: {100 * equal:.1f} % of the pixels as in {png}")
    assert equal > 0.95, f"{what} draws another picture"


# The state file and the GUI's Python state give the same view.
for what in ("view.pvsm", "view_state.py"):
    pv.ResetSession()
    if what == "view.pvsm":
        pv.LoadState(os.path.join(run, "view.pvsm"))
    else:  # as the GUI runs it: no __file__, from the muscle-emg folder
        os.environ["MUSCLE_EMG_RUN"] = run
        os.chdir(os.path.join(scripts, ".."))
        exec(open(os.path.join(scripts, "view_state.py")).read(), {"__name__": "__state__"})
    shot = os.path.join(os.path.dirname(png), what.replace(".", "_") + ".png")
    pv.SaveScreenshot(shot, pv.GetActiveView(), ImageResolution=size)
    same(shot, what)
