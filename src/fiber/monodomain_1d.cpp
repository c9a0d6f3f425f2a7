#include "muscle_emg/fiber/monodomain_1d.hpp"

#include <algorithm>
#include <cmath>

#include "muscle_emg/scenario/petsc_options.hpp"
#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

void MonodomainParameters::declare(ParameterRegistry& r) {
  r.real("fiber.conductivity", Dimension::conductivity, 3.828, Range::between(0.01, 1000),
         "Effective conductivity sigma_eff along the fibers. Not given: derived from volume.sigma_i and "
         "volume.sigma_e along the fibers, sigma_i sigma_e / (sigma_i + sigma_e) (3.828 for 8.93 and 6.7); "
         "given: used as is. 0.01 to 1000 mS/cm, as the tissue layers'.");
  r.real("fiber.surface_to_volume", Dimension::surface_to_volume, 500.0, Range::between(1, 1e5),
         "Membrane surface to volume ratio Am of the fibers; 1 to 10^5 1/cm (2/r: fibers of 2 cm to 0.2 "
         "um radius).");
  r.real("fiber.theta", Dimension::none, 0.5, Range::between(0.5, 1.0),
         "Theta of the 1D time scheme: 0.5 Crank-Nicolson, 1 implicit Euler.");
  r.choice("fiber.mass", {"lumped", "consistent"}, "lumped",
           "1D mass matrix: lumped (an M-matrix, matches the nodewise 0D reaction) or consistent.");
  r.choice("fiber.solver", {"thomas", "petsc_cg"}, "thomas",
           "1D solver: batched Thomas (partition method across ranks along z) or PETSc CG (prefix fiber_).");
  r.real("fiber.petsc_rtol", Dimension::none, 1e-12, Range::between(1e-16, 0.1),
         "petsc_cg: relative residual tolerance; 1e-16 (double precision) to 0.1 (no solve at all).");
  r.string("fiber.petsc", std::string(""),
           "petsc_cg: extra PETSc options of the 1D solve without prefix, e.g. \"-ksp_monitor\" (applied as "
           "-fiber_*; checked by a trial solve before the run).");
}

double harmonic_conductivity(double sigma_i, double sigma_e) {
  return sigma_i * sigma_e / (sigma_i + sigma_e);
}

MonodomainParameters MonodomainParameters::from(const ScenarioView& s) {
  MonodomainParameters p;
  p.conductivity = s.real("fiber.conductivity");
  if (!s.given("fiber.conductivity")) {
    // The monodomain limit of the bidomain along the fibers: intra- and extracellular in series.
    const std::vector<double> si = s.reals("volume.sigma_i"), se = s.reals("volume.sigma_e");
    if (!si.empty() && !se.empty()) {
      if (!(si[0] > 0.0)) {
        s.fail("volume.sigma_i",
               "no intracellular conductivity along the fibers: the fibers could not conduct",
               "sigma_i along > 0, or fiber.conductivity given explicitly");
      }
      p.conductivity = harmonic_conductivity(si[0], se[0]);
    }
  }
  p.surface_to_volume = s.real("fiber.surface_to_volume");
  p.theta = s.real("fiber.theta");
  p.mass = s.string("fiber.mass") == "consistent" ? Mass::consistent : Mass::lumped;
  p.solver = s.string("fiber.solver") == "petsc_cg" ? Solver::petsc_cg : Solver::thomas;
  p.rtol = s.real("fiber.petsc_rtol");
  p.petsc_options = s.string("fiber.petsc");
  if (p.solver == Solver::petsc_cg) {
    check_petsc_options(s, "fiber.petsc", "fiber_", [](KSP ksp) {
      MUSCLE_EMG_PETSC(KSPSetType(ksp, KSPCG));
      PC pc = nullptr;
      MUSCLE_EMG_PETSC(KSPGetPC(ksp, &pc));
      MUSCLE_EMG_PETSC(PCSetType(pc, PCBJACOBI));
    });
  } else if (!p.petsc_options.empty()) {
    s.fail("fiber.petsc", "PETSc options for the thomas solver, which takes none", "fiber.solver: petsc_cg");
  }
  return p;
}

