#include "muscle_emg/volume/electrodes.hpp"

#include <fmt/format.h>
#include <cmath>
#include <limits>
#include <numbers>

#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/volume/hexahedral_elements.hpp"

namespace muscle_emg {

void ElectrodeParameters::declare(ParameterRegistry& r) {
  r.records("electrodes.needles", "Point electrodes inside the mesh (intramuscular EMG); none by default.");
  r.string("electrodes.needles[].name", std::nullopt, "Name of the needle electrode.");
  r.reals("electrodes.needles[].position", Dimension::length, {}, Range::magnitude(1000),
          "Position [x, y, z] of the electrode; within 10 m of the origin (far outside any mesh).");
  r.records("electrodes.grids", "Electrode grids on a lateral surface face (HD-EMG); none by default.");
  r.string("electrodes.grids[].name", std::nullopt, "Name of the grid.");
  r.choice("electrodes.grids[].face", {"x-", "x+", "y-", "y+"}, "y+",
           "Surface face of the 3D mesh the grid lies on (y+: the top).");
  r.integer("electrodes.grids[].rows", 8, Range::at_least(1, 1000),
            "Electrode rows, along the fibers (z); at most 1000 (HD-EMG grids have up to about 30).");
  r.integer("electrodes.grids[].columns", 8, Range::at_least(1, 1000),
            "Electrode columns, across the fibers; at most 1000, as rows.");
  r.real("electrodes.grids[].spacing", Dimension::length, 0.4, Range::between(1e-4, 100),
         "Centre-to-centre distance of neighbouring electrodes; 1 um to 1 m, as the muscle's extent.");
  r.reals("electrodes.grids[].centre", Dimension::length, {}, Range::magnitude(1000),
          "Grid centre [across, along]: the in-face coordinate across the fibers (x on y faces, y on x "
          "faces) and z; default the face's middle. Within 10 m, as a needle.");
  r.real("electrodes.grids[].orientation", Dimension::none, 0.0, Range::between(-360, 360),
         "Rotation of the grid in its face [degrees]; 0 puts the rows along the fibers.");
  r.choice("electrodes.grids[].montage", {"monopolar", "bipolar"}, "bipolar",
           "bipolar also records the differences of neighbouring rows (along the fibers).");
}

ElectrodeParameters ElectrodeParameters::from(const ScenarioView& s) {
  ElectrodeParameters p;
  for (const auto& n : s.records("electrodes.needles")) {
    const auto x = n.reals("position");
    if (x.size() != 3) n.fail("position", std::to_string(x.size()) + " coordinates", "[x, y, z]");
    p.needles.push_back({n.string("name"), {x[0], x[1], x[2]}});
  }
  for (const auto& g : s.records("electrodes.grids")) {
    Grid grid;
    grid.name = g.string("name");
    grid.face = g.string("face");
    grid.rows = static_cast<int>(g.integer("rows"));
    grid.columns = static_cast<int>(g.integer("columns"));
    grid.spacing = g.real("spacing");
    grid.centre_along = 0.5 * s.real("geometry.length");
    if (g.given("centre")) {
      const auto c = g.reals("centre");
      if (c.size() != 2) g.fail("centre", std::to_string(c.size()) + " coordinates", "[across, along]");
      grid.centre_across = c[0];
      grid.centre_along = c[1];
    }
    grid.orientation = g.real("orientation");
    grid.bipolar = g.string("montage") == "bipolar";
    p.grids.push_back(grid);
  }
  return p;
}

namespace {

// The element of `elements` (restricted to `candidates`) that holds the point: face == -1 a
// point inside (p matched in all three components), else on face axis `face / 2` at reference
// value face % 2 (p matched in the two other components).
template <typename Range>
bool find_element(const HexElements& elements, const Range& candidates, const Point3& p, int face,
                  PetscInt element[3], Point3& reference) {
  const double slack = 1e-9;
  for (const auto& [ex, ey, ez] : candidates) {
    const auto x = elements.corners(ex, ey, ez);
    bool outside = false;
    for (int i = 0; i < 3 && !outside; ++i) {
      if (face >= 0 && i == face / 2) continue;
      double lo = x[0][i], hi = x[0][i];
      for (const auto& c : x) lo = std::min(lo, c[i]), hi = std::max(hi, c[i]);
      const double pad = 1e-9 * (hi - lo) + 1e-12;
      outside = p[i] < lo - pad || p[i] > hi + pad;
    }
    if (outside) continue;
    Point3 r;
    const bool converged =
        face < 0 ? trilinear::invert(x, p, r) : trilinear::invert(x, p, r, face / 2, face % 2);
    if (!converged) continue;
    if (r[0] < -slack || r[0] > 1 + slack || r[1] < -slack || r[1] > 1 + slack || r[2] < -slack ||
        r[2] > 1 + slack)
      continue;
    for (double& c : r) c = std::clamp(c, 0.0, 1.0);
    element[0] = ex, element[1] = ey, element[2] = ez;
    reference = r;
    return true;
  }
  return false;
}

}  // namespace

Electrodes::Electrodes(const MuscleMesh& mesh, const ElectrodeParameters& p) : mesh_(mesh), parameters_(p) {
  const HexElements elements(mesh.volume_dm());
  struct Target {
    Point3 point;
    int face;  // -1 inside, else 2 * axis + side
  };
  std::vector<Target> targets;
  for (const auto& n : p.needles) {
    targets.push_back({n.position, -1});
    labels_.push_back("needle " + n.name);
  }
  for (const auto& g : p.grids) {
    grid_offsets_.push_back(targets.size());
    const int axis = g.face[0] == 'x' ? 0 : 1;  // the face's normal axis
    const int side = g.face[1] == '+' ? 1 : 0;
    const int across = 1 - axis;
    const double angle = g.orientation * std::numbers::pi / 180.0;
    for (int row = 0; row < g.rows; ++row)
      for (int column = 0; column < g.columns; ++column) {
        const double du = (column - 0.5 * (g.columns - 1)) * g.spacing;
        const double dv = (row - 0.5 * (g.rows - 1)) * g.spacing;
        Point3 q{0.0, 0.0, 0.0};
        q[across] = g.centre_across + du * std::cos(angle) - dv * std::sin(angle);
        q[2] = g.centre_along + du * std::sin(angle) + dv * std::cos(angle);
        targets.push_back({q, 2 * axis + side});
        labels_.push_back(fmt::format("grid {}[{},{}]", g.name, row, column));
      }
  }

  // Candidate elements: all owned ones for needles, the owned boundary layer for a face.
  std::vector<std::array<PetscInt, 3>> inside, faces[4];
  const auto& E = elements.counts();
  elements.for_each([&](PetscInt ex, PetscInt ey, PetscInt ez) {
    inside.push_back({ex, ey, ez});
    if (ex == 0) faces[0].push_back({ex, ey, ez});
    if (ex == E[0] - 1) faces[1].push_back({ex, ey, ez});
    if (ey == 0) faces[2].push_back({ex, ey, ez});
    if (ey == E[1] - 1) faces[3].push_back({ex, ey, ez});
  });

  int rank = 0;
  MPI_Comm_rank(mesh.comm(), &rank);
  const std::size_t n = targets.size();
  std::vector<int> claim(n, std::numeric_limits<int>::max());
  std::vector<Located> found(n);
  for (std::size_t e = 0; e < n; ++e) {
    const Target& t = targets[e];
    if (find_element(elements, t.face < 0 ? inside : faces[t.face], t.point, t.face, found[e].element,
                     found[e].reference)) {
      claim[e] = rank;
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, claim.data(), static_cast<int>(n), MPI_INT, MPI_MIN, mesh.comm());
  std::vector<double> xyz(3 * n, 0.0);
  for (std::size_t e = 0; e < n; ++e) {
    if (claim[e] == std::numeric_limits<int>::max()) {
      const Point3& q = targets[e].point;
      throw InputError(fmt::format("electrodes: {} at ({:g}, {:g}, {:g}) cm lies outside the 3D mesh{}",
                                   labels_[e], q[0], q[1], q[2], targets[e].face < 0 ? "" : " face"));
    }
    if (claim[e] != rank) continue;
    const Located& l = found[e];
    owned_.emplace_back(e, l);
    const Point3 x = trilinear::map(elements.corners(l.element[0], l.element[1], l.element[2]), l.reference);
    for (int i = 0; i < 3; ++i) xyz[3 * e + i] = x[i];
  }
  MPI_Allreduce(MPI_IN_PLACE, xyz.data(), static_cast<int>(3 * n), MPI_DOUBLE, MPI_SUM, mesh.comm());
  for (std::size_t e = 0; e < n; ++e) positions_.push_back({xyz[3 * e], xyz[3 * e + 1], xyz[3 * e + 2]});
  MUSCLE_EMG_PETSC(DMCreateLocalVector(mesh.volume_dm(), local_.out()));
}

std::vector<double> Electrodes::sample(Vec phi_e) const {
  DM dm = mesh_.volume_dm();
  MUSCLE_EMG_PETSC(DMGlobalToLocalBegin(dm, phi_e, INSERT_VALUES, local_));
  MUSCLE_EMG_PETSC(DMGlobalToLocalEnd(dm, phi_e, INSERT_VALUES, local_));
  std::vector<double> values(size(), 0.0);
  const PetscScalar*** v = nullptr;
  MUSCLE_EMG_PETSC(DMDAVecGetArrayRead(dm, local_, &v));
  for (const auto& [e, l] : owned_) {
    const auto w = trilinear::shape(l.reference);
    double sum = 0.0;
    for (int a = 0; a < 8; ++a)
      sum += w[a] * v[l.element[2] + ((a >> 2) & 1)][l.element[1] + ((a >> 1) & 1)][l.element[0] + (a & 1)];
    values[e] = sum;
  }
  MUSCLE_EMG_PETSC(DMDAVecRestoreArrayRead(dm, local_, &v));
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
                mesh_.comm());
  return values;
}

}  // namespace muscle_emg
