# 100 motor units under a ramp-plateau-ramp of excitation (Fuglevand 1993 recruitment and rate
# coding): the ground truth (motor_units.h5, firings.csv) beside the EMG. A study, not a smoke
# run: with the full fiber physics 1.5 s of a 13 x 13 fiber muscle is a long job.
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
