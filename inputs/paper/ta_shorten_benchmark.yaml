# The paper's serial benchmark (Maier et al. 2019, section 4.1): the tibialis-anterior run of
# Heidlauf and Röhrle, 2700 fibers x 50 instances of the Shorten model over 0.2 ms, electrophysiology
# only (0D + 1D), one process. OpenCMISS Iron: 3 h; opendihu: 4 min 40 s on one Xeon E7-8880 v3 core,
# 80 s on one i5-6300U laptop core. As they did, a cuboid (the geometry does not change the work).
#
#   build/bin/muscle-emg inputs/paper/ta_shorten_benchmark.yaml --output output/ta_benchmark
#
# Figures of this machine beside the paper's: docs/performance.md ("The paper's serial benchmark").
# - Model: the slow-twitch variant (new_slow_TK_2014_12_08.cellml, 57 states), what opendihu and
#   OpenCMISS ran.
# - Heun step 0.5 us: the paper's 1.49 us diverges for this model before any stimulus (its SR
#   calcium mode at rest is about -1929 per ms; docs/cell.md), and steps above 0.75 us diverge
#   during the calcium transient.
# - Strang splitting with the paper's 1D step of 1 us (Crank-Nicolson); a splitting step of 2 us,
#   the nearest to the paper's 3 us that divides 0.2 ms into whole steps.
# - Every fiber stimulated once at its centre at t = 0; output at the start and the end only.
simulation:
  end_time: 0.2 ms
output:
  interval: 0.2 ms
  directory: output/ta_benchmark
  volume: false
geometry:
  shape: cuboid
  length: 0.49 cm           # 49 elements of 100 um
  width: 0.53 cm
  height: 0.49 cm
fibers:
  count_x: 54               # 54 x 50 = 2700 fibers
  count_y: 50
  elements: 49              # 50 nodes: the paper's 50 Shorten instances per fiber
volume:
  stride_across: 1
  stride_along: 1
  dt: 0 ms                  # no phi_e: electrophysiology of the fibers only
cell:
  model: shorten_2007_slow_twitch
fiber:
  splitting: strang
  dt_0d: 0.5 us
  dt_1d: 1 us
  dt_splitting: 2 us
  stimuli:
    - times: [0 ms]         # every fiber (fibers: [] is all of them), at its centre
      position: 0.5
      amplitude: 3000 uA/cm^2 # 2.5 times this model's threshold for the pulse at 100 um elements (1.2e3)
      duration: 0.1 ms
      length: 0.03 cm
parallel:
  px: 1
  py: 1
  pz: 1
