#include "muscle_emg/fiber/operator_splitting.hpp"

#include <petscdmda.h>

#include <fmt/format.h>
#include <cmath>
#include <optional>

#include "muscle_emg/cell/shipped_cell_kernels.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

constexpr double blowup_limit = 1000.0;  // [mV]

std::string micro(double ms) { return fmt::format("{:g} us", ms * 1000.0); }

}  // namespace

long integer_ratio(double span, double step) {
  const double r = span / step;
  const double n = std::round(r);
  return n >= 1 && std::abs(r - n) <= 1e-9 * n ? static_cast<long>(n) : -1;
}

void SplittingParameters::declare(ParameterRegistry& r) {
  r.choice(
      "fiber.splitting", {"strang", "godunov"}, "strang",
      "Operator splitting of 0D and 1D: strang (0D dt/2, 1D dt, 0D dt/2; 2nd order) or godunov (1st order).");
  r.real("fiber.dt_0d", Dimension::time, 0.0015, Range::between(1e-6, 1),
         "Heun step of the 0D cells (paper: 1.5 us); 1 ns to 1 ms, the length of an action potential (Heun "
         "is unstable well below that: the blow-up check then reports it).");
  r.real("fiber.dt_1d", Dimension::time, 0.001, Range::between(1e-6, 1),
         "Step of the 1D diffusion (paper: 1 us); 1 ns to 1 ms (the length of an action potential).");
  r.real("fiber.dt_splitting", Dimension::time, 0.003, Range::between(1e-6, 1),
         "Splitting step; the 0D and 1D steps must divide its parts exactly (paper: 3 us); 1 ns to 1 ms, as "
         "dt_1d. A run takes at most 10^9 splitting steps.");
  r.integer("fiber.blowup_check_steps", 10, Range::at_least(1, 1000000),
            "Splitting steps between the collective checks for NaN or |Vm| > 1000 mV; at most 10^6 (rarer "
            "checks would report a blow-up long after it happened).");
}

SplittingParameters SplittingParameters::from(const ScenarioView& s) {
  SplittingParameters p;
  p.scheme = s.string("fiber.splitting") == "godunov" ? Scheme::godunov : Scheme::strang;
  p.dt_0d = s.real("fiber.dt_0d");
  p.dt_1d = s.real("fiber.dt_1d");
  p.dt_splitting = s.real("fiber.dt_splitting");
  p.blowup_check_steps = static_cast<int>(s.integer("fiber.blowup_check_steps"));
  const bool strang = p.scheme == Scheme::strang;
  const double reaction = strang ? p.dt_splitting / 2 : p.dt_splitting;
  const char* part = strang ? "half the splitting step" : "the splitting step";
  if (integer_ratio(reaction, p.dt_0d) < 0) {
    s.fail("fiber.dt_0d",
           fmt::format("{} does not divide {} ({} = {}, {} splitting)", micro(p.dt_0d), part,
                       strang ? "dt_splitting/2" : "dt_splitting", micro(reaction),
                       strang ? "Strang" : "Godunov"),
           fmt::format("a 0D step that fits a whole number of times into {}, e.g. {}", micro(reaction),
                       micro(reaction / std::max(1.0, std::ceil(reaction / p.dt_0d)))));
  }
  if (integer_ratio(p.dt_splitting, p.dt_1d) < 0) {
    s.fail("fiber.dt_1d",
           fmt::format("{} does not divide the splitting step fiber.dt_splitting = {}", micro(p.dt_1d),
                       micro(p.dt_splitting)),
           fmt::format("a 1D step that fits a whole number of times into {}, e.g. {}", micro(p.dt_splitting),
                       micro(p.dt_splitting / std::max(1.0, std::ceil(p.dt_splitting / p.dt_1d)))));
  }
  return p;
}

