# A small biceps-like muscle read from a mesh file (meshes/biceps_small.h5, written by
#   scripts/make_mesh meshes/biceps_small.h5 --fibers 13 --elements 1479 --length 14.8cm \
#     --radius-max 1.5cm --radius-end 0.5cm --bend 1cm --stride 1,1,3
# ): a fusiform muscle of the biceps' length and radii with an S-bent centre line, 13 x 13
# fibers of 1480 nodes (100 um elements, the paper's resolution along the fibers), under fat and
# skin, driven by 20 motor units under a ramp, with a needle and an HD-EMG grid on the skin.
# About a minute on 2 ranks:
#   mpirun -n 2 build/bin/muscle-emg inputs/biceps_small.yaml
simulation:
  end_time: 4 ms
output:
  interval: 0.5 ms
  directory: output/biceps_small
geometry:
  shape: file
  file: ../meshes/biceps_small.h5   # relative to this file
volume:
  stride_across: 3
  stride_along: 29          # 2.9 mm 3D elements along: 0.3 mm ones beside 7 mm across need 69
  dt: 0.5 ms                # GMRES iterations per solve instead of 17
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
  dt_0d: 1.5 us
  dt_1d: 1 us
  dt_splitting: 3 us
motor_units:
  enabled: true
  count: 20
  seed: 3
  size_ratio: 10
  excitation:
    - {time: 0 ms, level: 100 %}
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
