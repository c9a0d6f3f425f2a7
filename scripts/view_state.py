"""A ParaView state (Python) for the GUI: the view scripts/view.py saves as PNG, live, with
Play running over the whole run (colour ranges fixed over the run, camera from the side).
  paraview --script=scripts/view_state.py   (from the muscle-emg folder, or set MUSCLE_EMG_ROOT;
                                            the run: MUSCLE_EMG_RUN, else output/demo)
or in the GUI: File > Load State..., choose this file. view.py also writes RUN/view.pvsm for
paraview --state=RUN/view.pvsm."""
import os
import sys

# The GUI runs a state script without __file__: then scripts/ of MUSCLE_EMG_ROOT or of the
# folder ParaView was started in.
candidates = [os.path.dirname(os.path.abspath(globals().get("__file__") or "."))]
candidates += [os.path.join(os.environ.get("MUSCLE_EMG_ROOT", os.getcwd()), "scripts")]
sys.path[:0] = [d for d in candidates if os.path.isfile(os.path.join(d, "view.py"))][:1]
import view  # noqa: E402  (scripts/view.py)

run = os.path.abspath(os.environ.get("MUSCLE_EMG_RUN", "output/demo"))
view.build(run, view.statistics(run), size=None)
