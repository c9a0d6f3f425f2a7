# A small cuboid muscle that runs on 2 ranks in seconds: the default of ./scripts/demo.
# The model's defaults (Am 500 1/cm, Cm 1 uF/cm^2, sigma_eff 3.828 mS/cm, 6.3 degC) with
# 100 um fiber elements; every fiber is stimulated at its innervation zone (the middle), and
# the action potentials travel from there to both ends (about 1.4 m/s) within 6.5 ms.
simulation:
  end_time: 6.5 ms
output:
  interval: 0.1 ms
  directory: output/demo
geometry:
  shape: cuboid
  length: 2.01 cm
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
cell:
  temperature: 6.3 degC
fiber:
  conductivity: 3.828 mS/cm
  surface_to_volume: 500 1/cm
  splitting: strang
  dt_0d: 1.5 us
  dt_1d: 1 us
  dt_splitting: 3 us
  stimuli:
    - times: [0.3 ms]
      position: 0.5
      nodes: 11
      kind: current
      amplitude: 200 uA/cm^2
      duration: 0.25 ms
  probes:
    - {i: 3, j: 3, position: 0.5}
    - {i: 3, j: 3, position: 0.75}
    - {i: 3, j: 3, position: 1.0}
