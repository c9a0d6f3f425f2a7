# Sourced by corpus.sh in its work directory: the scenario files of the corpus' cases that
# cannot be written as --set overrides of base.yaml (list items, whole files).
with() { cat base.yaml > "$1"; printf "$2" >> "$1"; }
mkdir -p a_directory
: > empty.yaml
printf '# only a comment\n\n' > comments.yaml
cat base.yaml > two_docs.yaml; printf -- '---\nsimulation:\n  end_time: 5 ms\n' >> two_docs.yaml
printf 'just a sentence\n' > scalar.yaml
printf -- '- a\n- b\n' > list.yaml
printf 'geometry:\n  length: [1, 2\n' > syntax.yaml
printf 'geometry:\n  length: 1 cm\ngeometry:\n  width: 1 cm\n' > twice.yaml
with stim_amp_inf.yaml 'fiber:\n  stimuli:\n    - {times: [0], amplitude: .inf}\n'
with stim_times_big.yaml 'fiber:\n  stimuli:\n    - {times: [1e300 ms]}\n'
with stim_duration_big.yaml 'fiber:\n  stimuli:\n    - {times: [0], duration: 1e300 ms}\n'
with stim_nodes_wrap.yaml 'fiber:\n  stimuli:\n    - {times: [0], nodes: 4294967297}\n'
with stim_fiber_wrap.yaml 'fiber:\n  stimuli:\n    - {times: [0], fibers: [4294967296, 0]}\n'
with stim_typo.yaml 'fiber:\n  stimuli:\n    - {times: [0], amplitud: 100}\n'
with stim_position_pct.yaml 'fiber:\n  stimuli:\n    - {times: [0], position: 50}\n'
with probe_wrap.yaml 'fiber:\n  probes:\n    - {i: 4294967296, j: 0}\n'
with layer_typo.yaml 'tissue:\n  layers:\n    - {name: fat, thikness: 1 mm}\n'
with layer_elements_wrap.yaml 'tissue:\n  layers:\n    - {name: fat, thickness: 1 mm, elements: 4294967297}\n'
with layer_elements_big.yaml 'tissue:\n  layers:\n    - {name: fat, thickness: 1 mm, elements: 100000}\n'
with layer_thick_big.yaml 'tissue:\n  layers:\n    - {name: fat, thickness: 1e10 cm}\n'
with layer_sigma_inf.yaml 'tissue:\n  layers:\n    - {name: fat, thickness: 1 mm, conductivity: .inf}\n'
with needle_inf.yaml 'electrodes:\n  needles:\n    - {name: n, position: [0.01 cm, .inf, 0.1 cm]}\n'
with needle_nan.yaml 'electrodes:\n  needles:\n    - {name: n, position: [.nan, 0.01, 0.1]}\n'
with grid_huge.yaml 'electrodes:\n  grids:\n    - {name: g, rows: 100000, columns: 100000, spacing: 1 um}\n'
with grid_wrap.yaml 'electrodes:\n  grids:\n    - {name: g, rows: 4294967298, columns: 1, spacing: 0.01 mm}\n'
with grid_typo.yaml 'electrodes:\n  grids:\n    - {name: g, colums: 2}\n'
with grid_spacing_inf.yaml 'electrodes:\n  grids:\n    - {name: g, spacing: .inf}\n'
with excitation_pct.yaml 'motor_units:\n  enabled: true\n  count: 3\n  excitation:\n    - {time: 0 ms, level: 30}\n'
with excitation_time_inf.yaml 'motor_units:\n  enabled: true\n  count: 3\n  excitation:\n    - {time: .inf, level: 0.3}\n'
with excitation_typo.yaml 'motor_units:\n  enabled: true\n  count: 3\n  excitation:\n    - {tme: 0 ms, level: 0.3}\n'
mu() { with "$1" "motor_units:\n  enabled: true\n  count: 3\n  excitation:\n    - {time: 0 ms, level: 0.5}\n$2"; }
mu mu_csv_missing.yaml '  firings:\n    source: csv\n    file: no_such_firings.csv\n'
mu mu_table_missing.yaml '  firings:\n    source: table\n    file: no_such_table.txt\n'
mu mu_csv_dir.yaml '  firings:\n    source: csv\n    file: a_directory\n'
printf 'mu,time\n0,abc\n' > bad_firings.csv
mu mu_csv_bad.yaml '  firings:\n    source: csv\n    file: bad_firings.csv\n'
printf '7,0.01\n' > unit_firings.csv
mu mu_csv_unit.yaml '  firings:\n    source: csv\n    file: unit_firings.csv\n'
: > empty_firings.csv
mu mu_csv_empty.yaml '  firings:\n    source: csv\n    file: empty_firings.csv\n'
mu mu_table_interval.yaml '  firings:\n    source: table\n    file: table.txt\n    table_interval: 1e-300 ms\n'
printf '1 0 0\n0 1 0\n' > table.txt
mu mu_distribution_missing.yaml '  fiber_distribution: no_such_distribution.txt\n'
printf 'x y z\n' > bad_distribution.txt
mu mu_distribution_bad.yaml '  fiber_distribution: bad_distribution.txt\n'
mu mu_size_ratio.yaml '  size_ratio: 1e30\n'
mu mu_size_basis.yaml '  size_basis: 1e30\n'
mu mu_centre_pct.yaml '  innervation:\n    centre: 50\n'
mu mu_amp_inf.yaml '  stimulus:\n    amplitude: .inf\n'
with layer_sigma_tiny.yaml 'tissue:\n  layers:\n    - {name: fat, thickness: 1 mm, conductivity: 1e-6}\n'
with layer_no_name.yaml 'tissue:\n  layers:\n    - {thickness: 1 mm}\n'
with stim_no_times.yaml 'fiber:\n  stimuli:\n    - {position: 0.5}\n'
with stim_odd_fibers.yaml 'fiber:\n  stimuli:\n    - {times: [0], fibers: [1, 2, 3]}\n'
with needle_two.yaml 'electrodes:\n  needles:\n    - {name: n, position: [0.01 cm, 0.02 cm]}\n'
with grid_centre_three.yaml 'electrodes:\n  grids:\n    - {name: g, centre: [0, 0.1 cm, 0.2 cm]}\n'
with excitation_backwards.yaml 'motor_units:\n  enabled: true\n  count: 3\n  excitation:\n    - {time: 5 ms, level: 0.3}\n    - {time: 1 ms, level: 0.5}\n'
mu mu_both_sizes.yaml '  size_ratio: 10\n  size_basis: 1.02\n'
mu mu_basis_big.yaml '  size_basis: 1.5\n'
mu mu_spread.yaml '  innervation:\n    centre: 0.95\n    spread: 0.2\n'
mu mu_rates.yaml '  recruitment:\n    peak_rate_difference: 30 Hz\n'
: > empty_table.txt
mu mu_table_empty.yaml '  firings:\n    source: table\n    file: empty_table.txt\n'
ln -sfn mesh_loop_b.h5 mesh_loop_a.h5 && ln -sfn mesh_loop_a.h5 mesh_loop_b.h5
