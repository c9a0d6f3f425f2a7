# A small muscle with a 30-MU pool under a ramp of excitation (ground truth only: no fields).
simulation: {end_time: 600 ms}
output: {interval: 100 ms, fibers: false, volume: false}
geometry: {length: 2 cm, width: 0.5 cm, height: 0.5 cm}
fibers: {count_x: 31, count_y: 31, elements: 60}
motor_units:
  enabled: true
  count: 30
  seed: 3
  excitation:
    - {time: 0 ms, level: 0 %}
    - {time: 300 ms, level: 70 %}
    - {time: 500 ms, level: 70 %}
    - {time: 600 ms, level: 20 %}