std::array<long, 2> SplittingParameters::substeps() const {
  const double reaction = scheme == Scheme::strang ? dt_splitting / 2 : dt_splitting;
  const long n0 = integer_ratio(reaction, dt_0d), n1 = integer_ratio(dt_splitting, dt_1d);
  MUSCLE_EMG_VERIFY(n0 > 0 && n1 > 0,
                    fmt::format("fiber steps do not divide: dt_0d {} ms, dt_1d {} ms, dt_splitting {} ms",
                                dt_0d, dt_1d, dt_splitting));
  return {n0, n1};
}

OperatorSplitting::OperatorSplitting(DM fiber_dm, const CellModel& cell,
                                     const MonodomainParameters& diffusion,
                                     const SplittingParameters& splitting, Stimulation& stimulation,
                                     PhaseTimer* timer, const CellIntegratorParameters& integrator)
    : dm_(fiber_dm),
      cell_(cell),
      splitting_(splitting),
      diffusion_(fiber_dm, diffusion, cell.capacitance(), splitting.dt_1d),
      stimulation_(stimulation),
      timer_(timer),
      substeps_(splitting.substeps()) {
  if (integrator.kind == CellIntegratorParameters::Kind::cvode)
    cvode_ = std::make_unique<CvodeCellIntegrator>(cell_, integrator.rtol, integrator.atol);
  const std::vector<double>& rest = cell_.initial_state();
  states_.resize(rest.size());
  for (std::size_t s = 0; s < rest.size(); ++s) {
    MUSCLE_EMG_PETSC(DMCreateGlobalVector(fiber_dm, states_[s].out()));
    MUSCLE_EMG_PETSC(VecSet(states_[s], rest[s]));
  }
  MUSCLE_EMG_PETSC(VecGetLocalSize(states_[0], &nodes_));
  stimulus_current_.assign(static_cast<std::size_t>(nodes_), 0.0);
  firing_threshold_ = cell_.firing_threshold();
  fired_.assign(2 * static_cast<std::size_t>(diffusion_.local_fibers()), 0);
  {
    PetscInt zs, nz, global_nz;
    MUSCLE_EMG_PETSC(DMDAGetCorners(fiber_dm, nullptr, nullptr, &zs, nullptr, nullptr, &nz));
    MUSCLE_EMG_PETSC(DMDAGetInfo(fiber_dm, nullptr, nullptr, nullptr, &global_nz, nullptr, nullptr, nullptr,
                                 nullptr, nullptr, nullptr, nullptr, nullptr, nullptr));
    owns_first_slice_ = nz > 0 && zs == 0;
    owns_last_slice_ = nz > 0 && zs + nz == global_nz;
  }
}

double OperatorSplitting::bytes_per_node() const {
  // states, stimulus current, 1D arrays
  return 8.0 * (static_cast<double>(states_.size()) + 1 + diffusion_.values_per_node());
}

void OperatorSplitting::step() {
  const double t = time(), dt = splitting_.dt_splitting;
  if (splitting_.scheme == SplittingParameters::Scheme::strang) {
    react(t, substeps_[0]);
    diffuse(t);
    react(t + dt / 2, substeps_[0]);
  } else {
    react(t, substeps_[0]);
    diffuse(t);
  }
  ++steps_;
  const bool check = steps_ % splitting_.blowup_check_steps == 0;
  detect_blowup_locally(check);
  if (check) check_blowup();
}

void OperatorSplitting::advance_to(double t) {
  const auto target = static_cast<long>(std::llround(t / splitting_.dt_splitting));
  while (steps_ < target) step();
  check_blowup();
}

