#include "muscle_emg/volume/lead_fields.hpp"

#include <fmt/format.h>
#include <mpi.h>
#include <petscdmda.h>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

LeadFields::LeadFields(const MuscleMesh& mesh, const Electrodes& electrodes,
                       ExtracellularPotential& potential, const FiberToVolume& map, double rtol,
                       const LineSourceConductivity& sigma)
    : mesh_(mesh), map_(map), comm_(mesh.comm()) {
  DM dm = mesh.volume_dm();
  const double start = MPI_Wtime();
  PureNeumannSolver& solver = potential.solver();
  PetscVec e, g, scaled;  // g: zero for the first electrode
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, e.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, scaled.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, g.out()));
  MUSCLE_EMG_PETSC(VecSet(g, 0.0));
  PetscVec local;
  MUSCLE_EMG_PETSC(DMCreateLocalVector(dm, local.out()));
  const GridBox& t = map.touched();
  touched_ = static_cast<std::size_t>(t.count());
  weights_.reserve(electrodes.size() * touched_);
  values_.resize(touched_);
  // Appends the touched box's values of the global Vec `v` (with its ghosts) to `out`.
  auto append_touched = [&](Vec v, std::vector<double>& out) {
    MUSCLE_EMG_PETSC(DMGlobalToLocalBegin(dm, v, INSERT_VALUES, local));
    MUSCLE_EMG_PETSC(DMGlobalToLocalEnd(dm, v, INSERT_VALUES, local));
    const PetscScalar*** w = nullptr;
    MUSCLE_EMG_PETSC(DMDAVecGetArrayRead(dm, local, &w));
    for (PetscInt k = t.zs; k < t.zs + t.nz; ++k)
      for (PetscInt j = t.ys; j < t.ys + t.ny; ++j)
        for (PetscInt i = t.xs; i < t.xs + t.nx; ++i) out.push_back(w[k][j][i]);
    MUSCLE_EMG_PETSC(DMDAVecRestoreArrayRead(dm, local, &w));
  };
  const std::size_t needles = electrodes.parameters().needles.size();
  for (std::size_t n = 0; n < electrodes.size(); ++n) {
    // r = e - m (1.e)/(1.m): the electrode made compatible with the zero-mean reference.
    electrodes.interpolation_vector(n, e);
    PetscScalar weight = 0.0;
    MUSCLE_EMG_PETSC(VecSum(e, &weight));
    MUSCLE_EMG_PETSC(VecAXPY(e, -weight / solver.volume(), solver.mass()));
    // g starts from the previous electrode's (a neighbour on a grid): away from both electrodes
    // the two lead fields are alike, which saves iterations.
    setup_iterations_ += solver.solve(e, g, rtol);
    PetscVec l;
    MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, l.out()));
    MUSCLE_EMG_PETSC(MatMult(potential.intracellular_matrix(), g, l));
    MUSCLE_EMG_PETSC(VecScale(l, -1.0));
    // The sampling weights: W^-1 l with the ghost values.
    MUSCLE_EMG_PETSC(VecPointwiseMult(scaled, l, map.inverse_weight()));
    append_touched(scaled, weights_);
    raw_.push_back(l.get());
    leads_.push_back(std::move(l));
  }
  for (const auto& needle : electrodes.parameters().needles) needle_names_.push_back(needle.name);
  const std::vector<Point3> tips(electrodes.positions().begin(),
                                 electrodes.positions().begin() + static_cast<std::ptrdiff_t>(needles));
  near_field_ = std::make_unique<NeedleNearField>(
      mesh, tips, electrodes.parameters().near_field, sigma,
      [this](std::size_t n, PetscInt i, PetscInt j, PetscInt k) { return coarse_weight(n, i, j, k); });
  // The uniform weight u of each corrected needle on every fiber node, as u on every touched 3D
  // node: the accumulated values of a rank sum to the sum of its fiber nodes' Vm.
  for (std::size_t n = 0; n < needles; ++n) {
    const double u = near_field_->uniform(n);
    for (std::size_t a = 0; a < touched_; ++a) weights_[n * touched_ + a] += u;
  }
  setup_seconds_ = MPI_Wtime() - start;
}

double LeadFields::coarse_weight(std::size_t n, PetscInt i, PetscInt j, PetscInt k) const {
  // The fiber-to-volume weights of FiberToVolume (one linear weight per axis: node i / s,
  // upper weight (i mod s) / s) against this electrode's W^-1 l on the touched nodes.
  const GridBox& t = map_.touched();
  const PetscInt s = mesh_.parameters().stride_across, sz = mesh_.parameters().stride_along;
  const PetscInt L = mesh_.sizes().layer_elements;
  const PetscInt index[3] = {i / s + L - t.xs, j / s + L - t.ys, k / sz - t.zs};
  const double upper[3] = {static_cast<double>(i % s) / s, static_cast<double>(j % s) / s,
                           static_cast<double>(k % sz) / sz};
  const double* w = weights_.data() + n * touched_;
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    double weight = 1.0;
    PetscInt a[3];
    for (int d = 0; d < 3; ++d) {
      const bool up = (c >> d) & 1;
      weight *= up ? upper[d] : 1.0 - upper[d];
      a[d] = index[d] + (up ? 1 : 0);
    }
    if (weight == 0.0) continue;  // the upper node may lie beyond the touched box
    sum += weight * w[(a[2] * t.ny + a[1]) * t.nx + a[0]];
  }
  return sum;
}

