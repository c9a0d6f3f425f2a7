# A small biceps-like muscle read from a mesh file (meshes/biceps_small.h5, written by
#   scripts/make_mesh meshes/biceps_small.h5 --fibers 13 --elements 1479 --length 14.8cm \
#     --radius-max 1.5cm --radius-end 0.5cm --bend 1cm --stride 1,1,3
# ): a fusiform muscle of the biceps' length and radii with an S-bent centre line, 13 x 13
# fibers of 1480 nodes (100 um elements, the paper's resolution along the fibers), under fat and
# skin, driven by 20 motor units under a 5 ms ramp to 100 % (each fires at its threshold crossing,
# 39 firings in all), with a needle and an HD-EMG grid on the skin; 50 ms, long enough for the
# action potentials to reach both tendons. Measured: 55 s wall on 2 ranks of a busy 2-core machine
# (33 core-s in all):
#   mpirun -n 2 build/bin/muscle-emg inputs/biceps_small.yaml
simulation:
  end_time: 50 ms           # the action potentials reach the tendons: 7.4 cm at 1.86 m/s take 40 ms
output:
  interval: 2 ms
  directory: output/biceps_small
geometry:
  shape: file
  file: ../meshes/biceps_small.h5   # relative to this file
volume:
  stride_across: 3
  stride_along: 29          # 2.9 mm 3D elements along: 0.3 mm ones beside 7 mm across need 69
  dt: 2 ms                  # GMRES iterations per solve instead of 17
  rtol: 1e-6
tissue:
  layers:
    - {name: fat, thickness: 3 mm, elements: 1, conductivity: 0.4 mS/cm}
    - {name: skin, thickness: 1.5 mm, elements: 1, conductivity: 1 mS/cm}
cell:
  model: hodgkin_huxley_1952   # --set cell.model=shorten_2007 for skeletal muscle (docs/cell.md)
fiber:
  conductivity: 3.828 mS/cm
  surface_to_volume: 500 1/cm
  splitting: strang
  dt_0d: 4.5 us             # Strang 9 us: 0.17 % off the converged CV (docs/fiber.md), 3x cheaper than 3 us
  dt_1d: 9 us
  dt_splitting: 9 us
motor_units:
  enabled: true
  count: 20
  seed: 3
  size_ratio: 10
  excitation:               # a 5 ms ramp to 100 %: every unit fires first at its threshold crossing
    - {time: 0 ms, level: 0 %}
    - {time: 5 ms, level: 100 %}
electrodes:
  needles:
    - {name: belly, position: [0.2 cm, 0.3 cm, 8 cm]}
  grids:
    - name: skin
      face: y+
      rows: 8
      columns: 3
      spacing: 3 mm
      centre: [0 cm, 7.4 cm]
      montage: bipolar
