#include "muscle_emg/app/command_line.hpp"

#include <mpi.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "muscle_emg/app/scenario_keys.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

CommandLine CommandLine::parse(int argc, char** argv) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  CommandLine cl;
  CLI::App app{
      "muscle-emg: simulates the electrical activation of a skeletal muscle and its EMG.\n"
      "Run under mpirun or srun; every setting is in the YAML scenario (docs/scenario.md).",
      "muscle-emg"};
  bool version = false;
  bool reference = false;
  app.add_option("scenario", cl.scenario_file, "The scenario (YAML) to run");
  app.add_option("--set", cl.overrides, "Override a scenario key: --set key.path=value (repeatable)")
      ->type_name("KEY=VALUE");
  app.add_option("--output", cl.output_dir, "Output directory (default: the scenario's output.directory)")
      ->type_name("DIR");
  app.add_option(
         "--restart", cl.restart_dir,
         "Continue the run whose output directory is DIR from its newest checkpoint, appending to its output")
      ->type_name("DIR");
  app.add_flag("--overwrite", cl.overwrite, "Replace the output of an earlier run in the output directory");
  app.add_flag("--dry-run", cl.dry_run,
               "Validate, print the decomposition, DOF counts and memory per rank, and exit");
  app.add_flag(
      "--single-cell", cl.single_cell,
      "Run one cell of the scenario's cell model (cell.integrator, fiber.dt_0d, the first fiber.stimuli "
      "entry, simulation.end_time) and write DIR/cell.csv and its plot");
  app.add_option("--ranks", cl.dry_run_ranks, "With --dry-run: size the job for N ranks instead")
      ->check(CLI::Range(1, 10000000));
  app.add_flag("--version", version, "Print the version and exit");
  app.add_flag("--scenario-reference", reference,
               "Print the table of every scenario key (markdown, as in docs/scenario.md) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    if (rank == 0) std::cout << app.help();
    cl.exit_now = true;
    return cl;
  } catch (const CLI::ParseError& e) {
    throw InputError(std::string("command line: ") + e.what() + " (see muscle-emg --help)");
  }
  if (version) {
    if (rank == 0) std::cout << "muscle-emg " << MUSCLE_EMG_VERSION << '\n';
    cl.exit_now = true;
  } else if (reference) {
    if (rank == 0) std::cout << scenario_registry().markdown_reference();
    cl.exit_now = true;
  } else if (cl.scenario_file.empty()) {
    throw InputError("command line: no scenario given (expected muscle-emg SCENARIO.yaml; see --help)");
  }
  if (cl.dry_run_ranks > 0 && !cl.dry_run) throw InputError("command line: --ranks needs --dry-run");
  if (cl.single_cell && (cl.dry_run || !cl.restart_dir.empty()))
    throw InputError(
        "command line: --single-cell runs one cell (expected no --dry-run or --restart with it)");
  if (!cl.restart_dir.empty() && cl.overwrite) {
    throw InputError(
        "command line: --restart continues a run and --overwrite replaces it (expected one of them)");
  }
  if (!cl.restart_dir.empty() && !cl.output_dir.empty() && cl.output_dir != cl.restart_dir) {
    throw InputError("command line: --restart " + cl.restart_dir + " writes into " + cl.restart_dir +
                     " (expected no --output, or the same directory)");
  }
  return cl;
}

}  // namespace muscle_emg