void LeadFields::enable_per_unit(std::vector<int> bucket, int buckets) {
  const GridBox& b = mesh_.fiber_box();
  MUSCLE_EMG_VERIFY(static_cast<PetscInt>(bucket.size()) == b.nx * b.ny, "one bucket per local fiber column");
  bucket_ = std::move(bucket);
  buckets_ = buckets;
  const std::size_t E = leads_.size(), nodes = static_cast<std::size_t>(b.count());
  const std::size_t needles = needle_names_.size();
  dense_.assign(nodes * E, 0.0);
  std::vector<double> column(nodes, 0.0);
  for (std::size_t e = 0; e < E; ++e) {
    // coarse_weight carries a needle's uniform weight u already (on the touched 3D nodes).
    std::fill(column.begin(), column.end(), 0.0);
    if (e < needles) near_field_->add_weights(e, column.data());
    std::size_t a = 0;
    for (PetscInt k = b.zs; k < b.zs + b.nz; ++k)
      for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
        for (PetscInt i = b.xs; i < b.xs + b.nx; ++i, ++a)
          dense_[a * E + e] = column[a] + coarse_weight(e, i, j, k);
  }
}

void LeadFields::sample_per_unit_partial(Vec fiber_vm, double rest, double* partial) const {
  MUSCLE_EMG_VERIFY(buckets_ > 0, "per-unit samples without enable_per_unit");
  const std::size_t E = leads_.size();
  std::fill(partial, partial + static_cast<std::size_t>(buckets_) * E, 0.0);
  VecReadView vm(fiber_vm);
  const GridBox& b = mesh_.fiber_box();
  const std::size_t columns = static_cast<std::size_t>(b.nx * b.ny);
  const double* w = dense_.data();
  for (std::size_t a = 0; a < static_cast<std::size_t>(vm.size()); ++a) {
    const double v = vm.data()[a] - rest;
    double* out = partial + static_cast<std::size_t>(bucket_[a % columns]) * E;
    const double* wa = w + a * E;
    for (std::size_t e = 0; e < E; ++e) out[e] += wa[e] * v;
  }
}

std::vector<double> LeadFields::sample_volume(Vec volume_vm) const {
  std::vector<double> values(leads_.size(), 0.0);
  if (values.empty()) return values;
  std::vector<PetscScalar> dots(leads_.size());
  MUSCLE_EMG_PETSC(VecMDot(volume_vm, static_cast<PetscInt>(raw_.size()), raw_.data(), dots.data()));
  for (std::size_t n = 0; n < values.size(); ++n) values[n] = PetscRealPart(dots[n]);
  return values;
}

void LeadFields::sample_partial(Vec fiber_vm, double* partial) const {
  VecReadView vm(fiber_vm);
  map_.accumulate_touched(vm.data(), values_.data());
  const double* x = values_.data();
  const std::size_t n = touched_;
  for (std::size_t e = 0; e < leads_.size(); ++e) {
    const double* w = weights_.data() + e * n;
    double sum = 0.0;
    for (std::size_t a = 0; a < n; ++a) sum += w[a] * x[a];
    partial[e] = sum;
  }
  near_field_->add(vm.data(), partial);
}

std::vector<double> LeadFields::sample(Vec fiber_vm) const {
  std::vector<double> values(leads_.size(), 0.0);
  sample_partial(fiber_vm, values.data());
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, comm_);
  return values;
}

}  // namespace muscle_emg

namespace muscle_emg {

std::string LeadFields::describe_near_field() const {
  if (needle_names_.empty()) return {};
  if (near_field_->radius() <= 0.0)
    return "needles without near-field correction (electrodes.near_field 0); ";
  std::string text = fmt::format(
      "needle near-field line-source correction within {:.3g} cm (set-up {:.3g} s):", near_field_->radius(),
      near_field_->setup_seconds());
  for (std::size_t n = 0; n < needle_names_.size(); ++n)
    text += fmt::format(" {} {} fibers ({} fiber nodes){}", needle_names_[n], near_field_->fibers(n),
                        near_field_->nodes(n), n + 1 < needle_names_.size() ? "," : "");
  return text + "; ";
}

nlohmann::json LeadFields::near_field_summary() const {
  nlohmann::json records = nlohmann::json::array();
  for (std::size_t n = 0; n < needle_names_.size(); ++n)
    records.push_back({{"name", needle_names_[n]},
                       {"radius_cm", near_field_->radius()},
                       {"fibers", near_field_->fibers(n)},
                       {"fiber_nodes", near_field_->nodes(n)},
                       {"setup_seconds", near_field_->setup_seconds()}});
  return records;
}

}  // namespace muscle_emg
