// Fiber benchmark (figures printed, never asserted). Modes:
//   bench_fiber                      node-steps per second per core: 0D alone, 1D alone (thomas,
//                                    petsc_cg) and a full Strang step on 10 fibers x 1481 nodes at
//                                    the paper's steps, each against a plain scalar build of the
//                                    same kernels run in this process (ratio); PETSc's per-solve
//                                    overhead; ns per node per Heun step with the 1D cost; bytes.
//   bench_fiber cv H DT0 DT1 DTS     conduction velocity [m/s] of one fiber (4 cm, elements of H cm,
//                                    stimulated at its left end; Vm crossing -25 mV at 1.5 and 3 cm)
//   bench_fiber run DT0 DT1 DTS MS   wall seconds per simulated ms on 10 fibers x 1481 nodes
//   mpirun -n P bench_fiber split    the 1D CN step on 10 fibers x 1481 nodes split along z over
//                                    P ranks (thomas: partition method; petsc_cg), per step
//   bench_fiber reduced              the partition method's reduced system alone, one rank's share of
//                                    row 10 (16 x 16 fibers of 1481 nodes, CN 1 us) at pz = 2, 6,
//                                    12, 24: the O(pz) block LU (PartitionReducedSystem) against the
//                                    dense LU of 2 pz unknowns it replaced (tests/unit/fiber/
//                                    partition_reference.hpp), same right-hand sides, side by side
// Steps in ms. Model defaults: Am 500 1/cm, Cm 1, sigma_eff 3.828 mS/cm, 6.3 degC, h 100 um.
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "../../tests/unit/fiber/partition_reference.hpp"
#include "../../tests/unit/fiber/stimulated_fibers.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "scalar_baseline.hpp"

using namespace muscle_emg;