Monodomain1D::Monodomain1D(DM dm, const MonodomainParameters& parameters, double capacitance, double dt)
    : parameters_(parameters),
      dt_(dt),
      diffusivity_(parameters.conductivity / (parameters.surface_to_volume * capacitance)) {
  MUSCLE_EMG_VERIFY(dt > 0 && capacitance > 0, "Monodomain1D needs dt > 0 and Cm > 0");
  assemble(dm);
  if (parameters_.solver == MonodomainParameters::Solver::petsc_cg) {
    setup_petsc(dm);
  } else {
    factor_local();
    if (column_size_ > 1) setup_reduced_system();
  }
  a_diag_.clear();
  a_diag_.shrink_to_fit();
}

Monodomain1D::~Monodomain1D() {
  if (column_ != MPI_COMM_NULL) MPI_Comm_free(&column_);
}

int Monodomain1D::values_per_node() const {
  int arrays = 4;  // a_off, b_diag, b_off, rhs
  if (parameters_.solver == MonodomainParameters::Solver::thomas) arrays += 2 + (column_size_ > 1 ? 2 : 0);
  return arrays;
}

// ---------------------------------------------------------------- assembly

void Monodomain1D::assemble(DM dm) {
  MPI_Comm comm = PETSC_COMM_WORLD;
  MUSCLE_EMG_PETSC(PetscObjectGetComm(reinterpret_cast<PetscObject>(dm), &comm));
  PetscInt M = 0, N = 0, P = 0, dof = 0, width = 0;
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm, nullptr, &M, &N, &P, nullptr, nullptr, nullptr, &dof, &width, nullptr,
                               nullptr, nullptr, nullptr));
  MUSCLE_EMG_VERIFY(dof == 1 && width >= 1,
                    "Monodomain1D needs a fiber DMDA with dof 1 and stencil width >= 1");
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &box_.xs, &box_.ys, &box_.zs, &box_.nx, &box_.ny, &box_.nz));
  global_nz_ = P;
  fibers_ = box_.nx * box_.ny;
  slices_ = box_.nz;

  // The ranks that hold the same fibers, ordered along them.
  MPI_Comm_split(comm, static_cast<int>(box_.xs + M * box_.ys), static_cast<int>(box_.zs), &column_);
  MPI_Comm_rank(column_, &column_rank_);
  MPI_Comm_size(column_, &column_size_);
  below_ = column_rank_ > 0 ? column_rank_ - 1 : MPI_PROC_NULL;
  above_ = column_rank_ < column_size_ - 1 ? column_rank_ + 1 : MPI_PROC_NULL;

  PetscInt gxs = 0, gys = 0, gzs = 0, gnx = 0, gny = 0, gnz = 0;
  MUSCLE_EMG_PETSC(DMDAGetGhostCorners(dm, &gxs, &gys, &gzs, &gnx, &gny, &gnz));
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinatesLocal(dm, &coordinates));
  MUSCLE_EMG_VERIFY(coordinates != nullptr, "Monodomain1D: the fiber DM has no coordinates");
  VecReadView xyz(coordinates);
  auto distance = [&](PetscInt i, PetscInt j, PetscInt k) {  // |node (i,j,k+1) - node (i,j,k)| [cm]
    const PetscInt a = 3 * ((i - gxs) + gnx * ((j - gys) + gny * (k - gzs)));
    const PetscInt b = a + 3 * gnx * gny;
    const double d = std::hypot(xyz[b] - xyz[a], xyz[b + 1] - xyz[a + 1], xyz[b + 2] - xyz[a + 2]);
    MUSCLE_EMG_VERIFY(d > 0, "Monodomain1D: fiber (" + std::to_string(i) + ", " + std::to_string(j) +
                                 ") has coincident nodes " + std::to_string(k) + " and " +
                                 std::to_string(k + 1));
    return d;
  };

  // Element lengths: up[f + F k] between local nodes k and k+1 (0 past the fiber's end),
  // below[f] between node zs-1 and zs (0 on the first rank of the column).
  const PetscInt F = fibers_;
  std::vector<double> up(static_cast<std::size_t>(F * slices_)), below(static_cast<std::size_t>(F), 0.0);
  for (PetscInt kl = 0; kl < slices_; ++kl)
    for (PetscInt j = box_.ys; j < box_.ys + box_.ny; ++j)
      for (PetscInt i = box_.xs; i < box_.xs + box_.nx; ++i) {
        const PetscInt f = (i - box_.xs) + box_.nx * (j - box_.ys), k = box_.zs + kl;
        up[f + F * kl] = k + 1 < global_nz_ ? distance(i, j, k) : 0.0;
        if (kl == 0 && k > 0) below[f] = distance(i, j, k - 1);
      }

  const double theta = parameters_.theta, s = dt_ * diffusivity_;
  const bool consistent = parameters_.mass == MonodomainParameters::Mass::consistent;
  const std::size_t n_all = static_cast<std::size_t>(F * slices_);
  a_diag_.assign(n_all, 0.0);
  a_off_.assign(n_all, 0.0);
  b_diag_.assign(n_all, 0.0);
  b_off_.assign(n_all, 0.0);
  a_off_below_.assign(static_cast<std::size_t>(F), 0.0);
  b_off_below_.assign(static_cast<std::size_t>(F), 0.0);
  // Element e of length h: mass h/2 diag(1, 1) (lumped) or h/6 [2 1; 1 2], stiffness 1/h [1 -1; -1 1].
  auto mass_off = [&](double h) { return consistent && h > 0 ? h / 6.0 : 0.0; };
  auto stiff_off = [](double h) { return h > 0 ? -1.0 / h : 0.0; };
  for (PetscInt kl = 0; kl < slices_; ++kl)
    for (PetscInt f = 0; f < F; ++f) {
      const std::size_t n = static_cast<std::size_t>(f + F * kl);
      const double h_lo = kl > 0 ? up[n - F] : below[f], h_hi = up[n];
      const double md = consistent ? (h_lo + h_hi) / 3.0 : (h_lo + h_hi) / 2.0;
      const double kd = -stiff_off(h_lo) - stiff_off(h_hi);
      a_diag_[n] = md + theta * s * kd;
      b_diag_[n] = md - (1.0 - theta) * s * kd;
      a_off_[n] = mass_off(h_hi) + theta * s * stiff_off(h_hi);
      b_off_[n] = mass_off(h_hi) - (1.0 - theta) * s * stiff_off(h_hi);
      if (kl == 0) {
        a_off_below_[f] = mass_off(h_lo) + theta * s * stiff_off(h_lo);
        b_off_below_[f] = mass_off(h_lo) - (1.0 - theta) * s * stiff_off(h_lo);
      }
    }
  rhs_.assign(n_all, 0.0);
  halo_below_.assign(static_cast<std::size_t>(F), 0.0);
  halo_above_.assign(static_cast<std::size_t>(F), 0.0);
  slice_buffer_.assign(static_cast<std::size_t>(2 * F), 0.0);
}

