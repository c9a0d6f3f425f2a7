# 100 motor units under a ramp-plateau-ramp of excitation (Fuglevand 1993 recruitment and rate
# coding): the ground truth (motor_units.h5, firings.csv) beside the EMG. A study, not a smoke
# run: with the full fiber physics 1.5 s of a 13 x 13 fiber muscle is a long job. The EMG: a
# needle in the belly and an 8 x 3 HD-EMG grid on the skin over fat, sampled at 10 kHz from
# lead fields; phi_e pictures in volume.h5 every 10 ms. At start run.log says how many units
# got fibers and how many the ramp recruits (13 x 13 fibers cannot give 100 units a fiber each).
simulation:
  end_time: 1.5 s
output:
  interval: 1 ms
  directory: output/motor_units_ramp
geometry:
  shape: spindle
  length: 6 cm
  radius_max: 0.6 cm
  radius_end: 0.3 cm
fibers:
  count_x: 13
  count_y: 13
  elements: 600
volume:
  dt: 10 ms                 # phi_e pictures only; the electrodes come from lead fields
tissue:
  layers:
    - {name: fat, thickness: 3 mm, elements: 1, conductivity: 0.4 mS/cm}
    - {name: skin, thickness: 1 mm, elements: 1, conductivity: 1 mS/cm}
electrodes:
  interval: 99 us           # 10.1 kHz (33 splitting steps)
  needles:
    - name: belly
      position: [0.1 cm, 0.2 cm, 3.3 cm]
  grids:
    - name: skin
      face: y+
      rows: 8
      columns: 3
      spacing: 5 mm
      centre: [0 cm, 3 cm]
      montage: bipolar
motor_units:
  enabled: true
  count: 100
  seed: 1
  size_ratio: 10
  excitation:
    - {time: 0 ms, level: 0 %}
    - {time: 600 ms, level: 40 %}
    - {time: 1100 ms, level: 40 %}
    - {time: 1500 ms, level: 0 %}
  innervation:
    spread: 10 %
  stimulus:
    kind: current
    amplitude: 400 uA/cm^2
    duration: 0.1 ms
