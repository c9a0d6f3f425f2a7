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
  r.real("electrodes.interval", Dimension::time, 0.05, Range::positive(3.6e6),
         "Time between electrode samples, a multiple of fiber.dt_splitting (the default 0.05 ms, 20 kHz, "
         "becomes the longest multiple within it); sampled from lead fields, independent of volume.dt. At "
         "most 1 h.");
  r.real("electrodes.rtol", Dimension::none, 1e-8, Range::between(1e-14, 1e-4),
         "Relative tolerance of the lead-field solves (one per electrode at start-up).");
  r.real("electrodes.near_field", Dimension::none, 3.0, Range::between(0, 100),
         "Radius R of the needles' near-field correction, in lateral 3D element sizes (fiber spacing times "
         "volume.stride_across): the fibers within R are sampled by their line-source weights (fully within "
         "R/2, blended to the 3D mesh's weights at R; docs/volume.md). 0 turns it off.");
  r.boolean(
      "electrodes.per_unit", false,
      "Also record each motor unit's own signal at every electrode (emg.h5 /per_unit/phi_e: the exact "
      "decomposition of phi_e by unit, summing to /phi_e; docs/volume.md). Costs one weight per fiber node "
      "and electrode in memory and units x electrodes values per sample in emg.h5 (the dry run sizes both).");
}

std::size_t ElectrodeParameters::size() const {
  std::size_t n = needles.size();
  for (const auto& g : grids) n += static_cast<std::size_t>(g.rows) * static_cast<std::size_t>(g.columns);
  return n;
}

ElectrodeParameters ElectrodeParameters::from(const ScenarioView& s) {
  ElectrodeParameters p;
  for (const auto& n : s.records("electrodes.needles")) {
    const auto x = n.reals("position");
    if (x.size() != 3) n.fail("position", std::to_string(x.size()) + " coordinates", "[x, y, z]");
    p.needles.push_back({n.string("name"), {x[0], x[1], x[2]}});
  }
  const auto grids = s.records("electrodes.grids");
  for (const auto& g : grids) {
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
  p.rtol = s.real("electrodes.rtol");
  p.near_field = s.real("electrodes.near_field");
  p.per_unit = s.boolean("electrodes.per_unit");
  if (p.per_unit && !s.boolean("motor_units.enabled"))
    s.fail("electrodes.per_unit", "per-unit signals need motor units",
           "motor_units.enabled: true, or false here");
  p.interval = s.real("electrodes.interval");
  const double step = s.real("fiber.dt_splitting");
  const double ratio = p.interval / step;
  // The default (20 kHz) becomes the longest whole number of splitting steps within it (3 us:
  // 48 us, 20.8 kHz); a value given must be a multiple, so that the rate is the one asked for.
  if (!s.given("electrodes.interval"))
    p.interval = std::max(1.0, std::floor(ratio + 1e-9)) * step;
  else if (std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio) || std::round(ratio) < 1) {
    const double lo = std::max(1.0, std::floor(ratio)) * step,
                 hi = (std::max(1.0, std::floor(ratio)) + 1) * step;
    s.fail("electrodes.interval",
           fmt::format("{:g} us is not a multiple of the splitting step fiber.dt_splitting = {:g} us",
                       1e3 * p.interval, 1e3 * step),
           fmt::format("a multiple of {:g} us, e.g. {:g} us or {:g} us", 1e3 * step, 1e3 * lo, 1e3 * hi));
  }
  if (p.size() == 0) return p;

  // Every electrode inside the mesh (a grid within its face), checked here so that --dry-run
  // and the run stop before any output, at the key that places the electrode.
  // A mesh file's geometry is read only by the run's ranks, each its own part: electrodes on it
  // are located (and an electrode outside it reported) when the 3D phase is built.
  if (s.string("geometry.shape") == "file") return p;
  const MeshParameters mesh = MeshParameters::from(s);
  const std::vector<ElectrodeSite> sites = locate_electrodes(mesh, p);
  const auto needles = s.records("electrodes.needles");
  for (std::size_t n = 0; n < sites.size(); ++n) {
    if (sites[n].found) continue;
    const Point3& q = sites[n].target;
    if (n < p.needles.size()) {
      needles[n].fail(
          "position",
          fmt::format("{} at ({:g}, {:g}, {:g}) cm lies outside the 3D mesh (muscle and tissue layers)",
                      sites[n].label, q[0], q[1], q[2]),
          "a point inside the muscle or its layers");
    }
    std::size_t g = 0,
                end = p.needles.size() + static_cast<std::size_t>(p.grids[0].rows * p.grids[0].columns);
    while (n >= end) {
      ++g;
      end += static_cast<std::size_t>(p.grids[g].rows * p.grids[g].columns);
    }
    const Grid& grid = p.grids[g];
    const int across = grid.face[0] == 'x' ? 1 : 0;
    const double extent = across == 0 ? mesh.geometry.width : mesh.geometry.height;
    double depth = 0.0;
    for (const auto& layer : mesh.layers) depth += layer.thickness;
    const std::string face_size =
        mesh.geometry.shape == Shape::cuboid
            ? fmt::format("{:g} cm across ({} in [{:g}, {:g}] cm) by {:g} cm along z", extent + 2 * depth,
                          across == 0 ? "x" : "y", -0.5 * extent - depth, 0.5 * extent + depth,
                          mesh.geometry.length)
            : fmt::format("a quarter of the circumference across by {:g} cm along z", mesh.geometry.length);
    const bool centre_outside = grid.centre_along < 0 || grid.centre_along > mesh.geometry.length;
    grids[g].fail(
        centre_outside ? "centre" : "spacing",
        fmt::format("{} at ({} {:g}, z {:g}) cm lies beyond the face {}, which is {}: a {} x {} grid at "
                    "{:g} cm spacing does not fit there",
                    sites[n].label, across == 0 ? "x" : "y", q[across], q[2], grid.face, face_size, grid.rows,
                    grid.columns, grid.spacing),
        "a grid whose rows and columns fit on the face (fewer electrodes, a smaller spacing or "
        "another centre)");
  }
  return p;
}