namespace {

constexpr PetscInt fibers = 10, nodes = 1481;
constexpr double h = 0.01;  // [cm]

// Best of 3 rounds of seconds per call (each round repeats `call` for at least 0.2 s).
double seconds_per_call(
    const std::function<void()>& call, const std::function<void()>& reset = [] {}) {
  double best = 1e30;
  for (int round = 0; round < 3; ++round) {
    reset();
    long calls = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    do {
      call();
      ++calls;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (elapsed < 0.2);
    best = std::min(best, elapsed / static_cast<double>(calls));
  }
  return best;
}

using Fiber = test::StimulatedFibers;

Fiber make(PetscInt fx, PetscInt nz, double hh, const SplittingParameters& s, double position,
           MonodomainParameters::Solver solver = MonodomainParameters::Solver::thomas) {
  StimuliParameters stimuli;
  StimulusSpec spec;
  spec.times = {0.0};
  spec.position = position;
  // An odd number of whole elements, about 1 mm (11 nodes at 100 um), at least 3.
  const auto nodes = std::max<PetscInt>(3, static_cast<PetscInt>(std::lround(0.1 / hh)) | 1);
  spec.protocol = {StimulusProtocol::Kind::current, 200.0, 0.25, static_cast<double>(nodes) * hh};
  stimuli.stimuli.push_back(spec);
  MonodomainParameters d;
  d.solver = solver;
  return test::stimulated_fibers(PETSC_COMM_SELF, fx, 1, nz, hh, 1, HodgkinHuxleyParameters{}, d, s, stimuli);
}

SplittingParameters steps(double dt0, double dt1, double dts) {
  SplittingParameters s;
  s.dt_0d = dt0;
  s.dt_1d = dt1;
  s.dt_splitting = dts;
  s.blowup_check_steps = 1000000;
  return s;
}

double conduction_velocity(double hh, const SplittingParameters& s) {
  const auto elements = static_cast<PetscInt>(std::lround(4.0 / hh));
  Fiber f = make(1, elements + 1, hh, s, 0.0);
  const PetscInt k1 = std::lround(1.5 / hh), k2 = std::lround(3.0 / hh);
  double t1 = -1, t2 = -1, v1 = -75, v2 = -75;
  const double threshold = -25.0, dt = s.dt_splitting;
  while ((t1 < 0 || t2 < 0) && f.solver->time() < 30.0) {
    const double t = f.solver->time();
    f.solver->step();
    VecReadView v(f.solver->vm());
    if (!std::isfinite(v[k1])) return NAN;
    if (t1 < 0 && v[k1] >= threshold) t1 = t + dt * (threshold - v1) / (v[k1] - v1);
    if (t2 < 0 && v[k2] >= threshold) t2 = t + dt * (threshold - v2) / (v[k2] - v2);
    v1 = v[k1];
    v2 = v[k2];
  }
  return t2 > t1 && t1 > 0 ? 1.5 / (t2 - t1) * 10.0 : NAN;
}

void performance() {
  const auto n = static_cast<std::size_t>(fibers * nodes);
  std::printf("fiber benchmark: %d fibers x %d nodes = %zu nodes, one core\n", int(fibers), int(nodes), n);
  std::printf(
      "(baseline: plain scalar build of the same kernels, run here; ratio = baseline time / ours)\n\n");

  // ---- 0D alone
  HodgkinHuxley1952 cell{HodgkinHuxleyParameters{}};
  std::vector<double> vm(n), m(n), hg(n), ng(n);
  auto reset = [&] {
    for (std::size_t k = 0; k < n; ++k) {
      vm[k] = -80.0 + 110.0 * static_cast<double>(k % 97) / 96.0;
      const auto g = cell.gate_steady_state(vm[k]);
      m[k] = g[0];
      hg[k] = g[1];
      ng[k] = g[2];
    }
  };
  const double dt0 = 0.0015;
  const double t0d = seconds_per_call(
      [&] { cell.heun_step(dt0, n, vm.data(), m.data(), hg.data(), ng.data(), nullptr); }, reset);
  const double t0d_ref = seconds_per_call(
      [&] { cell.heun_step_reference(dt0, n, vm.data(), m.data(), hg.data(), ng.data(), nullptr); }, reset);
  std::printf(
      "0D Heun step        %8.2f ns/node  %10.3g node-steps/s   scalar %8.2f ns/node   ratio %5.1fx\n",
      1e9 * t0d / n, n / t0d, 1e9 * t0d_ref / n, t0d_ref / t0d);

  // ---- 1D alone (CN, 1 us)
  PetscDm dm = test::straight_fibers(PETSC_COMM_SELF, fibers, 1, nodes, h, 1);
  MonodomainParameters thomas, cg;
  cg.solver = MonodomainParameters::Solver::petsc_cg;
  Monodomain1D d_thomas(dm, thomas, 1.0, 0.001), d_cg(dm, cg, 1.0, 0.001);
  PetscVec v;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, v.out()));
  auto reset_v = [&] {
    VecWriteView w(v);
    for (PetscInt k = 0; k < w.size(); ++k)
      w[k] = -75.0 + 100.0 * std::exp(-std::pow((k / fibers - 740) / 30.0, 2));
  };
  const double t1d = seconds_per_call([&] { d_thomas.step(v); }, reset_v);
  const double t1d_cg = seconds_per_call([&] { d_cg.step(v); }, reset_v);
  std::vector<double> bd(n), bo(n), ao(n), inv(n), up(n), work(n), vs(n);
  const double c = 3.828 / 500.0;
  bench::scalar_coefficients(fibers, nodes, h, c, 0.001, 0.5, bd.data(), bo.data(), ao.data(), inv.data(),
                             up.data());
  auto reset_vs = [&] {
    for (std::size_t k = 0; k < n; ++k)
      vs[k] = -75.0 + 100.0 * std::exp(-std::pow((double(k / fibers) - 740) / 30.0, 2));
  };
  const double t1d_ref = seconds_per_call(
      [&] {
        bench::scalar_theta_step(fibers, nodes, bd.data(), bo.data(), ao.data(), inv.data(), up.data(),
                                 work.data(), vs.data());
      },
      reset_vs);
  std::printf(
      "1D CN step thomas   %8.2f ns/node  %10.3g node-steps/s   scalar %8.2f ns/node   ratio %5.1fx\n",
      1e9 * t1d / n, n / t1d, 1e9 * t1d_ref / n, t1d_ref / t1d);
  std::printf(
      "1D CN step petsc_cg %8.2f ns/node  %10.3g node-steps/s   (%ld iteration/solve; %.1fx the thomas "
      "time)\n",
      1e9 * t1d_cg / n, n / t1d_cg, long(d_cg.last_iterations()), t1d_cg / t1d);
  // PETSc's fixed cost per solve: the same on one fiber of 11 nodes.
  PetscDm tiny = test::straight_fibers(PETSC_COMM_SELF, 1, 1, 11, h, 1);
  Monodomain1D tiny_thomas(tiny, thomas, 1.0, 0.001), tiny_cg(tiny, cg, 1.0, 0.001);
  PetscVec tv;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(tiny, tv.out()));
  MUSCLE_EMG_PETSC(VecSet(tv, -75.0));
  const double tt = seconds_per_call([&] { tiny_thomas.step(tv); });
  const double tc = seconds_per_call([&] { tiny_cg.step(tv); });
  std::printf("per-solve overhead  petsc_cg %.2f us, thomas %.3f us (1 fiber x 11 nodes)\n\n", 1e6 * tc,
              1e6 * tt);

  // ---- full Strang step at the paper's steps: Heun 1.5 us, CN 1 us, splitting 3 us
  Fiber f = make(fibers, nodes, h, steps(0.0015, 0.001, 0.003), 0.5);
  f.solver->advance_to(1.0);  // action potentials under way
  const double tstep = seconds_per_call([&] { f.solver->step(); });
  // Scalar baseline of the same Strang step: 2 reference Heun half steps, 3 scalar CN steps.
  reset();
  const double tstep_ref = seconds_per_call([&] {
    cell.heun_step_reference(dt0, n, vm.data(), m.data(), hg.data(), ng.data(), nullptr);
    for (int s = 0; s < 3; ++s)
      bench::scalar_theta_step(fibers, nodes, bd.data(), bo.data(), ao.data(), inv.data(), up.data(),
                               work.data(), vm.data());
    cell.heun_step_reference(dt0, n, vm.data(), m.data(), hg.data(), ng.data(), nullptr);
  });
  std::printf(
      "Strang step (3 us)  %8.2f ns/node  %10.3g node-steps/s   scalar %8.2f ns/node   ratio %5.1fx\n",
      1e9 * tstep / n, n / tstep, 1e9 * tstep_ref / n, tstep_ref / tstep);
  std::printf(
      "ns per fiber node per Heun step, 1D included: %.2f (scalar build: %.2f; target <= 20, opendihu ~26)\n",
      1e9 * tstep / n / 2, 1e9 * tstep_ref / n / 2);
  std::printf("wall time per simulated ms at the paper's steps: %.4f s (scalar build: %.4f s)\n",
              tstep / 0.003, tstep_ref / 0.003);
  std::printf("memory: %.0f bytes per fiber node = %.1f bytes per state value (4 states; target <= 100)\n",
              f.solver->bytes_per_node(), f.solver->bytes_per_node() / 4);
}

