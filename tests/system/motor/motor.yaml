# A small muscle with a 30-MU pool under a ramp of excitation. The fibers are coarse (7 nodes)
# and take long steps, so that 300 ms of physics stay cheap: the test is about the ground truth.
simulation: {end_time: 300 ms}
output: {interval: 50 ms, fibers: false, volume: false}
geometry: {length: 2 cm, width: 0.5 cm, height: 0.5 cm}
fibers: {count_x: 13, count_y: 13, elements: 6}
fiber: {dt_0d: 0.01 ms, dt_1d: 0.02 ms, dt_splitting: 0.02 ms}
motor_units:
  enabled: true
  count: 30
  seed: 3
  excitation:
    - {time: 0 ms, level: 0 %}
    - {time: 150 ms, level: 70 %}
    - {time: 250 ms, level: 70 %}
    - {time: 300 ms, level: 20 %}
