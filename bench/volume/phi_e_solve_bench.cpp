// Iterations and time per phi_e solve against 3D DOFs, for each preconditioner
// configuration. A cuboid muscle (1 x 1 x 4 cm, cubic elements, one fat layer) with default
// conductivities; Vm a pulse travelling along z, advanced by volume.dt = 0.5 ms between
// solves (the app's use: each solve starts from the previous phi_e). Prints the first solve
// (preconditioner set up) and the mean of the following ones; the baseline is the smallest
// size of the same configuration (time per DOF relative to it).
//   bench_phi_e [max elements across, default 32]
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "muscle_emg/volume/extracellular_potential.hpp"
#include "muscle_emg/volume/potential_flow.hpp"

using namespace muscle_emg;

namespace {

struct Result {
  PetscInt dofs;
  double flow_seconds, setup_seconds, first_seconds, solve_seconds, iterations;
};

Result run(int elements, const std::string& preconditioner, const std::string& options) {
  MeshParameters p;
  p.geometry.shape = Shape::cuboid;
  p.geometry.length = 4.0;
  p.geometry.width = p.geometry.height = 1.0;
  p.stride_across = p.stride_along = 1;
  p.fibers_x = p.fibers_y = elements + 1;
  p.fiber_elements = 4 * elements;
  p.layers.push_back({"fat", 1.0 / elements, 1, 0.4});
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const PotentialFlow flow(mesh);
  const auto t_flow = clock::now();
  VolumeParameters v;
  v.solver.preconditioner = preconditioner;
  v.solver.petsc_options = options;
  v.solver.prefix = "bench_" + std::to_string(elements) + "_" + preconditioner + "_" +
                    std::to_string(std::hash<std::string>{}(options) % 1000) + "_";
  ExtracellularPotential phi(mesh, v, flow.directions());
  const auto t1 = clock::now();
  PetscVec vm;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), vm.out()));
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(mesh.volume_dm(), &coordinates));
  auto set_vm = [&](double t) {
    VecReadView c(coordinates);
    VecWriteView w(vm);
    for (PetscInt n = 0; n < w.size(); ++n) {
      const double d = (c[3 * n + 2] - 1.0 - 0.4 * t) / 0.2;  // 4 m/s, 2 mm wide
      w[n] = -75.0 + 100.0 * std::exp(-d * d);
    }
  };
  set_vm(0.0);
  const auto t2 = clock::now();
  phi.solve(vm);
  const auto t3 = clock::now();
  const int repeats = 5;
  long iterations = 0;
  for (int r = 1; r <= repeats; ++r) {
    set_vm(0.5 * r);
    iterations += phi.solve(vm);
  }
  const auto t4 = clock::now();
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  PetscInt M = 0, N = 0, P = 0;
  MUSCLE_EMG_PETSC(DMDAGetInfo(mesh.volume_dm(), nullptr, &M, &N, &P, nullptr, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr, nullptr, nullptr));
  return {M * N * P,       seconds(t0, t_flow),       seconds(t_flow, t1),
          seconds(t2, t3), seconds(t3, t4) / repeats, static_cast<double>(iterations) / repeats};
}

}  // namespace

int main(int argc, char** argv) {
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  {
    int ranks = 0;
    MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
    const int largest = argc > 1 ? std::atoi(argv[1]) : 32;
    const std::vector<std::pair<std::string, std::string>> configurations = {
        {"hypre", ""},
        {"hypre",
         "-pc_hypre_boomeramg_coarsen_type HMIS -pc_hypre_boomeramg_interp_type ext+i "
         "-pc_hypre_boomeramg_strong_threshold 0.5 -pc_hypre_boomeramg_P_max 4 "
         "-pc_hypre_boomeramg_agg_nl 1"},
        {"gamg", "-pc_gamg_square_graph 1"},
        {"gamg", "-pc_gamg_threshold 0.02 -pc_gamg_agg_nsmooths 1"},
        {"gamg", ""},
    };
    PetscPrintf(PETSC_COMM_WORLD,
                "phi_e solve, GMRES rtol 1e-8, %d rank(s), sizes up to %d elements across\n", ranks, largest);
    for (const auto& [pc, options] : configurations) {
      PetscPrintf(PETSC_COMM_WORLD, "\n%s %s\n", pc.c_str(),
                  options.empty() ? "(muscle-emg defaults; gamg: -pc_gamg_square_graph 0)" : options.c_str());
      PetscPrintf(PETSC_COMM_WORLD, "%9s %8s %9s %8s %10s %10s %12s %10s\n", "3D DOFs", "flow s",
                  "assemble s", "first s", "solve s", "iterations", "us per DOF", "vs first");
      double baseline = 0.0;
      for (int e : {8, 12, 16, 24, 32, 40, 48}) {
        if (e > largest) break;
        const Result r = run(e, pc, options);
        const double per_dof = 1e6 * r.solve_seconds / static_cast<double>(r.dofs);
        if (baseline == 0.0) baseline = per_dof;
        PetscPrintf(PETSC_COMM_WORLD, "%9d %8.3f %10.3f %8.3f %10.4f %10.1f %12.3f %9.2fx\n",
                    static_cast<int>(r.dofs), r.flow_seconds, r.setup_seconds, r.first_seconds,
                    r.solve_seconds, r.iterations, per_dof, per_dof / baseline);
      }
    }
  }
  PetscFinalize();
  return 0;
}
