# A small bent spindle (tests/system/mesh): 7 x 7 fibers of 2 cm, an S-bend of 2 mm, a fat layer.
simulation:
  end_time: 1 ms
output:
  interval: 0.5 ms
geometry:
  shape: spindle
  length: 2 cm
  radius_max: 3 mm
  radius_end: 1 mm
  bend: 2 mm
fibers:
  count_x: 7
  count_y: 7
  elements: 48
volume:
  stride_across: 3
  stride_along: 3
fiber:
  stimuli:
    - {times: [0 ms], position: 0.5, length: 0.5 mm, amplitude: 2000 uA/cm^2, duration: 0.2 ms}
electrodes:
  needles:
    - {name: tip, position: [0 cm, 0.05 cm, 1.2 cm]}
