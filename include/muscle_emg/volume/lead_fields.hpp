#pragma once
/// @file
/// Electrode signals by reciprocity (lead fields): each electrode's value is a fixed linear
/// functional of the fibers' Vm, computed once and then sampled for a dot product.
///
/// With the discrete system A phi = -B v of ExtracellularPotential (A = K(sigma_i + sigma_e),
/// B = K(sigma_i), both symmetric with the constants as null space), v = T Vm the
/// fiber-to-volume map and phi shifted to zero volume mean (phi = P x, P = I - 1 m^T/(m.1),
/// m the lumped mass), an electrode with interpolation weights e reads
///   e . phi = r . x,  r = P^T e = e - m (1.e)/(1.m)   (1.r = 0: r lies in the range of A)
///           = (A g) . x = g . A x = -g . B v = l . v,  with A g = r and l = -B g.
/// g is determined up to a constant, which B 1 = 0 removes. So one solve of A g = r per
/// electrode (the same operator and AMG as the full solve) gives its lead vector l on the 3D
/// nodes, and a sample is l . (T Vm). docs/volume.md has the derivation with layers and
/// curved elements. A bipolar channel is the difference of two lead vectors, i.e. of two
/// samples.
///
/// Storage and cost: per electrode the lead vector on the 3D nodes (8 bytes per 3D node, not
/// per fiber node: T^T l has as many entries as fiber nodes, 10-27x more at the usual
/// strides), kept in the ghosted local layout as W^-1 l (W the map's weight sums). A sample is
/// the rank's own part of the fiber-to-volume accumulation (FiberToVolume::accumulate_touched,
/// sum-factorized, no communication) and E dot products over the 3D nodes it touches: sample_partial() leaves
/// the sum over ranks to the caller, who reduces many samples in one MPI_Allreduce (EmgPhase).
///
/// Needles (electrodes 0 .. needles-1) get the near-field line-source correction of
/// NeedleNearField when `electrodes.near_field` > 0: the coarse weights (T^T l)_f of the fibers
/// within R are blended into their line-source weights, a sparse weight change per near-fiber
/// node added in sample_partial() (no communication).

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/petsc.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"
#include "muscle_emg/volume/fiber_to_volume.hpp"
#include "muscle_emg/volume/needle_near_field.hpp"

namespace muscle_emg {

class LeadFields {
 public:
  /// Collective. One solve per electrode with `potential`'s operator and preconditioner at
  /// relative tolerance `rtol` (the AMG is set up by the first solve if it was not yet).
  /// Keeps references to `map`; `potential`'s phi_e is untouched. `sigma`: the conductivities of
  /// the needles' near-field correction (those of `potential`; radius electrodes.parameters().near_field).
  LeadFields(const MuscleMesh& mesh, const Electrodes& electrodes, ExtracellularPotential& potential,
             const FiberToVolume& map, double rtol, const LineSourceConductivity& sigma);

  std::size_t size() const { return leads_.size(); }
  /// Lead vector l of electrode n (a global Vec of volume_dm()) [mV per mV of v].
  Vec lead(std::size_t n) const { return leads_[n]; }

  /// Not collective. This rank's share of every electrode's phi_e [mV] from the fibers' Vm
  /// [mV] (a global Vec of fiber_dm()) into partial[0..size()): summed over ranks, the samples.
  void sample_partial(Vec fiber_vm, double* partial) const;
  /// Collective. phi_e [mV] at every electrode (sample_partial summed), the same on every rank.
  std::vector<double> sample(Vec fiber_vm) const;
  /// Collective. The same from Vm already on the 3D nodes (a global Vec of volume_dm()), without
  /// the needles' near-field correction (it needs the fibers' Vm): the full solve's values.
  std::vector<double> sample_volume(Vec volume_vm) const;

  /// Per-unit signals (electrodes.per_unit). phi_e is linear in Vm and each fiber belongs to one
  /// motor unit, so electrode e's sample splits exactly into unit sums,
  ///   phi_e = sum_f w_ef Vm_f = sum_u sum_(f in u) w_ef (Vm_f - V_rest)   (sum_f w_ef = 0),
  /// w_ef the electrode's weight on fiber node f (the coarse weight (T^T l)_f, plus u and the
  /// near-field change for a needle). Not collective: sets up the dense weights (E per owned
  /// fiber node) and `bucket[c]`, the bucket of the rank's c-th fiber column (local order i
  /// fastest; 0 .. buckets-1: a unit, or one bucket for fibers without a unit).
  void enable_per_unit(std::vector<int> bucket, int buckets);
  int buckets() const { return buckets_; }
  /// Not collective. This rank's share of every bucket's signal at every electrode,
  /// partial[b * size() + e], from the fibers' Vm [mV] relative to `rest` [mV].
  void sample_per_unit_partial(Vec fiber_vm, double rest, double* partial) const;

  /// Not collective. The coarse weight (T^T l)_f of electrode n at the owned fiber node (i, j, k)
  /// (global indices): what a sample without the near-field correction gives that node (with
  /// it, plus the needle's uniform weight u of NeedleNearField, which the dense weights carry).
  double coarse_weight(std::size_t n, PetscInt i, PetscInt j, PetscInt k) const;
  /// The needles' near-field correction (radius, fibers and nodes per needle).
  const NeedleNearField& near_field() const { return *near_field_; }
  /// For run.log: which needles are corrected, R, and the fibers and fiber nodes each uses.
  std::string describe_near_field() const;
  /// The same for summary.json: one record per needle {name, radius_cm, fibers, fiber_nodes}.
  nlohmann::json near_field_summary() const;

  /// Wall time of the lead-field solves [s] and their GMRES iterations in all.
  double setup_seconds() const { return setup_seconds_; }
  long setup_iterations() const { return setup_iterations_; }

 private:
  const MuscleMesh& mesh_;
  const FiberToVolume& map_;
  MPI_Comm comm_;
  std::vector<PetscVec> leads_;
  std::vector<Vec> raw_;                // the same handles, for VecMDot
  std::vector<double> weights_;         // [electrode][3D node of map.touched()]: W^-1 l
  std::size_t touched_ = 0;             // 3D nodes in map.touched()
  mutable std::vector<double> values_;  // scratch: the rank's part of the accumulated Vm
  std::unique_ptr<NeedleNearField> near_field_;
  std::vector<std::string> needle_names_;
  std::vector<double> dense_;  // per-unit: [owned fiber node][electrode] weights w_ef
  std::vector<int> bucket_;    // per-unit: bucket of each local fiber column
  int buckets_ = 0;
  double setup_seconds_ = 0.0;
  long setup_iterations_ = 0;
};

}  // namespace muscle_emg
