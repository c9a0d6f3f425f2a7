#pragma once
// Test helper: straight fibers (fiber_grid.hpp) with their Stimulation (the given stimuli
// scheduled) and an OperatorSplitting solver on them, owned together (the solver refers to
// the DM and the stimulation).
#include <memory>

#include "fiber_grid.hpp"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"

namespace muscle_emg::test {

struct StimulatedFibers {
  PetscDm dm;
  std::unique_ptr<Stimulation> stimulation;
  std::unique_ptr<OperatorSplitting> solver;
};

// Collective on comm. fx x fy fibers of nz nodes, spacing h [cm], pz ranks along the fibers.
inline StimulatedFibers stimulated_fibers(MPI_Comm comm, PetscInt fx, PetscInt fy, PetscInt nz, double h,
                                          int pz, const CellModel& cell, const MonodomainParameters& d,
                                          const SplittingParameters& s, const StimuliParameters& stimuli) {
  StimulatedFibers f;
  f.dm = straight_fibers(comm, fx, fy, nz, h, pz);
  PetscInt xs, ys, zs, nx, ny, nzl;
  MUSCLE_EMG_PETSC(DMDAGetCorners(f.dm, &xs, &ys, &zs, &nx, &ny, &nzl));
  f.stimulation = std::make_unique<Stimulation>(GridBox{xs, ys, zs, nx, ny, nzl}, nz, h);
  f.stimulation->schedule(stimuli);
  f.solver = std::make_unique<OperatorSplitting>(f.dm, cell, d, s, *f.stimulation);
  return f;
}

// The same with the Hodgkin-Huxley model of constants `cell`.
inline StimulatedFibers stimulated_fibers(MPI_Comm comm, PetscInt fx, PetscInt fy, PetscInt nz, double h,
                                          int pz, const HodgkinHuxleyParameters& cell,
                                          const MonodomainParameters& d, const SplittingParameters& s,
                                          const StimuliParameters& stimuli) {
  return stimulated_fibers(comm, fx, fy, nz, h, pz, hodgkin_huxley_cell_model(cell), d, s, stimuli);
}

}  // namespace muscle_emg::test
