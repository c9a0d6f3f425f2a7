# A fiber-heavy run for the memory test: 31 x 31 fibers of 1480 nodes (1.4 M fiber nodes), one step.
simulation:
  end_time: 0.003 ms
output:
  interval: 0.003 ms
geometry:
  shape: spindle
  length: 14.8 cm
  radius_max: 1 cm
  radius_end: 0.5 cm
fibers:
  count_x: 31
  count_y: 31
  elements: 1479
volume:
  stride_across: 3
  stride_along: 3
fiber:
  splitting: strang
  dt_0d: 1.5 us
  dt_1d: 1 us
  dt_splitting: 3 us
