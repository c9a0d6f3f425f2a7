# The demo: a small cuboid muscle with a fat layer, driven by 30 motor units under a ramp of
# excitation (a 50 ms ramp to full excitation: one motor unit after the other), on 2 ranks in well under a minute (./scripts/demo). The model's defaults (Am
# 500 1/cm, Cm 1 uF/cm^2, sigma_eff 3.828 mS/cm, 6.3 degC), 100 um fiber elements and the
# paper's steps (Heun 1.5 us, Crank-Nicolson 1 us, Strang 3 us). Each firing starts action
# potentials at its fibers' junctions (the innervation zone, the central 10 %) that travel to
# both fiber ends; the EMG at a needle and at an 8 x 3 HD-EMG grid on the skin grows as larger
# motor units are recruited (size principle), with the firings beside it as ground truth.
simulation:
  end_time: 50 ms
output:
  interval: 0.1 ms
  directory: output/demo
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
  dt: 5 ms                  # full phi_e solves for volume.h5 (11 pictures); the electrodes do not need them
  rtol: 1e-4                # of those pictures: 1.2e-4 of the field's peak at most (measured against 1e-10),
                            # 30x finer than a 256-colour map resolves (docs/performance.md, EMG)
  petsc: -mg_levels_ksp_type richardson -mg_levels_pc_type sor -pc_gamg_coarse_eq_limit 1000
                            # GAMG with SOR smoothing on 2 levels for this small mesh (pictures and lead
                            # fields): half the GMRES iterations, 30 % fewer flops, 70 % fewer messages
tissue:
  layers:
    - name: fat
      thickness: 2 mm
      elements: 1
      conductivity: 0.4 mS/cm
cell:
  model: hodgkin_huxley_1952   # --set cell.model=shorten_2007 for skeletal muscle (docs/cell.md)
fiber:
  conductivity: 3.828 mS/cm
  surface_to_volume: 500 1/cm
  splitting: strang
  dt_0d: 1.5 us
  dt_1d: 1 us
  dt_splitting: 3 us
  probes:
    - {i: 6, j: 6, position: 0.5}
    - {i: 6, j: 6, position: 1.0}
motor_units:
  enabled: true
  count: 30
  seed: 7
  size_ratio: 10
  excitation:
    - {time: 0 ms, level: 0 %}
    - {time: 50 ms, level: 100 %}
electrodes:                 # sampled from lead fields every electrodes.interval: by default 48 us
  rtol: 1e-7                # (20.8 kHz, the longest whole number of 3 us splitting steps within 50 us);
                            # lead-field solves to 1e-7: samples within 3.5e-7 of the peak of the full
                            # solve's (measured; tests/system/emg asks for 1e-6)
  needles:
    - name: tip             # intramuscular, beside the innervation zone
      position: [0.05 cm, 0.05 cm, 1.3 cm]
  grids:
    - name: top             # HD-EMG on the skin side of the fat layer (y = 0.18 + 0.2 cm)
      face: y+
      rows: 8               # along the fibers
      columns: 3
      spacing: 2 mm
      centre: [0 cm, 1 cm]
      montage: bipolar