void OperatorSplitting::react(double t0, long substeps) {
  std::optional<PhaseTimer::Scope> scope;
  if (timer_) scope.emplace(*timer_, "0D");
  const double dt = splitting_.dt_0d;
  std::vector<double*> states(states_.size());
  for (std::size_t i = 0; i < states_.size(); ++i) MUSCLE_EMG_PETSC(VecGetArray(states_[i], &states[i]));
  double* vm = states[static_cast<std::size_t>(cell_.vm_state())];
  for (long s = 0; s < substeps; ++s) {
    const double ta = t0 + static_cast<double>(s) * dt, tb = ta + dt;
    const bool current = stimulation_.current(ta, tb, stimulus_current_.data());
    const double* i_stim = current ? stimulus_current_.data() : nullptr;
    if (cvode_) {
      cvode_->advance(ta, tb, static_cast<std::size_t>(nodes_), states.data(), i_stim);
    } else {
      cell_.heun_step(ta, dt, static_cast<std::size_t>(nodes_), states.data(), i_stim);
    }
    stimulation_.clamp(ta, tb, vm);
  }
  for (std::size_t i = 0; i < states_.size(); ++i) MUSCLE_EMG_PETSC(VecRestoreArray(states_[i], &states[i]));
}

void OperatorSplitting::diffuse(double t0) {
  std::optional<PhaseTimer::Scope> scope;
  if (timer_) scope.emplace(*timer_, "1D");
  const double dt = splitting_.dt_1d;
  PetscScalar* vm = nullptr;
  const Vec v = this->vm();
  MUSCLE_EMG_PETSC(VecGetArray(v, &vm));
  try {
    for (long s = 0; s < substeps_[1]; ++s) {
      diffusion_.step(vm);
      const double ta = t0 + static_cast<double>(s) * dt;
      stimulation_.clamp(ta, ta + dt, vm);
    }
  } catch (const RuntimeError&) {
    // A collective solver failure (petsc_cg sees NaN on every rank): report the blow-up's place.
    MUSCLE_EMG_PETSC(VecRestoreArray(v, &vm));
    detect_blowup_locally();
    check_blowup();
    throw;
  }
  MUSCLE_EMG_PETSC(VecRestoreArray(v, &vm));
}

void OperatorSplitting::detect_blowup_locally(bool note_firing) {
  if (blowup_node_ >= 0) return;
  VecReadView vm(this->vm());
  const double* v = vm.data();
  bool bad = false;
  for (PetscInt k = 0; k < nodes_; ++k) bad |= !(std::abs(v[k]) <= blowup_limit);
  if (note_firing && nodes_ > 0) {
    // The fiber ends this rank owns: slice 0 (k = 0) and the last slice (k = Nz - 1).
    const auto fibers = static_cast<PetscInt>(fired_.size() / 2);
    bool any = false;
    auto note = [&](PetscInt slice, std::size_t offset) {
      for (PetscInt f = 0; f < fibers; ++f) {
        const bool above = v[slice * fibers + f] > firing_threshold_;
        fired_[offset + static_cast<std::size_t>(f)] |= static_cast<unsigned char>(above);
        any |= above;
      }
    };
    if (owns_first_slice_) note(0, 0);
    if (owns_last_slice_) note(nodes_ / fibers - 1, static_cast<std::size_t>(fibers));
    if (any && !std::isfinite(first_firing_)) first_firing_ = time();
  }
  if (bad) {
    for (PetscInt k = 0; k < nodes_; ++k)
      if (!(std::abs(v[k]) <= blowup_limit)) {
        blowup_node_ = k;
        blowup_value_ = v[k];
        blowup_time_ = time();
        blowup_state_ = cell_.vm_state();
        return;
      }
  }
  // The other states, at the collective checks only (a model's calcium may turn NaN while Vm
  // stays finite for a while: Shorten's SR calcium at too large a Heun step).
  if (!note_firing) return;
  for (int s = 0; s < state_count(); ++s) {
    if (s == cell_.vm_state()) continue;
    VecReadView x(states_[static_cast<std::size_t>(s)]);
    const double* y = x.data();
    bool finite = true;
    for (PetscInt k = 0; k < nodes_; ++k) finite &= std::isfinite(y[k]);
    if (finite) continue;
    for (PetscInt k = 0; k < nodes_; ++k)
      if (!std::isfinite(y[k])) {
        blowup_node_ = k;
        blowup_value_ = y[k];
        blowup_time_ = time();
        blowup_state_ = s;
        return;
      }
  }
}