void Monodomain1D::factor_local() {
  const PetscInt F = fibers_;
  inverse_pivot_.assign(a_diag_.size(), 0.0);
  upper_factor_.assign(a_diag_.size(), 0.0);
  for (PetscInt kl = 0; kl < slices_; ++kl)
    for (PetscInt f = 0; f < F; ++f) {
      const PetscInt n = f + F * kl;
      const double pivot = kl == 0 ? a_diag_[n] : a_diag_[n] - a_off_[n - F] * upper_factor_[n - F];
      MUSCLE_EMG_VERIFY(pivot > 0, "Monodomain1D: the 1D system is not positive definite");
      inverse_pivot_[n] = 1.0 / pivot;
      upper_factor_[n] = kl + 1 < slices_ ? a_off_[n] / pivot : 0.0;
    }
}

// ---------------------------------------------------------------- the step

void Monodomain1D::step(Vec vm) {
  PetscScalar* v = nullptr;
  MUSCLE_EMG_PETSC(VecGetArray(vm, &v));
  step(v);
  MUSCLE_EMG_PETSC(VecRestoreArray(vm, &v));
}

void Monodomain1D::step(double* vm) {
  if (parameters_.solver == MonodomainParameters::Solver::petsc_cg) {
    if (column_size_ > 1) exchange_halo(vm);
    petsc_solve(vm);
    return;
  }
  if (column_size_ > 1) keep_old_ends(vm);  // the neighbours' share of B V, applied in the correction
  apply_rhs(vm, vm);
  thomas_solve(vm);
  if (column_size_ > 1) correct_with_reduced_system(vm);
}

