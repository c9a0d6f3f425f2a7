# Skeletal muscle cells on the fibers: Shorten et al. 2007 (slow twitch, 57 states: sarcolemma and
# t-tubule membranes, calcium dynamics, crossbridges) driven by motor units, with the EMG at a
# needle and a small surface grid, and force.h5 (the crossbridges' active stress per unit and over
# the muscle). About a minute on 2 cores:
#
#   mpirun -n 2 build/bin/muscle-emg inputs/shorten_motor_units.yaml
#
# docs/cell.md: the model, its stable Heun step (0.5 us for this file; the paper's 1.49 us
# diverges), its conduction velocity, action potential and calcium transient.
simulation:
  end_time: 12 ms
output:
  interval: 0.25 ms
  directory: output/shorten_motor_units
geometry:
  shape: cuboid
  length: 1.01 cm
  width: 0.18 cm
  height: 0.18 cm
fibers:
  count_x: 7
  count_y: 7
  elements: 101
volume:
  stride_across: 3
  stride_along: 1
  dt: 2 ms
  rtol: 1e-4
tissue:
  layers:
    - {name: fat, thickness: 1 mm, elements: 1, conductivity: 0.4 mS/cm}
cell:
  model: shorten_2007_slow_twitch
fiber:
  dt_0d: 0.5 us             # the model's stable step (docs/cell.md)
  dt_1d: 1 us
  dt_splitting: 3 us
  probes:
    - {i: 3, j: 3, position: 0.5, states: [Vm, razumova/Ca_1]}
motor_units:
  enabled: true
  count: 5
  seed: 3
  size_ratio: 4
  excitation:
    - {time: 0 ms, level: 0 %}
    - {time: 3 ms, level: 100 %}
  stimulus:
    amplitude: 2000 uA/cm^2
    duration: 0.1 ms
    length: 0.03 cm
electrodes:
  needles:
    - {name: tip, position: [0.03 cm, 0.03 cm, 0.7 cm]}
  grids:
    - {name: top, face: y+, rows: 4, columns: 2, spacing: 2 mm, centre: [0 cm, 0.5 cm], montage: bipolar}
