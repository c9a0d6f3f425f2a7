# Maier et al. 2019, Table 1, row 10: 273,529 fibers (523 x 523) of 1,480 nodes (1,479
# elements of 100 um) in a biceps-sized spindle, 1 ms with the paper's time steps, on 27,744 ranks
# at 24 per node (HazelHen), decomposed 34 x 34 x 24 (x * y * z, z along the fibers).
# Size it without running (no file needed; a mesh file of it: scripts/make_mesh, docs/meshes.md):
#   build/bin/muscle-emg inputs/paper/row10_273529_fibers.yaml --dry-run --ranks 27744
simulation:
  end_time: 1 ms
output:
  interval: 1 ms
  directory: output/paper/row10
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
  stride_across: 3          # 3 x 3 fibers per 3D element across,
  stride_along: 3           # 3 fiber elements per 3D element along (the paper's section 5)
fiber:
  splitting: strang         # the paper's steps: Heun 0D 1.5 us, Crank-Nicolson 1D 1 us, Strang 3 us
  dt_0d: 1.5 us
  dt_1d: 1 us
  dt_splitting: 3 us
parallel:
  ranks_per_node: 24
