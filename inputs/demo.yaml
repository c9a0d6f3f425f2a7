# A small cuboid muscle that runs on 2 ranks in seconds: the default of ./scripts/demo.
simulation:
  end_time: 2 ms
output:
  interval: 0.1 ms
  directory: output/demo
geometry:
  shape: cuboid
  length: 2 cm
  width: 0.3 cm
  height: 0.3 cm
fibers:
  count_x: 7
  count_y: 7
  elements: 201
volume:
  stride_across: 3
  stride_along: 3
tissue:
  layers:
    - name: fat
      thickness: 2 mm
      elements: 2
      conductivity: 0.4 mS/cm
