#include "muscle_emg/volume/needle_near_field.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace muscle_emg {

namespace {

Point3 minus(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Point3& a) { return std::sqrt(dot(a, a)); }
Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

double anisotropic_point_source(const Point3& r, const Point3& d, double along, double across) {
  const double along_d = dot(r, d);
  const double q = dot(r, r) / across + along_d * along_d * (1.0 / along - 1.0 / across);
  return 1.0 / (4.0 * std::numbers::pi * across * std::sqrt(along) * std::sqrt(q));
}

std::vector<double> line_source_weights(const std::vector<Point3>& nodes, const std::vector<double>& area,
                                        const Point3& electrode, const LineSourceConductivity& sigma) {
  const std::size_t n = nodes.size();
  std::vector<double> weight(n, 0.0);
  if (n < 2) return weight;
  std::vector<double> green(n);
  for (std::size_t k = 0; k < n; ++k) {
    // The local fiber direction: the tangent of the fiber's polyline (one-sided at the ends).
    const Point3 t = minus(nodes[std::min(k + 1, n - 1)], nodes[k == 0 ? 0 : k - 1]);
    const double length = norm(t);
    const Point3 d{t[0] / length, t[1] / length, t[2] / length};
    // Regularized within the fiber's own radius sqrt(a / pi): the needle sees a fiber's
    // current as if from no closer than its surface (the correction's limit, docs/volume.md).
    Point3 r = minus(electrode, nodes[k]);
    const double floor = std::sqrt(area[k] / std::numbers::pi), rho = norm(r);
    if (rho < floor) {
      const Point3 lateral = minus(r, Point3{dot(r, d) * d[0], dot(r, d) * d[1], dot(r, d) * d[2]});
      const double l = norm(lateral);
      // Push the point out across the fiber to the radius (any direction when on the axis).
      const Point3 e = l > 0.0 ? Point3{lateral[0] / l, lateral[1] / l, lateral[2] / l}
                               : (std::abs(d[0]) < 0.9 ? Point3{1, 0, 0} : Point3{0, 1, 0});
      const double along_d = dot(r, d), out = std::sqrt(std::max(floor * floor - along_d * along_d, 0.0));
      r = {along_d * d[0] + out * e[0], along_d * d[1] + out * e[1], along_d * d[2] + out * e[2]};
    }
    green[k] = anisotropic_point_source(r, d, sigma.total_along, sigma.total_across);
  }
  // The 1D linear-FEM stiffness on the arc length, element by element: weight = c (-K G), the
  // membrane current of node k being c (-K Vm)_k with c = a (sigma_i,l - sigma_i,t s_l / s_t).
  const double factor = sigma.source_factor();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = norm(minus(nodes[k + 1], nodes[k]));
    const double c = factor * 0.5 * (area[k] + area[k + 1]) / h;
    const double flux = c * (green[k + 1] - green[k]);
    weight[k] += flux;
    weight[k + 1] -= flux;
  }
  return weight;
}

double near_field_blend(double rho, double radius) {
  if (radius <= 0.0 || rho >= radius) return 0.0;
  const double inner = 0.5 * radius;
  if (rho <= inner) return 1.0;
  const double t = (radius - rho) / (radius - inner);
  return t * t * (3.0 - 2.0 * t);
}

