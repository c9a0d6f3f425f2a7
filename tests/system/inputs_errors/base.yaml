# The corpus' base: a scenario small enough to run in a second, so that a bad input that gets
# past validation is seen running (writing output) rather than timing out.
simulation:
  end_time: 0.06 ms
output:
  interval: 0.03 ms
geometry:
  length: 0.3 cm
  width: 0.1 cm
  height: 0.1 cm
fibers:
  count_x: 4
  count_y: 4
  elements: 30
volume:
  dt: 0.03 ms