namespace {

// The element among `candidates` that holds the point: face == -1 a point inside (p matched
// in all three components), else on face axis `face / 2` at reference value face % 2 (p
// matched in the two other components).
template <typename CornersOf>
bool find_element(const std::vector<std::array<PetscInt, 3>>& candidates, const CornersOf& corners,
                  const Point3& p, int face, PetscInt element[3], Point3& reference) {
  const double slack = 1e-9;
  for (const auto& [ex, ey, ez] : candidates) {
    const auto x = corners(ex, ey, ez);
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

std::vector<ElectrodeSite> locate_electrodes(const MeshParameters& mesh, const ElectrodeParameters& p,
                                             const std::function<Point3(PetscInt, PetscInt, PetscInt)>& node,
                                             const GridBox* owned) {
  std::vector<ElectrodeSite> sites;
  for (const auto& n : p.needles) sites.push_back({"needle " + n.name, n.position, -1});
  for (const auto& g : p.grids) {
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
        sites.push_back({fmt::format("grid {}[{},{}]", g.name, row, column), q, 2 * axis + side});
      }
  }
  const MeshSizes m = MeshSizes::of(mesh);
  const PetscInt ex_count = m.volume_x - 1, ey_count = m.volume_y - 1, ez_count = m.elements_z;
  const double hz = mesh.geometry.length / static_cast<double>(ez_count);
  auto corners = [&](PetscInt ex, PetscInt ey, PetscInt ez) {
    trilinear::Corners c{};
    for (int a = 0; a < 8; ++a)
      c[a] = node ? node(ex + (a & 1), ey + ((a >> 1) & 1), ez + ((a >> 2) & 1))
                  : volume_node_position(mesh, m, ex + (a & 1), ey + ((a >> 1) & 1), ez + ((a >> 2) & 1));
    return c;
  };
  std::vector<std::array<PetscInt, 3>> candidates;
  for (ElectrodeSite& site : sites) {
    const double z = site.target[2];
    if (!(z >= -1e-9 * hz && z <= mesh.geometry.length + 1e-9 * hz)) continue;  // NaN too
    // The slab of z and its neighbours (a point on a slab boundary may round either way).
    const auto k = std::clamp<PetscInt>(static_cast<PetscInt>(std::floor(z / hz)), 0, ez_count - 1);
    candidates.clear();
    for (PetscInt ez = std::max<PetscInt>(0, k - 1); ez <= std::min(ez_count - 1, k + 1); ++ez) {
      if (site.face < 0) {
        for (PetscInt ey = 0; ey < ey_count; ++ey)
          for (PetscInt ex = 0; ex < ex_count; ++ex) candidates.push_back({ex, ey, ez});
      } else if (site.face / 2 == 0) {
        for (PetscInt ey = 0; ey < ey_count; ++ey)
          candidates.push_back({site.face % 2 ? ex_count - 1 : 0, ey, ez});
      } else {
        for (PetscInt ex = 0; ex < ex_count; ++ex)
          candidates.push_back({ex, site.face % 2 ? ey_count - 1 : 0, ez});
      }
    }
    if (owned) {
      std::erase_if(candidates, [&](const std::array<PetscInt, 3>& e) {
        return e[0] < owned->xs || e[0] >= owned->xs + owned->nx || e[1] < owned->ys ||
               e[1] >= owned->ys + owned->ny || e[2] < owned->zs || e[2] >= owned->zs + owned->nz;
      });
    }
    site.found = find_element(candidates, corners, site.target, site.face, site.element, site.reference);
    if (site.found) {
      site.position =
          trilinear::map(corners(site.element[0], site.element[1], site.element[2]), site.reference);
    }
  }
  return sites;
}

Electrodes::Electrodes(const MuscleMesh& mesh, const ElectrodeParameters& p) : mesh_(mesh), parameters_(p) {
  const HexElements elements(mesh.volume_dm());
  std::size_t first = p.needles.size();
  for (const auto& g : p.grids) {
    grid_offsets_.push_back(first);
    first += static_cast<std::size_t>(g.rows) * static_cast<std::size_t>(g.columns);
  }
  const GridBox& owned = elements.owned();
  std::vector<ElectrodeSite> sites;
  if (mesh.parameters().geometry.shape != Shape::file) {
    sites = locate_electrodes(mesh.parameters(), p);
  } else {
    // A mesh file's nodes are known on their owners only: each rank searches its own elements
    // (their corners are owned or ghost nodes), then the lowest rank that found a site tells it.
    DM dm = mesh.volume_dm();
    Vec local = nullptr;
    MUSCLE_EMG_PETSC(DMGetCoordinatesLocal(dm, &local));
    DM cdm = nullptr;
    MUSCLE_EMG_PETSC(DMGetCoordinateDM(dm, &cdm));
    const PetscScalar**** xyz = nullptr;
    MUSCLE_EMG_PETSC(DMDAVecGetArrayDOFRead(cdm, local, &xyz));
    auto node = [&](PetscInt i, PetscInt j, PetscInt k) {
      return Point3{xyz[k][j][i][0], xyz[k][j][i][1], xyz[k][j][i][2]};
    };
    sites = locate_electrodes(mesh.parameters(), p, node, &owned);
    MUSCLE_EMG_PETSC(DMDAVecRestoreArrayDOFRead(cdm, local, &xyz));
    int rank = 0;
    MPI_Comm_rank(mesh.comm(), &rank);
    for (ElectrodeSite& site : sites) {
      int finder = site.found ? rank : std::numeric_limits<int>::max();
      MPI_Allreduce(MPI_IN_PLACE, &finder, 1, MPI_INT, MPI_MIN, mesh.comm());
      site.found = finder != std::numeric_limits<int>::max();
      if (!site.found) continue;
      double data[9] = {site.reference[0],
                        site.reference[1],
                        site.reference[2],
                        site.position[0],
                        site.position[1],
                        site.position[2],
                        static_cast<double>(site.element[0]),
                        static_cast<double>(site.element[1]),
                        static_cast<double>(site.element[2])};
      MPI_Bcast(data, 9, MPI_DOUBLE, finder, mesh.comm());
      site.reference = {data[0], data[1], data[2]};
      site.position = {data[3], data[4], data[5]};
      for (int a = 0; a < 3; ++a) site.element[a] = static_cast<PetscInt>(data[6 + a]);
    }
  }
  for (std::size_t e = 0; e < sites.size(); ++e) {
    const ElectrodeSite& site = sites[e];
    if (!site.found) {
      const Point3& q = site.target;
      throw InputError(fmt::format("electrodes: {} at ({:g}, {:g}, {:g}) cm lies outside the 3D mesh{}",
                                   site.label, q[0], q[1], q[2], site.face < 0 ? "" : " face"));
    }
    labels_.push_back(site.label);
    positions_.push_back(site.position);
    const PetscInt* x = site.element;
    if (x[0] >= owned.xs && x[0] < owned.xs + owned.nx && x[1] >= owned.ys && x[1] < owned.ys + owned.ny &&
        x[2] >= owned.zs && x[2] < owned.zs + owned.nz) {
      owned_.emplace_back(e, Located{{x[0], x[1], x[2]}, site.reference});
    }
  }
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

void Electrodes::interpolation_vector(std::size_t n, Vec e) const {
  DM dm = mesh_.volume_dm();
  MUSCLE_EMG_PETSC(VecSet(local_, 0.0));
  PetscScalar*** v = nullptr;
  MUSCLE_EMG_PETSC(DMDAVecGetArray(dm, local_, &v));
  for (const auto& [index, l] : owned_) {
    if (index != n) continue;
    const auto w = trilinear::shape(l.reference);
    for (int a = 0; a < 8; ++a)
      v[l.element[2] + ((a >> 2) & 1)][l.element[1] + ((a >> 1) & 1)][l.element[0] + (a & 1)] += w[a];
  }
  MUSCLE_EMG_PETSC(DMDAVecRestoreArray(dm, local_, &v));
  MUSCLE_EMG_PETSC(VecSet(e, 0.0));
  MUSCLE_EMG_PETSC(DMLocalToGlobalBegin(dm, local_, ADD_VALUES, e));
  MUSCLE_EMG_PETSC(DMLocalToGlobalEnd(dm, local_, ADD_VALUES, e));
}

}  // namespace muscle_emg
