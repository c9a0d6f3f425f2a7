// MPI calls and bytes of the time loop, counted by PMPI wrappers (tests/support/mpi_counter.*),
// asserted per splitting step (the fibers) and per phi_e GMRES iteration and per fiber-to-volume
// projection (the 3D), so that a change that adds a collective or a message to the time loop
// fails here. Run at 1, 2 and 24 ranks; at 24 ranks the fibers have row 10's per-rank geometry
// (16 x 16 fibers of 1481 nodes split 1 x 1 x 24: 256 fibers x 62 nodes per rank) and the 3D
// subdomains about row 10's size (768 nodes per rank; row 10: 756).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "../../support/mpi_counter.hpp"
#include "../../support/over_ranks.hpp"
#include "../../unit/fiber/stimulated_fibers.hpp"
#include "../../unit/volume/fiber_values.hpp"
#include "../volume/volume_setup.hpp"

using namespace muscle_emg;

namespace {

long long max_over_ranks(long long v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_MAX, PETSC_COMM_WORLD);
  return v;
}
long long min_over_ranks(long long v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_MIN, PETSC_COMM_WORLD);
  return v;
}

test::MpiCount count_of(const test::MpiCounts& counts, const std::string& name) {
  const auto it = counts.find(name);
  return it == counts.end() ? test::MpiCount{} : it->second;
}

// Point-to-point messages sent (sends and starts of persistent sends), their bytes, and
// reductions, of one rank.
struct Traffic {
  long long messages = 0, bytes = 0, reductions = 0;
};
Traffic traffic(const test::MpiCounts& counts) {
  Traffic t;
  for (const auto& [name, c] : counts) {
    if (test::is_send(name)) {
      t.messages += c.calls;
      t.bytes += c.bytes_sent;
    }
    if (test::is_reduction(name)) t.reductions += c.calls;
  }
  return t;
}

}  // namespace

TEST_CASE("fibers: a splitting step is 3 Allgathers on the fiber column and nothing else", "[comm][mpi]") {
  constexpr PetscInt fx = 16, fy = 16, nz = 1481, fibers_per_rank = fx * fy;
  const int pz = test::ranks();
  StimuliParameters stimuli;
  StimulusSpec spec;
  spec.times = {0.0};
  spec.protocol = {StimulusProtocol::Kind::current, 200.0, 0.25, 0.11};
  stimuli.stimuli.push_back(spec);
  SplittingParameters splitting;  // Strang, 3 us; 0D 1.5 us; 1D 1 us: 3 diffusion steps per step
  REQUIRE(splitting.blowup_check_steps == 10);
  auto fibers = test::stimulated_fibers(PETSC_COMM_WORLD, fx, fy, nz, 0.01, pz, HodgkinHuxleyParameters{},
                                        MonodomainParameters{}, splitting, stimuli);
  for (int s = 0; s < 10; ++s) fibers.solver->step();
  constexpr int steps = 30;
  const test::MpiCounts before = test::mpi_counts();
  for (int s = 0; s < steps; ++s) fibers.solver->step();
  const test::MpiCounts d = test::mpi_count_difference(test::mpi_counts(), before);
  INFO("rank 0's MPI calls over " << steps << " splitting steps at pz = " << pz << ":\n"
                                  << test::describe(d));
  // Exact counts (tolerance 0), the same on every rank. Per step and rank: 3 diffusion steps of
  // one MPI_Allgather each on the fiber column (pz > 1) of {y_1, y_n, v_1, v_n} per fiber, 4 x 256 x
  // 8 B = 8 KiB out and pz times that in (196 KiB at pz = 24); one MPI_Allreduce (the blow-up
  // check, 12 B: a double and an int) every fiber.blowup_check_steps = 10 steps; nothing else.
  const test::MpiCount gather = count_of(d, "MPI_Allgather"), check = count_of(d, "MPI_Allreduce");
  const long long gathers = pz > 1 ? 3 * steps : 0, out = gathers * 4 * fibers_per_rank * 8;
  CHECK(min_over_ranks(gather.calls) == gathers);
  CHECK(max_over_ranks(gather.calls) == gathers);
  CHECK(max_over_ranks(gather.bytes_sent) == out);
  CHECK(min_over_ranks(gather.bytes_received) == out * pz);
  CHECK(max_over_ranks(gather.bytes_received) == out * pz);
  CHECK(max_over_ranks(check.calls) == steps / 10);
  CHECK(max_over_ranks(check.bytes_sent) == 12 * steps / 10);
  const long long functions = (gathers > 0 ? 1 : 0) + 1;
  CHECK(max_over_ranks(static_cast<long long>(d.size())) == functions);
}