void Monodomain1D::exchange_halo(const double* vm) {
  const int count = static_cast<int>(fibers_);
  const double* first = vm;
  const double* last = vm + fibers_ * (slices_ - 1);
  MPI_Sendrecv(first, count, MPI_DOUBLE, below_, 11, halo_above_.data(), count, MPI_DOUBLE, above_, 11,
               column_, MPI_STATUS_IGNORE);
  MPI_Sendrecv(last, count, MPI_DOUBLE, above_, 12, halo_below_.data(), count, MPI_DOUBLE, below_, 12,
               column_, MPI_STATUS_IGNORE);
}

// rhs = B vm. `rhs` may alias `vm`: slice k is overwritten only after slice k+1 has used it,
// so the previous slice's old values are kept in a rolling buffer.
void Monodomain1D::apply_rhs(const double* vm, double* rhs) {
  const PetscInt F = fibers_, Z = slices_;
  double* previous = slice_buffer_.data();
  double* current = previous + F;
  const double* b_diag = b_diag_.data();
  const double* b_off = b_off_.data();
#pragma omp simd
  for (PetscInt f = 0; f < F; ++f) previous[f] = halo_below_[f];
  for (PetscInt kl = 0; kl < Z; ++kl) {
    const double* next = kl + 1 < Z ? vm + F * (kl + 1) : halo_above_.data();
    const double* off_lo = kl > 0 ? b_off + F * (kl - 1) : b_off_below_.data();
    const PetscInt o = F * kl;
#pragma omp simd
    for (PetscInt f = 0; f < F; ++f) {
      const double v = vm[o + f];
      current[f] = v;
      rhs[o + f] = b_diag[o + f] * v + b_off[o + f] * next[f] + off_lo[f] * previous[f];
    }
    std::swap(previous, current);
  }
}

void Monodomain1D::thomas_solve(double* x) const {
  const PetscInt F = fibers_, Z = slices_;
  const double* inv = inverse_pivot_.data();
  const double* upper = upper_factor_.data();
  const double* off = a_off_.data();
#pragma omp simd
  for (PetscInt f = 0; f < F; ++f) x[f] *= inv[f];
  for (PetscInt kl = 1; kl < Z; ++kl) {
    const PetscInt o = F * kl;
#pragma omp simd
    for (PetscInt f = 0; f < F; ++f) x[o + f] = (x[o + f] - off[o - F + f] * x[o - F + f]) * inv[o + f];
  }
  for (PetscInt kl = Z - 2; kl >= 0; --kl) {
    const PetscInt o = F * kl;
#pragma omp simd
    for (PetscInt f = 0; f < F; ++f) x[o + f] -= upper[o + f] * x[o + F + f];
  }
}

// ---------------------------------------------------------------- partition method (pz > 1)
//
// Rank r of a column holds segment r of each fiber. With the couplings of its end nodes to the
// neighbour segments, a_below, b_below (node zs-1 with zs) and a_above, b_above (last node with
// the next segment's first), its equations read
//   A_r x = b_r + (b_below v_L - a_below x_L) e_1 + (b_above v_R - a_above x_R) e_n,
// b_r = the rank's own part of B V, v_L, v_R the neighbours' old end values, x_L, x_R their new
// ones. With y = A_r^-1 b_r, u = A_r^-1 e_1, w = A_r^-1 e_n (u, w computed once):
//   x = y + (b_below v_L - a_below x_L) u + (b_above v_R - a_above x_R) w.
// Its first and last entries give 2 equations per segment in the 2 pz new end values (identical
// ones when the segment is a single node, whose two ends are one): PartitionReducedSystem, factored
// once, O(pz) per fiber, solved by every rank of the column from one MPI_Allgather of {y_1, y_n, v_1, v_n}
// per fiber and rank: one collective per step, the old end values (B's coupling across the cut) travel with
// it.

