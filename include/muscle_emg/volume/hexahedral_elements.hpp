#pragma once
/// @file
/// The trilinear hexahedra of a 3D DMDA (box stencil, coordinates set) and the finite-element
/// assembly on them: stiffness matrices of a conductivity tensor per element and the lumped
/// mass vector.
///
/// Element (ex, ey, ez) has the nodes (ex..ex+1, ey..ey+1, ez..ez+1). A rank owns the elements
/// whose lowest-index node it owns (the rule of io::GridSeries, so cell fields line up); all
/// their nodes are owned or ghost nodes of that rank. Owned elements are numbered in local
/// order, ex fastest, then ey, then ez.

#include <petscdmda.h>

#include <array>
#include <functional>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/volume/trilinear_hexahedron.hpp"

namespace muscle_emg {

/// A symmetric 3x3 conductivity tensor [mS/cm].
using Tensor3 = trilinear::Matrix3;

/// sigma_across I + (sigma_along - sigma_across) d d^T for a unit direction d.
Tensor3 transversely_isotropic(const Point3& direction, double along, double across);

/// Read access to the owned elements of a 3D DMDA and their corner positions.
class HexElements {
 public:
  /// Not collective (the DM's ghosted coordinates must exist: DMGetCoordinatesLocal is
  /// collective the first time; this constructor calls it, so construct on all ranks).
  explicit HexElements(DM dm);
  ~HexElements();
  HexElements(const HexElements&) = delete;
  HexElements& operator=(const HexElements&) = delete;

  DM dm() const { return dm_; }
  /// Owned elements (element indices).
  const GridBox& owned() const { return owned_; }
  /// Global element counts per direction.
  const std::array<PetscInt, 3>& counts() const { return counts_; }
  /// Local index (0 .. owned().count()-1) of owned element (ex, ey, ez).
  PetscInt local_index(PetscInt ex, PetscInt ey, PetscInt ez) const {
    return (ex - owned_.xs) + owned_.nx * ((ey - owned_.ys) + owned_.ny * (ez - owned_.zs));
  }
  /// Corner positions [cm] of an owned (or any locally ghosted) element.
  trilinear::Corners corners(PetscInt ex, PetscInt ey, PetscInt ez) const;

  /// Calls f(ex, ey, ez) for every owned element in local order.
  template <typename F>
  void for_each(F&& f) const {
    for (PetscInt ez = owned_.zs; ez < owned_.zs + owned_.nz; ++ez)
      for (PetscInt ey = owned_.ys; ey < owned_.ys + owned_.ny; ++ey)
        for (PetscInt ex = owned_.xs; ex < owned_.xs + owned_.nx; ++ex) f(ex, ey, ez);
  }

 private:
  DM dm_;
  DM coordinate_dm_ = nullptr;
  Vec local_coordinates_ = nullptr;
  PetscScalar**** xyz_ = nullptr;  // [k][j][i][d], ghosted
  GridBox owned_;
  std::array<PetscInt, 3> counts_{};
};

/// Tensor of element (ex, ey, ez); return false to leave the element out of the operator.
using ElementTensor = std::function<bool(PetscInt ex, PetscInt ey, PetscInt ez, Tensor3& tensor)>;

/// Element stiffness matrix K[a][b] = int_e grad N_a . T grad N_b dV (2x2x2 Gauss, curved map).
std::array<std::array<double, 8>, 8> element_stiffness(const trilinear::Corners& x, const Tensor3& tensor);

/// Collective. A = sum over elements of the element stiffness matrices of `tensor`, added
/// into A (created by DMCreateMatrix on the elements' DM, zeroed by the caller), assembled.
void assemble_stiffness(const HexElements& elements, const ElementTensor& tensor, Mat A);

/// Element vector of element (ex, ey, ez) with corners x: fills fe (zeroed by the caller) with
/// the contributions to its 8 nodes (corner order of trilinear_hexahedron.hpp).
using ElementVector = std::function<void(PetscInt ex, PetscInt ey, PetscInt ez, const trilinear::Corners& x,
                                         std::array<double, 8>& fe)>;

/// Collective. Adds the element vectors of all owned elements into the global Vec b (summed
/// over ranks where elements share nodes).
void assemble_element_vectors(const HexElements& elements, Vec b, const ElementVector& element_vector);

/// Collective. m_a = int N_a dV over all elements (the lumped mass), into global Vec m.
void assemble_lumped_mass(const HexElements& elements, Vec m);

/// Collective. Adds the element load f_a = int_e N_a g dV (3x3x3 Gauss) of a function
/// g(x) over all owned elements into the global Vec b (for tests with manufactured sources).
void assemble_load(const HexElements& elements, const std::function<double(const Point3&)>& g, Vec b);

}  // namespace muscle_emg
