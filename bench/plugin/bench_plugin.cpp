// bench_plugin CACHE [SOURCE HASH]: one start-up's cost of a user's cell model: loads the toy
// kernel of tests/data/cell (or the generated SOURCE whose table carries source_hash HASH) through the plugin
// cache in CACHE (compiling it when the cache lacks it) and prints the time (the slowest rank's) and whether
// it compiled. bench/plugin/run runs it into a fresh cache (the first run) and again (later runs) and prints
// the ratio.
#include <mpi.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../../tests/support/toy_cell_kernel.hpp"
#include "muscle_emg/cell/cell_kernel_plugin.hpp"

namespace {

double slowest(double seconds) {
  MPI_Allreduce(MPI_IN_PLACE, &seconds, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_plugin CACHE_FOLDER [SOURCE HASH] (bench/plugin/run compares the runs)\n");
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // A generated source and its content hash instead of the toy kernel, when given.
  std::string source, hash = "bench", name = "fitzhugh_nagumo";
  if (argc >= 4) {
    std::ifstream in(argv[2]);
    std::ostringstream text;
    text << in.rdbuf();
    source = text.str();
    hash = argv[3];
    name = std::filesystem::path(argv[2]).stem().string();
  } else {
    source = muscle_emg::test::toy_cell_kernel_source(MUSCLE_EMG_SOURCE_DIR, hash);
  }

  muscle_emg::CellKernelPluginOptions options;
  options.name = name;
  options.cache = argv[1];
  muscle_emg::CellKernelPluginInfo info;
  const double start = MPI_Wtime();
  muscle_emg::load_cell_kernel_plugin(source, hash, MPI_COMM_WORLD, options, &info);
  const double seconds = slowest(MPI_Wtime() - start);
  if (rank == 0)
    std::printf("ranks %d compiled %s load_seconds %.6f compile_seconds %.6f source_bytes %zu\n", size,
                info.compiled ? "yes" : "no", seconds, info.compile_seconds, source.size());
  MPI_Finalize();
  return 0;
}