// Per call: copy the reduced right-hand side (as the step assembles it) and solve in place.
void reduced_system() {
  constexpr std::ptrdiff_t F = 16 * 16;
  const double dt = 0.001, c = 3.828 / 500.0;
  std::printf(
      "reduced system of the partition method, %td fibers of %ld nodes (row 10's per rank), CN %g ms\n", F,
      long(nodes), dt);
  std::printf("%4s %14s %14s %8s %16s %16s %12s\n", "pz", "dense [us]", "O(pz) [us]", "ratio",
              "dense us/pz^2", "O(pz) us/(pz-1)", "dense bytes");
  for (int pz : {2, 6, 12, 24}) {
    std::vector<test::TridiagonalFiber> all;
    std::vector<std::vector<double>> b;
    for (std::ptrdiff_t f = 0; f < F; ++f) {
      all.emplace_back(std::vector<double>(nodes - 1, h * (1.0 + 0.001 * static_cast<double>(f))), dt * c,
                       0.5, false);
      std::vector<double> rhs(nodes);
      for (PetscInt i = 0; i < nodes; ++i)
        rhs[i] = -75.0 + 100.0 * std::exp(-1e-4 * (i - 5.0 * f) * (i - 5.0 * f));
      b.push_back(rhs);
    }
    std::vector<std::size_t> first;  // the DMDA's split: the first nodes % pz ranks get one more
    for (int r = 0; r <= pz; ++r)
      first.push_back(static_cast<std::size_t>(r * (nodes / pz) + std::min<PetscInt>(r, nodes % pz)));
    const test::SplitFibers split(std::move(all), first, std::move(b));
    std::vector<double> ends(split.rhs.size()), dense_ends(split.rhs.size());
    const PartitionReducedSystem reduced(pz, F, split.coefficients.data());
    test::DenseReducedSystem dense(pz, F, split.coefficients.data());
    const double t_new = seconds_per_call([&] {
      std::copy(split.rhs.begin(), split.rhs.end(), ends.begin());
      reduced.solve(ends.data());
    });
    const double t_dense = seconds_per_call([&] {
      std::copy(split.rhs.begin(), split.rhs.end(), dense_ends.begin());
      dense.solve(dense_ends.data());
    });
    double difference = 0, scale = 0;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      difference = std::max(difference, std::abs(ends[i] - dense_ends[i]));
      scale = std::max(scale, std::abs(dense_ends[i]));
    }
    std::printf("%4d %14.2f %14.2f %7.1fx %16.4f %16.4f %12zu   (max rel. difference %.1e)\n", pz,
                1e6 * t_dense, 1e6 * t_new, t_dense / t_new, 1e6 * t_dense / (pz * pz),
                1e6 * t_new / (pz - 1), dense.factor_bytes(), difference / scale);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int petsc_argc = 1;
  PetscInitialize(&petsc_argc, &argv, nullptr, nullptr);
  int code = 0;
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "cv" && argc >= 6) {
      const auto s = steps(std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]));
      std::printf("cv %.6f\n", conduction_velocity(std::atof(argv[2]), s));
    } else if (mode == "run" && argc >= 6) {
      Fiber f =
          make(fibers, nodes, h, steps(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])), 0.5);
      const double ms = std::atof(argv[5]);
      const auto start = std::chrono::steady_clock::now();
      f.solver->advance_to(ms);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("wall_per_ms %.6f\n", wall / f.solver->time());
    } else if (mode == "reduced") {
      reduced_system();
    } else if (mode == "split") {
      int ranks = 1, rank = 0;
      MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
      MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
      PetscDm dm = test::straight_fibers(PETSC_COMM_WORLD, fibers, 1, nodes, h, ranks);
      for (auto solver : {MonodomainParameters::Solver::thomas, MonodomainParameters::Solver::petsc_cg}) {
        MonodomainParameters p;
        p.solver = solver;
        Monodomain1D d(dm, p, 1.0, 0.001);
        PetscVec v;
        MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, v.out()));
        MUSCLE_EMG_PETSC(VecSet(v, -75.0));
        MUSCLE_EMG_PETSC(VecSetValue(v, 7400, 25.0, INSERT_VALUES));
        MUSCLE_EMG_PETSC(VecAssemblyBegin(v));
        MUSCLE_EMG_PETSC(VecAssemblyEnd(v));
        // A fixed number of steps on every rank (the steps are collective), best of 3.
        double t = 1e30;
        for (int round = 0; round < 3; ++round) {
          MPI_Barrier(PETSC_COMM_WORLD);
          const auto start = std::chrono::steady_clock::now();
          for (int s = 0; s < 2000; ++s) d.step(v);
          t = std::min(
              t, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 2000);
        }
        MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
        if (rank == 0)
          std::printf(
              "1D CN step, pz = %d, %-8s %8.1f us per step (%.2f ns per node and rank, %ld iterations)\n",
              ranks, solver == MonodomainParameters::Solver::thomas ? "thomas" : "petsc_cg", 1e6 * t,
              1e9 * t * ranks / (fibers * nodes), long(d.last_iterations()));
      }
    } else {
      performance();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_fiber: %s\n", e.what());
    code = 1;
  }
  PetscFinalize();
  return code;
}
