#pragma once
/// @file
/// The diffusion part of the 1D monodomain equation on every fiber of the fiber grid,
///
///   Am Cm dVm/dt = sigma_eff d2Vm/dx2      (the reaction -Am I_ion is the 0D part of the splitting),
///
/// with x the arc length along the fiber, no-flux ends, linear finite elements on the fiber's
/// real node positions (element length = distance of consecutive nodes, so curved fibers of the
/// spindle geometry and varying element lengths are exact), and the theta scheme
///
///   (M + theta dt c K) V^{n+1} = (M - (1 - theta) dt c K) V^n,   c = sigma_eff / (Am Cm) [cm^2/ms].
///
/// theta = 1/2 is Crank-Nicolson (2nd order), theta = 1 implicit Euler (1st order, no
/// oscillations after sharp stimuli). M is the lumped mass matrix by default: the 0D reaction of
/// the splitting acts node by node, which is exactly the lumped-mass form of the reaction term,
/// and M_L + theta dt c K is an M-matrix, so the step keeps a discrete maximum principle; the
/// consistent mass matrix violates it when dt < h^2 / (6 theta c) (0.004 ms for CN at h = 100 um), i.e. at
/// the paper's steps. Both are 2nd order in space.
///
/// One system per step for all fibers of the rank: the matrix is block diagonal with one
/// tridiagonal block per fiber (a fiber split along z over pz ranks couples the ranks of its
/// column). Two solvers:
/// - `thomas` (default): a batched Thomas sweep over all local fibers with the LU factors
///   computed once; one z-slice of the local fibers is contiguous, so every sweep step
///   vectorizes over fibers. With pz > 1 a partition (substructuring) method: each rank solves
///   its segment, the ranks of a fiber column exchange 4 values per fiber (one MPI_Allgather, the
///   only message of the step) and solve the small reduced system for the segment end values
///   (PartitionReducedSystem: O(pz) per fiber), then correct their segment.
/// - `petsc_cg`: PETSc KSP CG with block Jacobi / ILU(0) (exact for the tridiagonal blocks when
///   pz = 1: one iteration), options prefix `fiber_` (e.g. -fiber_ksp_rtol).

#include <mpi.h>
#include <petscdm.h>
#include <petscksp.h>

#include <cstddef>
#include <string>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

/// sigma_i sigma_e / (sigma_i + sigma_e) [mS/cm]: the monodomain conductivity of the bidomain's
/// intra- and extracellular conductivities along the fibers (in series).
double harmonic_conductivity(double sigma_i, double sigma_e);

struct MonodomainParameters {
  enum class Mass { lumped, consistent };
  enum class Solver { thomas, petsc_cg };
  double conductivity = 3.828;       ///< sigma_eff along the fiber [mS/cm] (harmonic of 8.93, 6.7)
  double surface_to_volume = 500.0;  ///< Am [1/cm]
  double theta = 0.5;                ///< 0.5 Crank-Nicolson, 1 implicit Euler
  Mass mass = Mass::lumped;
  Solver solver = Solver::thomas;
  double rtol = 1e-12;        ///< petsc_cg: relative residual tolerance
  std::string petsc_options;  ///< petsc_cg: extra options, inserted under the prefix fiber_

  static void declare(ParameterRegistry& registry);
  /// `fiber.conductivity` when given, else derived from volume.sigma_i/sigma_e along the fibers
  /// (harmonic_conductivity); a located InputError when sigma_i along is 0 then.
  static MonodomainParameters from(const ScenarioView& scenario);
};

/// The reduced system of the partition method (Wang 1981; the SPIKE algorithm's reduced system)
/// for F fibers, each split into P segments along z. Its unknowns per fiber are the new values
/// of each segment's first node p_r and last node q_r (r = 0..P-1), its equations
///
///   p_r + alpha_r q_{r-1} + beta_r p_{r+1} = g_r,    q_r + gamma_r q_{r-1} + delta_r p_{r+1} = h_r,
///
/// alpha = a_below u_1, gamma = a_below u_n, beta = a_above w_1, delta = a_above w_n (the end
/// entries of the segment's responses u = A_r^-1 e_1, w = A_r^-1 e_n times the couplings to the
/// neighbour segments; 0 at the fiber's ends). A one-node segment has p_r = q_r by construction.
/// p_0 and q_{P-1} appear in no other equation; the interface pairs (q_k, p_{k+1}), k = 0..P-2,
/// form a block tridiagonal system of 2x2 blocks whose off-diagonal blocks have a single entry.
/// It is factored once by block LU without pivoting (the blocks' determinants are checked
/// positive; with the lumped mass the reduced rows are strictly diagonally dominant, since A_r is
/// an M-matrix with A_r 1 = m + |a_below| e_1 + |a_above| e_n; the consistent mass was tested), and each
/// solve costs about 12 flops per interface and fiber, vectorized over the fibers: O(P) per fiber,
/// where a dense LU of the 2P unknowns costs O(P^2) flops and bytes. Not collective.
class PartitionReducedSystem {
 public:
  PartitionReducedSystem() = default;
  /// `coefficients`: [segment r][4][fiber f] = alpha_r, gamma_r, beta_r, delta_r of fiber f
  /// (dimensionless). alpha_0 = gamma_0 = beta_{P-1} = delta_{P-1} = 0 are assumed (not read).
  /// Throws a RuntimeError when a block's determinant is not positive.
  PartitionReducedSystem(int segments, std::ptrdiff_t fibers, const double* coefficients);
  /// `ends`: [segment r][2][fiber f] = g_r, h_r in; p_r, q_r out (in place) [mV].
  void solve(double* ends) const;
  int segments() const { return segments_; }

