# A sustained contraction: the demo's muscle (2 cm, 13 x 13 fibers, a 2 mm fat layer and 1 mm of
# skin) driven by 30 motor units under a 100 ms ramp to 30 % excitation and a 0.55 s plateau: 23
# units recruited (Fuglevand 1993, size order), firing at 8-21 Hz on the plateau. A needle beside
# the innervation zone and an 8 x 3 HD-EMG grid on the skin record at 10.1 kHz, with each unit's
# own signal beside the total (electrodes.per_unit: the exact decomposition, for decomposition
# research). Steps: Strang 9 us (Heun 4.5 us, CN 9 us), 0.17 % off the converged conduction
# velocity at 100 um (docs/fiber.md, "(b) in detail"), 3x cheaper than the paper's 3 us.
# Run: mpirun -n 2 build/bin/muscle-emg inputs/contraction.yaml, then scripts/plot_emg.py and
# scripts/emg_outputs.py on output/contraction (docs/performance.md gives the time it takes).
simulation:
  end_time: 650 ms
output:
  interval: 5 ms
  directory: output/contraction
geometry:
  shape: cuboid
  length: 2.01 cm
  width: 0.36 cm
  height: 0.36 cm
fibers:
  count_x: 13
  count_y: 13
  elements: 201
volume:
  stride_across: 3
  stride_along: 3
  dt: 50 ms                 # full phi_e solves for volume.h5 only (14 pictures)
  rtol: 1e-4
  petsc: -mg_levels_ksp_type richardson -mg_levels_pc_type sor -pc_gamg_coarse_eq_limit 1000
tissue:
  layers:
    - {name: fat, thickness: 2 mm, elements: 1, conductivity: 0.4 mS/cm}
    - {name: skin, thickness: 1 mm, elements: 1, conductivity: 1 mS/cm}
cell:
  temperature: 6.3 degC
fiber:
  splitting: strang
  dt_0d: 4.5 us
  dt_1d: 9 us
  dt_splitting: 9 us
motor_units:
  enabled: true
  count: 30
  seed: 7
  size_ratio: 10
  excitation:
    - {time: 0 ms, level: 0 %}
    - {time: 100 ms, level: 30 %}
    - {time: 650 ms, level: 30 %}
electrodes:
  interval: 99 us           # 10.1 kHz (11 splitting steps): needle rate; the grid is oversampled
  rtol: 1e-7
  per_unit: true
  needles:
    - name: tip
      position: [0.05 cm, 0.05 cm, 1.3 cm]
  grids:
    - name: skin            # on the skin (y = 0.18 + 0.2 + 0.1 cm)
      face: y+
      rows: 8               # along the fibers
      columns: 3
      spacing: 2 mm
      centre: [0 cm, 1 cm]
      montage: bipolar