void Monodomain1D::setup_reduced_system() {
  const PetscInt F = fibers_, Z = slices_;
  const std::size_t n_all = static_cast<std::size_t>(F * Z);
  response_below_.assign(n_all, 0.0);
  response_above_.assign(n_all, 0.0);
  for (PetscInt f = 0; f < F; ++f) {
    response_below_[f] = 1.0;
    response_above_[f + F * (Z - 1)] = 1.0;
  }
  thomas_solve(response_below_.data());
  thomas_solve(response_above_.data());

  // Per rank of the column and fiber: the end entries of u and w times the matrix couplings (the
  // reduced matrix) and times the right-hand-side couplings.
  const int P = column_size_;
  std::vector<double> ends(static_cast<std::size_t>(8 * F)), all_ends(static_cast<std::size_t>(8 * F * P));
  for (PetscInt f = 0; f < F; ++f) {
    const PetscInt last = f + F * (Z - 1);
    const double u1 = response_below_[f], un = response_below_[last];
    const double w1 = response_above_[f], wn = response_above_[last];
    const double a_lo = a_off_below_[f], a_hi = a_off_[last], b_lo = b_off_below_[f], b_hi = b_off_[last];
    const double e[8] = {a_lo * u1, a_lo * un, a_hi * w1, a_hi * wn,
                         b_lo * u1, b_lo * un, b_hi * w1, b_hi * wn};
    for (int c = 0; c < 8; ++c) ends[c * F + f] = e[c];
  }
  MPI_Allgather(ends.data(), static_cast<int>(8 * F), MPI_DOUBLE, all_ends.data(), static_cast<int>(8 * F),
                MPI_DOUBLE, column_);

  // all_ends of rank r: [alpha | gamma | beta | delta | the 4 rhs couplings], F values each.
  rhs_coupling_.assign(static_cast<std::size_t>(4 * F * P), 0.0);
  std::vector<double> coefficients(static_cast<std::size_t>(4 * F * P));
  for (int r = 0; r < P; ++r)
    for (int c = 0; c < 4; ++c)
      for (PetscInt f = 0; f < F; ++f) {
        coefficients[(4 * r + c) * F + f] = all_ends[(8 * r + c) * F + f];
        rhs_coupling_[(4 * r + c) * F + f] = all_ends[(8 * r + 4 + c) * F + f];
      }
  reduced_ = PartitionReducedSystem(P, F, coefficients.data());
  end_values_.assign(static_cast<std::size_t>(4 * F), 0.0);
  gathered_ends_.assign(static_cast<std::size_t>(4 * F * P), 0.0);
  reduced_ends_.assign(static_cast<std::size_t>(2 * F * P), 0.0);
  left_.assign(static_cast<std::size_t>(F), 0.0);
  right_.assign(static_cast<std::size_t>(F), 0.0);
}

void Monodomain1D::keep_old_ends(const double* vm) {
  const PetscInt F = fibers_, Z = slices_;
  for (PetscInt f = 0; f < F; ++f) {
    end_values_[2 * F + f] = vm[f];
    end_values_[3 * F + f] = vm[f + F * (Z - 1)];
  }
}