FiringSummary OperatorSplitting::firing() const {
  MPI_Comm comm = PETSC_COMM_WORLD;
  MUSCLE_EMG_PETSC(PetscObjectGetComm(reinterpret_cast<PetscObject>(dm_), &comm));
  PetscInt xs, ys, zs, nx, ny, nz, fx, fy;
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm_, &xs, &ys, &zs, &nx, &ny, &nz));
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm_, nullptr, &fx, &fy, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr, nullptr));
  // The ranks that share these fiber columns (the pz parts of a fiber) combine their end flags;
  // the part with zs = 0 counts the fibers whose both ends passed the threshold.
  MPI_Comm column = MPI_COMM_NULL;
  const int colour = nx * ny > 0 && nz > 0 ? static_cast<int>(xs + fx * ys) : MPI_UNDEFINED;
  MPI_Comm_split(comm, colour, static_cast<int>(zs), &column);
  long local = 0;
  if (column != MPI_COMM_NULL) {
    std::vector<unsigned char> combined(fired_.size(), 0);
    MPI_Allreduce(fired_.data(), combined.data(), static_cast<int>(fired_.size()), MPI_UNSIGNED_CHAR, MPI_MAX,
                  column);
    MPI_Comm_free(&column);
    const std::size_t fibers = combined.size() / 2;
    if (zs == 0)
      for (std::size_t f = 0; f < fibers; ++f) local += combined[f] != 0 && combined[fibers + f] != 0;
  }
  FiringSummary summary;
  summary.fibers = static_cast<long>(fx) * static_cast<long>(fy);
  MPI_Allreduce(&local, &summary.fired, 1, MPI_LONG, MPI_SUM, comm);
  MPI_Allreduce(&first_firing_, &summary.first_time, 1, MPI_DOUBLE, MPI_MIN, comm);
  return summary;
}

// Calls `visit(local fiber f, natural fiber index g)` for this rank's fiber columns (the order
// of fired_: i fastest, then j).
template <typename Visit>
static void for_local_fibers(DM dm, Visit visit) {
  PetscInt xs, ys, nx, ny, fx;
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &xs, &ys, nullptr, &nx, &ny, nullptr));
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm, nullptr, &fx, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr, nullptr, nullptr));
  for (PetscInt j = 0; j < ny; ++j)
    for (PetscInt i = 0; i < nx; ++i)
      visit(static_cast<std::size_t>(i + nx * j), static_cast<std::size_t>(xs + i + fx * (ys + j)));
}

FiringRecord OperatorSplitting::firing_record() const {
  MPI_Comm comm = PETSC_COMM_WORLD;
  MUSCLE_EMG_PETSC(PetscObjectGetComm(reinterpret_cast<PetscObject>(dm_), &comm));
  PetscInt fx, fy;
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm_, nullptr, &fx, &fy, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr, nullptr));
  FiringRecord record;
  std::vector<unsigned char> local(static_cast<std::size_t>(fx) * static_cast<std::size_t>(fy), 0);
  const std::size_t fibers = fired_.size() / 2;
  for_local_fibers(dm_, [&](std::size_t f, std::size_t g) {
    local[g] = static_cast<unsigned char>((fired_[f] ? 1 : 0) | (fired_[fibers + f] ? 2 : 0));
  });
  record.ends.assign(local.size(), 0);
  MPI_Allreduce(local.data(), record.ends.data(), static_cast<int>(local.size()), MPI_UNSIGNED_CHAR, MPI_BOR,
                comm);
  MPI_Allreduce(&first_firing_, &record.first_time, 1, MPI_DOUBLE, MPI_MIN, comm);
  return record;
}

