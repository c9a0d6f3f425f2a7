#pragma once
/// @file
/// Near-field line-source correction of needle electrodes (docs/volume.md, "Selective needles").
///
/// A lead-field sample weights every fiber node f by (T^T l)_f: the 3D mesh's view, several
/// fiber spacings coarse, so a needle sees a fiber beside it as blurred as the 3D element.
/// For the fibers near a needle this class replaces those weights by the fibers' line-source
/// weights, the potential at the needle of each fiber's membrane current in an infinite
/// homogeneous medium of the bidomain's total conductivity sigma = sigma_i + sigma_e:
///   phi(x_e) = sum_k I_k G(x_e - x_k),
///   G(r) = 1 / (4 pi s_t sqrt(s_l) sqrt(|r|^2/s_t + (d.r)^2 (1/s_l - 1/s_t)))
/// (s_l, s_t: sigma along and across the local fiber direction d, the fiber's tangent), and
///   I_k = c (-K Vm)_k,  c = a (sigma_i,along - sigma_i,across s_l / s_t),
/// -K the 1D linear-FEM second difference along the fiber's arc length (the monodomain's
/// operator; -(K Vm)_k = (V_{k+1}-V_k)/h_k - (V_k-V_{k-1})/h_{k-1}, no flux at the ends) and a
/// the cross-section the fiber represents (its share of the fiber grid). The lateral term
/// -sigma_i,across s_l/s_t is the homogenized model's intracellular current across the fibers:
/// div(sigma_i grad G) = (sigma_i,along - sigma_i,across s_l/s_t) d_d^2 G away from the source,
/// since div(sigma grad G) = 0 there (derivation in docs/volume.md). Because K is symmetric,
/// the weight of fiber node f is c (-K G)_f, the second difference of G along the fiber.
///
/// Blend: a fiber's closest distance rho to the needle gives b = 1 for rho <= R/2, the
/// smoothstep 3t^2 - 2t^3 of t = (R - rho)/(R/2) in between, 0 for rho >= R; its weights become
/// (1 - b) coarse + b line source. The line source responds to no uniform Vm; the coarse weights
/// do (the sum S_f of a fiber's weights: the zero-mean reference and the homogenized model's
/// local term -sigma_i,t/s_t v(x_e) at the needle). The sum of b_f S_f over the corrected fibers
/// is put back as one uniform weight u on every fiber node of the muscle, so a uniform Vm (a
/// resting muscle) still reads 0 and a single fiber's action potential couples to u only,
/// diluted over all fibers (docs/volume.md). Fibers on the muscle's outer fiber rows are not corrected
/// (their lateral intracellular current ends at the muscle's surface, which the line source
/// does not model), nor are grid electrodes.
///
/// The result is a fixed linear functional of Vm: per needle a sparse list of (owned fiber node,
/// weight change b (w_line - w_coarse)), added to the lead-field sample by add() with no
/// communication, and the uniform weight u, which the caller adds to its dense weights
/// (LeadFields: to W^-1 l on the touched 3D nodes, since each fiber node's trilinear weights
/// sum to 1), so that it costs nothing per sample.

#include <functional>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"

namespace muscle_emg {

/// The conductivities of the line-source weights [mS/cm].
struct LineSourceConductivity {
  double intracellular_along = 8.93, intracellular_across = 0.893;
  double total_along = 15.63, total_across = 7.593;  ///< sigma_i + sigma_e
  /// The volume conductor's: sigma_i and sigma_i + sigma_e along and across the fibers.
  static LineSourceConductivity of(const VolumeParameters& v) {
    return {v.sigma_i_along, v.sigma_i_across, v.sigma_i_along + v.sigma_e_along,
            v.sigma_i_across + v.sigma_e_across};
  }
  /// c / a: sigma_i,along - sigma_i,across s_l / s_t [mS/cm].
  double source_factor() const {
    return intracellular_along - intracellular_across * total_along / total_across;
  }
};

/// The anisotropic point-source Green's function G(r) [1/(mS/cm) / cm] of div(sigma grad G) = -delta,
/// sigma = s_t I + (s_l - s_t) d d^T (`direction` d a unit vector).
double anisotropic_point_source(const Point3& r, const Point3& direction, double along, double across);

/// Line-source weights of one fiber: `nodes` its node positions [cm] in order, `area` the
/// cross-section it represents at each node [cm^2]; weight[k] [mV per mV of Vm_k] = the
/// potential at `electrode` of the membrane current of a unit Vm at node k. Sums to zero.
std::vector<double> line_source_weights(const std::vector<Point3>& nodes, const std::vector<double>& area,
                                        const Point3& electrode, const LineSourceConductivity& sigma);

/// The blend b(rho) of the corrected and the coarse weights for a fiber at closest distance
/// `rho` from a needle, radius `radius` (b = 1 inside radius/2, smoothstep to 0 at radius).
double near_field_blend(double rho, double radius);

class NeedleNearField {
 public:
  /// The coarse weight (T^T l)_f of needle n at the owned fiber node (i, j, k) (global indices).
  using CoarseWeight = std::function<double(std::size_t n, PetscInt i, PetscInt j, PetscInt k)>;

  /// Collective (MPI_Allreduce: the element size, the near fibers' coarse sums, the counts). `needles`: the
  /// needle positions [cm] (electrodes 0 .. needles.size()-1, the same on every rank);
  /// `radius_elements`: R in lateral 3D element sizes h (the largest fiber spacing times
  /// volume.stride_across), 0 = off.
  NeedleNearField(const MuscleMesh& mesh, const std::vector<Point3>& needles, double radius_elements,
                  const LineSourceConductivity& sigma, const CoarseWeight& coarse);

  /// Not collective. partial[n] += this rank's near-field change of needle n from the owned
  /// fiber nodes' Vm (local order of fiber_dm()), without the uniform weight u.
  void add(const double* vm, double* partial) const;
  /// Not collective. weights[node] += needle n's near-field weight change at each owned fiber
  /// node (local order of fiber_dm()), without u: what add() applies, as dense weights.
  void add_weights(std::size_t n, double* weights) const;

  double radius() const { return radius_; }  ///< R [cm]
  /// Fibers (and fiber nodes) of needle n with a correction (b > 0), over all ranks.
  long fibers(std::size_t n) const { return fibers_[n]; }
  long nodes(std::size_t n) const { return nodes_[n]; }
  /// Wall time of the set-up on this rank [s].
  double setup_seconds() const { return setup_seconds_; }
  /// The uniform weight u of needle n on every fiber node [mV per mV].
  double uniform(std::size_t n) const { return uniform_[n]; }

 private:
  double start_ = 0.0, setup_seconds_ = 0.0;
  struct Needle {
    std::vector<PetscInt> node;  // local index into the owned fiber nodes
    std::vector<double> weight;  // b (w_line - w_coarse)
  };
  std::vector<Needle> needles_;
  std::vector<double> uniform_;  // u per needle
  std::vector<long> fibers_, nodes_;
  double radius_ = 0.0;
};

}  // namespace muscle_emg
