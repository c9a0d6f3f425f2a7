# The paper's largest run (Maier et al. 2019, table 1): 273,529 fibers (523 x 523) of 1480
# nodes in a biceps-sized spindle, on 27,744 ranks at 24 per node (34 x 34 x 24).
# Size it on a laptop without running:
#   build/bin/muscle-emg inputs/biceps_paper.yaml --dry-run --ranks 27744
simulation:
  end_time: 1 ms
output:
  interval: 1 ms
  directory: output/biceps_paper
geometry:
  shape: spindle
  length: 14.8 cm
  radius_max: 2.0 cm
  radius_end: 0.5 cm
fibers:
  count_x: 523
  count_y: 523
  elements: 1479
volume:
  stride_across: 3
  stride_along: 3
parallel:
  ranks_per_node: 24
