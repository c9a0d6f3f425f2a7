#pragma once
/// @file
/// The command line: `muscle-emg SCENARIO.yaml [--set key.path=value ...] [--output DIR]
/// [--dry-run [--ranks N]] [--restart DIR] [--overwrite] [--single-cell]`, plus `--help`, `--version` and
/// `--scenario-reference`.

#include <string>
#include <vector>

namespace muscle_emg {

struct CommandLine {
  std::string scenario_file;
  std::vector<std::string> overrides;  ///< "key.path=value", in order
  std::string output_dir;              ///< empty: the scenario's output.directory
  std::string restart_dir;             ///< --restart DIR: continue the run in DIR from its checkpoint
  bool overwrite = false;              ///< --overwrite: replace an earlier run's output directory
  bool dry_run = false;
  bool single_cell = false;  ///< --single-cell: one cell of the scenario's model into DIR/cell.csv
  int dry_run_ranks = 0;     ///< --ranks N with --dry-run: size a job of N ranks (0: this job's)
  bool exit_now = false;     ///< --help, --version, --scenario-reference: done after printing (exit 0)

  /// Parses argv; prints help/version/reference itself (rank 0). Throws InputError on misuse.
  static CommandLine parse(int argc, char** argv);
};

}  // namespace muscle_emg