void Monodomain1D::correct_with_reduced_system(double* x) {
  const PetscInt F = fibers_, Z = slices_;
  const int P = column_size_, me = column_rank_;
  for (PetscInt f = 0; f < F; ++f) {
    end_values_[f] = x[f];
    end_values_[F + f] = x[f + F * (Z - 1)];
  }
  MPI_Allgather(end_values_.data(), static_cast<int>(4 * F), MPI_DOUBLE, gathered_ends_.data(),
                static_cast<int>(4 * F), MPI_DOUBLE, column_);
  // gathered_ends_ of rank r: [y_1 | y_n | old v_1 | old v_n], F values each. The reduced
  // right-hand side of rank r: g = y_1 + b_below u_1 v_L + b_above w_1 v_R, h likewise with u_n, w_n.
  const double* g_all = gathered_ends_.data();
  const double* c_all = rhs_coupling_.data();
  for (int r = 0; r < P; ++r) {
    const double* y = g_all + 4 * F * r;
    const double* c = c_all + 4 * F * r;
    const double* v_left = r > 0 ? g_all + (4 * (r - 1) + 3) * F : nullptr;
    const double* v_right = r + 1 < P ? g_all + (4 * (r + 1) + 2) * F : nullptr;
    double* g = reduced_ends_.data() + 2 * F * r;
    double* hh = g + F;
#pragma omp simd
    for (PetscInt f = 0; f < F; ++f) {
      g[f] = y[f];
      hh[f] = y[F + f];
    }
    if (v_left != nullptr) {
#pragma omp simd
      for (PetscInt f = 0; f < F; ++f) {
        g[f] += c[f] * v_left[f];
        hh[f] += c[F + f] * v_left[f];
      }
    }
    if (v_right != nullptr) {
#pragma omp simd
      for (PetscInt f = 0; f < F; ++f) {
        g[f] += c[2 * F + f] * v_right[f];
        hh[f] += c[3 * F + f] * v_right[f];
      }
    }
  }
  reduced_.solve(reduced_ends_.data());
  // The coefficients of u and w in x = y + (b_below v_L - a_below x_L) u + (b_above v_R - a_above x_R) w,
  // x_L = q of the rank below, x_R = p of the rank above.
  const double* x_left = me > 0 ? reduced_ends_.data() + (2 * (me - 1) + 1) * F : nullptr;
  const double* x_right = me + 1 < P ? reduced_ends_.data() + 2 * (me + 1) * F : nullptr;
  const double* v_left = me > 0 ? g_all + (4 * (me - 1) + 3) * F : nullptr;
  const double* v_right = me + 1 < P ? g_all + (4 * (me + 1) + 2) * F : nullptr;
  const double* a_hi = a_off_.data() + F * (Z - 1);
  const double* b_hi = b_off_.data() + F * (Z - 1);
  for (PetscInt f = 0; f < F; ++f) {
    left_[f] = x_left != nullptr ? b_off_below_[f] * v_left[f] - a_off_below_[f] * x_left[f] : 0.0;
    right_[f] = x_right != nullptr ? b_hi[f] * v_right[f] - a_hi[f] * x_right[f] : 0.0;
  }
  const double* u = response_below_.data();
  const double* w = response_above_.data();
  const double* cu = left_.data();
  const double* cw = right_.data();
  for (PetscInt kl = 0; kl < Z; ++kl) {
    const PetscInt o = F * kl;
#pragma omp simd
    for (PetscInt f = 0; f < F; ++f) x[o + f] += cu[f] * u[o + f] + cw[f] * w[o + f];
  }
}

// ---------------------------------------------------------------- the reduced system
//
// Interface k (k = 0..P-2) holds Z_k = (q_k, p_{k+1}); its two equations are
//   gamma_k q_{k-1} + q_k + delta_k p_{k+1} = h_k,   alpha_{k+1} q_k + p_{k+1} + beta_{k+1} p_{k+2} =
//   g_{k+1}.
// Forward elimination leaves q_k = s_k - t_k p_{k+2}, p_{k+1} = m_k - n_k p_{k+2}: substituting q_{k-1}
// into the first equation turns delta_k into delta'_k = delta_k - gamma_k t_{k-1} and h_k into
// h_k - gamma_k s_{k-1}; the 2x2 block [1 delta'_k; alpha_{k+1} 1] then has det_k = 1 - delta'_k alpha_{k+1},
// t_k = -delta'_k beta_{k+1} / det_k, n_k = beta_{k+1} / det_k. Back substitution from p_{P-1} = m_{P-2}
// gives the interfaces; p_0 = g_0 - beta_0 p_1 and q_{P-1} = h_{P-1} - gamma_{P-1} q_{P-2} close it.

