# A small spindle with a fat layer and a split that cuts every direction on 2 ranks.
simulation:
  end_time: 0.5 ms
output:
  interval: 0.25 ms
geometry:
  shape: spindle
  length: 1.2 cm
  radius_max: 0.3 cm
  radius_end: 0.1 cm
fibers:
  count_x: 7
  count_y: 10
  elements: 120
tissue:
  layers:
    - {name: fat, thickness: 1 mm, elements: 1, conductivity: 0.4 mS/cm}