void OperatorSplitting::restore_firing(const FiringRecord& record) {
  const std::size_t fibers = fired_.size() / 2;
  for_local_fibers(dm_, [&](std::size_t f, std::size_t g) {
    const unsigned char ends = g < record.ends.size() ? record.ends[g] : 0;
    fired_[f] = owns_first_slice_ && (ends & 1) != 0;
    fired_[fibers + f] = owns_last_slice_ && (ends & 2) != 0;
  });
  first_firing_ = record.first_time;
}

void OperatorSplitting::check_blowup() {
  MPI_Comm comm = PETSC_COMM_WORLD;
  MUSCLE_EMG_PETSC(PetscObjectGetComm(reinterpret_cast<PetscObject>(dm_), &comm));
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  struct {
    double time;
    int rank;
  } local{blowup_time_, rank}, first{};
  MPI_Allreduce(&local, &first, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm);
  if (std::isfinite(first.time)) throw_blowup(first.rank);
}

void OperatorSplitting::throw_blowup(int owner) {
  MPI_Comm comm = PETSC_COMM_WORLD;
  MUSCLE_EMG_PETSC(PetscObjectGetComm(reinterpret_cast<PetscObject>(dm_), &comm));
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  // {time, value, i, j, k, x, y, z, state} from the rank that saw it first.
  std::array<double, 9> where{};
  if (rank == owner) {
    PetscInt xs, ys, zs, nx, ny, nz;
    MUSCLE_EMG_PETSC(DMDAGetCorners(dm_, &xs, &ys, &zs, &nx, &ny, &nz));
    const PetscInt n = blowup_node_;
    Vec coordinates = nullptr;
    MUSCLE_EMG_PETSC(DMGetCoordinates(dm_, &coordinates));
    VecReadView c(coordinates);
    where = {blowup_time_,
             blowup_value_,
             static_cast<double>(xs + n % nx),
             static_cast<double>(ys + (n / nx) % ny),
             static_cast<double>(zs + n / (nx * ny)),
             c[3 * n],
             c[3 * n + 1],
             c[3 * n + 2],
             static_cast<double>(blowup_state_)};
  }
  MPI_Bcast(where.data(), 9, MPI_DOUBLE, owner, comm);
  const int state = static_cast<int>(where[8]);
  const std::string what =
      state == cell_.vm_state()
          ? fmt::format("Vm = {:g} mV (NaN or |Vm| > {:g} mV)", where[1], blowup_limit)
          : fmt::format("{} = {:g} (not finite; Vm still finite)", cell_.state_name(state), where[1]);
  PetscInt nodes_along = 0;
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm_, nullptr, nullptr, nullptr, &nodes_along, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr, nullptr, nullptr, nullptr));
  throw CollectiveError(
      fmt::format(
          "fiber blow-up at t = {:.6g} ms: {} at fiber (i, j) = ({:.0f}, "
          "{:.0f}), "
          "node k = {:.0f} of 0..{} (x, y, z = {:.4g}, {:.4g}, {:.4g} cm). Hint: the time steps are too "
          "large "
          "for "
          "this stimulus and mesh; reduce fiber.dt_0d (Heun is explicit) and fiber.dt_splitting, or use "
          "fiber.theta: 1 "
          "(currently dt_0d {}, dt_1d {}, dt_splitting {})",
          where[0], what, where[2], where[3], where[4], nodes_along - 1, where[5], where[6], where[7],
          micro(splitting_.dt_0d), micro(splitting_.dt_1d), micro(splitting_.dt_splitting)) +
      stable_step_hint());
}

std::string OperatorSplitting::stable_step_hint() const {
  const double step = documented_heun_step(cell_.name());
  if (step <= 0) return "";
  return fmt::format("; the cell model {} is stable and accurate at fiber.dt_0d <= {} (docs/cell.md){}",
                     cell_.name(), micro(step),
                     splitting_.dt_0d > step * (1 + 1e-9) ? ", this run's is larger" : "");
}

}  // namespace muscle_emg