NeedleNearField::NeedleNearField(const MuscleMesh& mesh, const std::vector<Point3>& needles,
                                 double radius_elements, const LineSourceConductivity& sigma,
                                 const CoarseWeight& coarse)
    : start_(MPI_Wtime()),
      needles_(needles.size()),
      uniform_(needles.size(), 0.0),
      fibers_(needles.size(), 0),
      nodes_(needles.size(), 0) {
  const GridBox& b = mesh.fiber_box();
  const MeshSizes& m = mesh.sizes();
  const PetscInt Nz = static_cast<PetscInt>(m.fiber_nodes);
  auto interior = [&](PetscInt i, PetscInt j) {
    return i > 0 && j > 0 && i + 1 < m.fibers_x && j + 1 < m.fibers_y;
  };
  // h: the largest lateral 3D element edge, stride_across times the largest fiber spacing.
  double spacing = 0.0;
  for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
    for (PetscInt i = b.xs; i < b.xs + b.nx; ++i) {
      if (!interior(i, j)) continue;
      for (PetscInt k : {PetscInt{0}, Nz / 2, Nz - 1}) {
        const Point3 p = mesh.fiber_point(i, j, k);
        spacing = std::max({spacing, norm(minus(mesh.fiber_point(i + 1, j, k), p)),
                            norm(minus(mesh.fiber_point(i, j + 1, k), p))});
      }
    }
  MPI_Allreduce(MPI_IN_PLACE, &spacing, 1, MPI_DOUBLE, MPI_MAX, mesh.comm());
  radius_ = radius_elements * spacing * mesh.parameters().stride_across;
  if (radius_ > 0.0 && !needles.empty()) {
    // Pass 1: the near fibers (b > 0) and the sums of their coarse weights over the whole
    // fiber (a fiber may be split along z over ranks: one MPI_Allreduce of Fx Fy values per
    // needle, at set-up only).
    struct Near {
      std::size_t needle;
      PetscInt i, j;
      double blend;
    };
    std::vector<Near> near;
    const std::size_t columns = static_cast<std::size_t>(m.fibers_x * m.fibers_y);
    std::vector<double> sums(needles.size() * columns, 0.0);
    const double length = norm(minus(mesh.fiber_point(b.xs, b.ys, Nz - 1), mesh.fiber_point(b.xs, b.ys, 0)));
    const PetscInt stride = std::clamp<PetscInt>(
        static_cast<PetscInt>(0.25 * radius_ / std::max(length / static_cast<double>(Nz - 1), 1e-12)), 1,
        std::max<PetscInt>(Nz - 1, 1));
    auto may_be_near = [&](PetscInt i, PetscInt j, const Point3& x) {
      Point3 previous = mesh.fiber_point(i, j, 0);
      double d_previous = norm(minus(previous, x));
      for (PetscInt k = std::min(stride, Nz - 1);; k = std::min(k + stride, Nz - 1)) {
        const Point3 p = mesh.fiber_point(i, j, k);
        const double d = norm(minus(p, x));
        if (std::min(d, d_previous) - norm(minus(p, previous)) < radius_) return true;
        if (k == Nz - 1) return false;
        previous = p;
        d_previous = d;
      }
    };
    for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
      for (PetscInt i = b.xs; i < b.xs + b.nx; ++i) {
        if (!interior(i, j)) continue;
        for (std::size_t n = 0; n < needles.size(); ++n) {
          // The whole fiber's closest distance (every rank of the fiber column finds the same b),
          // after a filter on every m-th node: a node between two samples lies within their
          // chord of the nearer one (for fibers straight over m nodes, which span R/4).
          if (!may_be_near(i, j, needles[n])) continue;
          double rho = std::numeric_limits<double>::infinity();
          for (PetscInt k = 0; k < Nz; ++k)
            rho = std::min(rho, norm(minus(mesh.fiber_point(i, j, k), needles[n])));
          const double blend = near_field_blend(rho, radius_);
          if (blend == 0.0) continue;
          near.push_back({n, i, j, blend});
          double& sum = sums[n * columns + static_cast<std::size_t>(j * m.fibers_x + i)];
          for (PetscInt k = b.zs; k < b.zs + b.nz; ++k) sum += coarse(n, i, j, k);
        }
      }
    MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM, mesh.comm());
    // u: the corrected fibers' b S spread over every fiber node of the muscle (a resting muscle reads 0).
    for (const Near& f : near)
      uniform_[f.needle] +=
          f.blend * sums[f.needle * columns + static_cast<std::size_t>(f.j * m.fibers_x + f.i)];
    MPI_Allreduce(MPI_IN_PLACE, uniform_.data(), static_cast<int>(uniform_.size()), MPI_DOUBLE, MPI_SUM,
                  mesh.comm());
    // Every rank of a fiber column added b S of that fiber: divide by the column's ranks (pz).
    for (double& u : uniform_)
      u /= static_cast<double>(mesh.decomposition().pz) * static_cast<double>(m.fiber_grid_nodes());
    // Pass 2: the weight changes b (w_line - w_coarse).
    std::vector<Point3> nodes(static_cast<std::size_t>(Nz));
    std::vector<double> area(nodes.size());
    for (const Near& f : near) {
      for (PetscInt k = 0; k < Nz; ++k) {
        nodes[static_cast<std::size_t>(k)] = mesh.fiber_point(f.i, f.j, k);
        // The cross-section the fiber represents: the cell spanned by half the distances to
        // its neighbours on each side (the fiber spacing squared on a uniform grid).
        const Point3 ex = minus(mesh.fiber_point(f.i + 1, f.j, k), mesh.fiber_point(f.i - 1, f.j, k));
        const Point3 ey = minus(mesh.fiber_point(f.i, f.j + 1, k), mesh.fiber_point(f.i, f.j - 1, k));
        area[static_cast<std::size_t>(k)] = 0.25 * norm(cross(ex, ey));
      }
      const std::vector<double> line = line_source_weights(nodes, area, needles[f.needle], sigma);
      Needle& needle = needles_[f.needle];
      for (PetscInt k = b.zs; k < b.zs + b.nz; ++k) {
        needle.node.push_back(((k - b.zs) * b.ny + (f.j - b.ys)) * b.nx + (f.i - b.xs));
        needle.weight.push_back(f.blend *
                                (line[static_cast<std::size_t>(k)] - coarse(f.needle, f.i, f.j, k)));
      }
      if (b.zs == 0) ++fibers_[f.needle];  // counted once, by the rank that holds the fiber's start
      nodes_[f.needle] += b.nz;
    }
  }
  // Sorted by fiber node: add() then reads Vm in memory order.
  for (Needle& needle : needles_) {
    std::vector<std::size_t> order(needle.node.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t c) { return needle.node[a] < needle.node[c]; });
    Needle sorted;
    for (std::size_t q : order) {
      sorted.node.push_back(needle.node[q]);
      sorted.weight.push_back(needle.weight[q]);
    }
    needle = std::move(sorted);
  }
  std::vector<long> counts(fibers_);
  counts.insert(counts.end(), nodes_.begin(), nodes_.end());
  MPI_Allreduce(MPI_IN_PLACE, counts.data(), static_cast<int>(counts.size()), MPI_LONG, MPI_SUM, mesh.comm());
  std::copy(counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(needles.size()), fibers_.begin());
  std::copy(counts.begin() + static_cast<std::ptrdiff_t>(needles.size()), counts.end(), nodes_.begin());
  setup_seconds_ = MPI_Wtime() - start_;
}

void NeedleNearField::add_weights(std::size_t n, double* weights) const {
  if (needles_.empty() || radius_ <= 0.0) return;
  const Needle& needle = needles_[n];
  for (std::size_t q = 0; q < needle.node.size(); ++q) weights[needle.node[q]] += needle.weight[q];
}

void NeedleNearField::add(const double* vm, double* partial) const {
  if (needles_.empty() || radius_ <= 0.0) return;
  for (std::size_t n = 0; n < needles_.size(); ++n) {
    const Needle& needle = needles_[n];
    double sum = 0.0;
    for (std::size_t q = 0; q < needle.node.size(); ++q) sum += needle.weight[q] * vm[needle.node[q]];
    partial[n] += sum;
  }
}

}  // namespace muscle_emg