 private:
  int segments_ = 0;
  std::ptrdiff_t fibers_ = 0;
  // Per interface k: [k][6][f] = gamma_k, delta'_k, alpha_{k+1}, 1/det_k, t_k, n_k; then beta_0 and
  // gamma_{P-1} per fiber.
  std::vector<double> factors_;
};

class Monodomain1D {
 public:
  /// Collective on the DM's communicator. `fiber_dm`: a 3D DMDA of Fx x Fy x Nz nodes, dof 1,
  /// stencil width >= 1, coordinates set (fiber (i, j) = nodes (i, j, 0..Nz-1)); it must outlive
  /// this object. `capacitance` Cm [uF/cm^2], `dt` the step [ms]. Assembles and factors once.
  Monodomain1D(DM fiber_dm, const MonodomainParameters& parameters, double capacitance, double dt);
  ~Monodomain1D();
  Monodomain1D(const Monodomain1D&) = delete;
  Monodomain1D& operator=(const Monodomain1D&) = delete;

  /// Collective. One theta step of dt: `vm` (a global Vec of the DM, [mV]) from t to t + dt.
  void step(Vec vm);
  /// The same on the owned values in the DM's local order (the array of a global Vec).
  void step(double* vm);

  double dt() const { return dt_; }
  const MonodomainParameters& parameters() const { return parameters_; }
  /// petsc_cg: Krylov iterations of the last step (thomas: 0).
  PetscInt last_iterations() const { return last_iterations_; }
  /// Arrays of 8-byte values per local node this solver keeps (for the memory figures).
  int values_per_node() const;

  /// Fibers this rank holds a part of (the length of one local z-slice).
  PetscInt local_fibers() const { return fibers_; }

 private:
  void assemble(DM dm);
  void factor_local();
  void setup_reduced_system();
  void setup_petsc(DM dm);
  void exchange_halo(const double* vm);
  void apply_rhs(const double* vm, double* rhs);  // rhs may alias vm
  void thomas_solve(double* x) const;             // in place: rhs in, A_loc^{-1} rhs out
  void keep_old_ends(const double* vm);           // pz > 1, before the rhs overwrites vm
  void correct_with_reduced_system(double* x);    // pz > 1
  void petsc_solve(double* vm);

  MonodomainParameters parameters_;
  double dt_;
  double diffusivity_;  // c = sigma_eff / (Am Cm) [cm^2/ms]
  GridBox box_;
  PetscInt global_nz_ = 0;
  PetscInt fibers_ = 0;              // local fibers, the length of one z-slice
  PetscInt slices_ = 0;              // local nodes per fiber
  MPI_Comm column_ = MPI_COMM_NULL;  // the ranks that share these fibers, ordered along z
  int column_rank_ = 0, column_size_ = 1;
  int below_ = MPI_PROC_NULL, above_ = MPI_PROC_NULL;

  // Per local node n = f + fibers_ k: matrix entries of node k with k+1 (off) and itself (diag).
  std::vector<double> a_diag_, a_off_, b_diag_, b_off_;  // a_diag_ only until factored
  std::vector<double> a_off_below_, b_off_below_;        // per fiber: coupling of node zs-1 with zs
  std::vector<double> inverse_pivot_, upper_factor_;     // Thomas LU factors of the local block
  std::vector<double> rhs_;
  std::vector<double> halo_below_, halo_above_;  // petsc_cg, pz > 1: Vm of nodes zs-1 and zs+nz, per fiber
  std::vector<double> slice_buffer_;             // 2 slices: old values while rhs overwrites vm

  // thomas, pz > 1: segment responses to unit end loads and the reduced system (per fiber, O(pz)).
  std::vector<double> response_below_, response_above_;  // u = A_loc^-1 e_1, w = A_loc^-1 e_n
  PartitionReducedSystem reduced_;
  std::vector<double> rhs_coupling_;                // [column][4][fiber]: b_below u_1, u_n, b_above w_1, w_n
  std::vector<double> end_values_, gathered_ends_;  // [4][fiber]: y_1, y_n, old v_1, v_n / [column][4][fiber]
  std::vector<double> reduced_ends_;                // [column][2][fiber]: the reduced rhs, then p_r, q_r
  std::vector<double> left_, right_;                // per fiber: the coefficients of u and w

  // petsc_cg
  PetscMat matrix_;
  PetscKsp ksp_;
  PetscVec x_, b_;
  PetscInt last_iterations_ = 0;
};

}  // namespace muscle_emg
