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
  dt: 0.1 ms               # a phi_e solve and EMG sample every 0.1 ms (10 kHz)
tissue:
  layers:
    - name: fat
      thickness: 2 mm
      elements: 2
      conductivity: 0.4 mS/cm
electrodes:
  needles:
    - name: tip
      position: [0.05 cm, 0.05 cm, 1.3 cm]
  grids:
    - name: top             # HD-EMG on the skin side of the fat layer (y = 0.15 + 0.2 cm)
      face: y+
      rows: 8               # along the fibers
      columns: 3
      spacing: 2 mm
      centre: [0 cm, 1 cm]
      montage: bipolar