PartitionReducedSystem::PartitionReducedSystem(int segments, std::ptrdiff_t fibers, const double* c)
    : segments_(segments), fibers_(fibers) {
  MUSCLE_EMG_VERIFY(segments >= 1 && fibers >= 0, "PartitionReducedSystem: no segments");
  const std::ptrdiff_t F = fibers, P = segments;
  factors_.assign(static_cast<std::size_t>((6 * (P - 1) + 2) * F), 0.0);
  auto coefficient = [&](std::ptrdiff_t r, int which, std::ptrdiff_t f) {
    return c[(4 * r + which) * F + f];
  };
  enum { alpha, gamma, beta, delta };
  double* tail = factors_.data() + 6 * (P - 1) * F;
  for (std::ptrdiff_t f = 0; f < F; ++f) {
    double t_previous = 0.0;
    for (std::ptrdiff_t k = 0; k + 1 < P; ++k) {
      double* x = factors_.data() + 6 * F * k + f;
      const double gamma_k = k > 0 ? coefficient(k, gamma, f) : 0.0;
      const double delta_k = coefficient(k, delta, f) - gamma_k * t_previous;
      const double alpha_next = coefficient(k + 1, alpha, f);
      const double beta_next = k + 2 < P ? coefficient(k + 1, beta, f) : 0.0;
      const double det = 1.0 - delta_k * alpha_next;
      if (!(det > 0.0)) {
        throw RuntimeError(
            "fiber 1D solve: the partition method's reduced system has a block of determinant " +
            std::to_string(det) + " at interface " + std::to_string(k) + " (not diagonally dominant)");
      }
      x[0] = gamma_k;
      x[F] = delta_k;
      x[2 * F] = alpha_next;
      x[3 * F] = 1.0 / det;
      x[4 * F] = -delta_k * beta_next / det;
      x[5 * F] = beta_next / det;
      t_previous = x[4 * F];
    }
    tail[f] = P > 1 ? coefficient(0, beta, f) : 0.0;
    tail[F + f] = P > 1 ? coefficient(P - 1, gamma, f) : 0.0;
  }
}

void PartitionReducedSystem::solve(double* ends) const {
  const std::ptrdiff_t F = fibers_, P = segments_;
  if (P == 1) return;  // p_0 = g_0, q_0 = h_0
  auto p = [&](std::ptrdiff_t r) { return ends + 2 * F * r; };
  auto q = [&](std::ptrdiff_t r) { return ends + 2 * F * r + F; };
  for (std::ptrdiff_t k = 0; k + 1 < P; ++k) {  // forward: q_k <- s_k, p_{k+1} <- m_k
    const double* x = factors_.data() + 6 * F * k;
    double* qk = q(k);
    double* pk = p(k + 1);
    const double* s_previous = k > 0 ? q(k - 1) : qk;  // gamma_0 = 0
#pragma omp simd
    for (std::ptrdiff_t f = 0; f < F; ++f) {
      const double top = qk[f] - x[f] * s_previous[f], bottom = pk[f];
      qk[f] = (top - x[F + f] * bottom) * x[3 * F + f];
      pk[f] = (bottom - x[2 * F + f] * top) * x[3 * F + f];
    }
  }
  for (std::ptrdiff_t k = P - 3; k >= 0; --k) {  // back: with p_{k+2} final
    const double* x = factors_.data() + 6 * F * k;
    const double* after = p(k + 2);
    double* qk = q(k);
    double* pk = p(k + 1);
#pragma omp simd
    for (std::ptrdiff_t f = 0; f < F; ++f) {
      qk[f] -= x[4 * F + f] * after[f];
      pk[f] -= x[5 * F + f] * after[f];
    }
  }
  const double* tail = factors_.data() + 6 * (P - 1) * F;
  const double* p1 = p(1);
  const double* q_before = q(P - 2);
  double* p0 = p(0);
  double* q_last = q(P - 1);
#pragma omp simd
  for (std::ptrdiff_t f = 0; f < F; ++f) {
    p0[f] -= tail[f] * p1[f];
    q_last[f] -= tail[F + f] * q_before[f];
  }
}

// ---------------------------------------------------------------- PETSc CG