TEST_CASE("phi_e: messages and reductions per GMRES iteration; the fiber-to-volume projection",
          "[comm][mpi]") {
  // 24 x 24 x 32 3D nodes (stride 1): 768 per rank at 24 ranks.
  const MeshParameters p = test::cuboid_mesh(3.0, 1.0, 1.0, 1, 23, 23, 31);
  test::VolumeSetup s(p, 1e-8);
  const int ranks = test::ranks();
  test::fill_fibers(s.mesh, s.fiber_vm, [&](PetscInt i, PetscInt j, PetscInt, double z) {
    const double d = (z - 1.0 - 0.05 * i - 0.03 * j) / 0.2;
    return -75.0 + 100.0 * std::exp(-d * d);
  });
  const test::MpiCounts before_map = test::mpi_counts();
  s.map.map(s.fiber_vm, s.volume_vm);
  const Traffic projection = traffic(test::mpi_count_difference(test::mpi_counts(), before_map));

  PetscVec b, x;
  MUSCLE_EMG_PETSC(VecDuplicate(s.volume_vm, b.out()));
  MUSCLE_EMG_PETSC(VecDuplicate(s.volume_vm, x.out()));
  MUSCLE_EMG_PETSC(MatMult(s.potential.intracellular_matrix(), s.volume_vm, b));
  MUSCLE_EMG_PETSC(VecScale(b, -1.0));
  const test::MpiCounts start = test::mpi_counts();
  s.potential.solver().solve(b, x, 1e-2);  // the preconditioner's set-up (GAMG), on the first solve
  const Traffic setup = traffic(test::mpi_count_difference(test::mpi_counts(), start));
  // Two solves from the same start to different tolerances: their difference over the
  // difference of their iterations is the traffic of one iteration, without the per-solve part.
  auto counted_solve = [&](double rtol, int& its) {
    MUSCLE_EMG_PETSC(VecSet(x, 0.0));
    const test::MpiCounts before = test::mpi_counts();
    its = s.potential.solver().solve(b, x, rtol);
    return test::mpi_count_difference(test::mpi_counts(), before);
  };
  int few = 0, many = 0;
  const test::MpiCounts a = counted_solve(1e-3, few), c = counted_solve(1e-10, many);
  REQUIRE(many > few);
  const test::MpiCounts per = test::mpi_count_difference(c, a);
  const Traffic t = traffic(per);
  const long long its = many - few;
  const long long messages = max_over_ranks(t.messages) / its, bytes = max_over_ranks(t.bytes) / its;
  const long long reductions_min = min_over_ranks(t.reductions),
                  reductions_max = max_over_ranks(t.reductions);
  const long long gathers = max_over_ranks(count_of(per, "MPI_Allgather").calls);
  WARN(ranks << " ranks: GAMG set-up " << max_over_ranks(setup.messages) << " messages, "
             << max_over_ranks(setup.reductions) << " reductions (max over ranks); per GMRES iteration "
             << messages << " messages, " << bytes << " B, " << reductions_max / its << " reductions, "
             << gathers / its << " Allgathers; projection " << max_over_ranks(projection.messages)
             << " messages, " << max_over_ranks(projection.reductions) << " reductions");
  INFO("rank 0, " << its << " iterations:\n" << test::describe(per));
  // Reductions per iteration, exact (tolerance 0) and the same on every rank: GMRES's VecMDot and
  // VecNorm (2; none on one rank, where they are local), the null-space removal's VecSum (7: once
  // in the GMRES cycle, 6 times in the KSPSolves of the multigrid levels, whose operators carry
  // A's null space) and the PetscLayoutSetUp of 2 Vecs that are created anew in every iteration
  // (2, with the 2 MPI_Allgathers of their layouts). All but GMRES's 2 could go (issue 15).
  CHECK(reductions_min == reductions_max);
  CHECK(reductions_max == its * (ranks > 1 ? 11 : 9));
  CHECK(gathers == its * 2);
  // Messages and bytes per iteration of the busiest rank, pinned as counted (GAMG's hierarchy
  // depends on the decomposition) with 10 % tolerance upwards; the projection (FiberToVolume)
  // sends to the 3D ghosts' owners and reduces nothing.
  CHECK(max_over_ranks(projection.reductions) == 0);
  const std::map<int, std::array<long long, 3>> pinned = {
      {1, {0, 0, 0}}, {2, {18, 44952, 1}}, {24, {187, 36408, 17}}};  // messages, bytes, projection messages
  if (const auto it = pinned.find(ranks); it != pinned.end()) {
    CHECK(messages <= it->second[0] * 11 / 10);
    CHECK(bytes <= it->second[1] * 11 / 10);
    CHECK(max_over_ranks(projection.messages) <= it->second[2] * 11 / 10);
    if (ranks > 1) CHECK(messages > 0);
  }
}
