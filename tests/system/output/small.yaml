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
volume:
  dt: 0.125 ms
  rtol: 1e-11            # phi_e equal on 1 and 2 ranks to the comparison's 1e-6 mV
electrodes:
  needles:
    - {name: tip, position: [0.05 cm, 0.02 cm, 0.5 cm]}
  grids:
    - {name: top, face: y+, rows: 3, columns: 2, spacing: 1 mm, centre: [0 cm, 0.6 cm]}