void Monodomain1D::setup_petsc(DM dm) {
  MPI_Comm comm = PETSC_COMM_WORLD;
  MUSCLE_EMG_PETSC(PetscObjectGetComm(reinterpret_cast<PetscObject>(dm), &comm));
  const PetscInt n = fibers_ * slices_;
  MUSCLE_EMG_PETSC(
      MatCreateAIJ(comm, n, n, PETSC_DETERMINE, PETSC_DETERMINE, 3, nullptr, 1, nullptr, matrix_.out()));
  ISLocalToGlobalMapping map = nullptr;
  MUSCLE_EMG_PETSC(DMGetLocalToGlobalMapping(dm, &map));
  MUSCLE_EMG_PETSC(MatSetLocalToGlobalMapping(matrix_, map, map));
  PetscInt gxs = 0, gys = 0, gzs = 0, gnx = 0, gny = 0, gnz = 0;
  MUSCLE_EMG_PETSC(DMDAGetGhostCorners(dm, &gxs, &gys, &gzs, &gnx, &gny, &gnz));
  const PetscInt F = fibers_;
  for (PetscInt kl = 0; kl < slices_; ++kl)
    for (PetscInt j = box_.ys; j < box_.ys + box_.ny; ++j)
      for (PetscInt i = box_.xs; i < box_.xs + box_.nx; ++i) {
        const PetscInt f = (i - box_.xs) + box_.nx * (j - box_.ys), nl = f + F * kl, k = box_.zs + kl;
        const PetscInt row = (i - gxs) + gnx * ((j - gys) + gny * (k - gzs));
        PetscInt cols[3] = {row, 0, 0};
        PetscScalar vals[3] = {a_diag_[nl], 0, 0};
        PetscInt count = 1;
        if (k > 0) {
          cols[count] = row - gnx * gny;
          vals[count++] = kl > 0 ? a_off_[nl - F] : a_off_below_[f];
        }
        if (k + 1 < global_nz_) {
          cols[count] = row + gnx * gny;
          vals[count++] = a_off_[nl];
        }
        MUSCLE_EMG_PETSC(MatSetValuesLocal(matrix_, 1, &row, count, cols, vals, INSERT_VALUES));
      }
  MUSCLE_EMG_PETSC(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY));
  MUSCLE_EMG_PETSC(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY));
  MUSCLE_EMG_PETSC(MatSetOption(matrix_, MAT_SPD, PETSC_TRUE));

  insert_prefixed_options("fiber_", parameters_.petsc_options);
  MUSCLE_EMG_PETSC(KSPCreate(comm, ksp_.out()));
  MUSCLE_EMG_PETSC(KSPSetOperators(ksp_, matrix_, matrix_));
  MUSCLE_EMG_PETSC(KSPSetType(ksp_, KSPCG));
  PC pc = nullptr;
  MUSCLE_EMG_PETSC(KSPGetPC(ksp_, &pc));
  MUSCLE_EMG_PETSC(PCSetType(pc, PCBJACOBI));  // each block: ILU(0), exact for a tridiagonal block
  MUSCLE_EMG_PETSC(KSPSetTolerances(ksp_, parameters_.rtol, PETSC_DEFAULT, PETSC_DEFAULT, 1000));
  MUSCLE_EMG_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  MUSCLE_EMG_PETSC(KSPSetOptionsPrefix(ksp_, "fiber_"));
  MUSCLE_EMG_PETSC(KSPSetFromOptions(ksp_));
  MUSCLE_EMG_PETSC(KSPSetUp(ksp_));
  MUSCLE_EMG_PETSC(VecCreateMPIWithArray(comm, 1, n, PETSC_DETERMINE, nullptr, x_.out()));
  MUSCLE_EMG_PETSC(VecCreateMPIWithArray(comm, 1, n, PETSC_DETERMINE, nullptr, b_.out()));
}

void Monodomain1D::petsc_solve(double* vm) {
  apply_rhs(vm, rhs_.data());
  MUSCLE_EMG_PETSC(VecPlaceArray(x_, vm));
  MUSCLE_EMG_PETSC(VecPlaceArray(b_, rhs_.data()));  // placing marks the Vecs changed
  MUSCLE_EMG_PETSC(KSPSolve(ksp_, b_, x_));
  MUSCLE_EMG_PETSC(VecResetArray(b_));
  MUSCLE_EMG_PETSC(VecResetArray(x_));
  KSPConvergedReason reason;
  MUSCLE_EMG_PETSC(KSPGetConvergedReason(ksp_, &reason));
  MUSCLE_EMG_PETSC(KSPGetIterationNumber(ksp_, &last_iterations_));
  if (reason < 0) {
    throw RuntimeError(
        "fiber 1D solve (petsc_cg, prefix fiber_) diverged: " + std::string(KSPConvergedReasons[reason]) +
        " after " + std::to_string(last_iterations_) +
        " iterations (hint: check -fiber_ksp_* options or use fiber.solver: thomas)");
  }
}

}  // namespace muscle_emg
