#pragma once
/// @file
/// A time series of node fields on one structured grid: `NAME.h5` (collective parallel HDF5,
/// natural node ordering) plus `NAME.xdmf` (a temporal collection that ParaView's XDMF
/// readers and meshio open). The XDMF is rewritten after every step, so a run that stops
/// early leaves a readable file.
///
/// Layout of NAME.h5:
///   /mesh/coordinates   [N, 3]  node positions [cm]
///   /mesh/topology      [E, 2] (fibers: polyline segments) or [E, 8] (hexahedra, VTK order)
///   /mesh/<cell field>  [E] or [E, 3]   static element fields (tissue, fiber direction)
///   /steps/<nnnnnn>/<field>  [N] or [N, 3]  node fields of output step n
///   /time               [steps]  written at close

#include <petscdm.h>

#include <memory>
#include <string>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"

namespace muscle_emg {

class Hdf5File;

class GridSeries {
 public:
  enum class Topology {
    fibers,     ///< the lines (i, j, 0..Nz-1) as 2-node polyline segments
    hexahedra,  ///< trilinear hexahedra of the grid
  };
  struct Field {
    std::string name;
    Vec values;          ///< a global Vec of the grid's DM (dof = components)
    int components = 1;  ///< 1 (scalar) or 3 (vector)
  };

  /// Collective. Creates DIR/NAME.h5 and writes the mesh of `dm` (its coordinates).
  GridSeries(const std::string& directory, const std::string& name, DM dm, Topology topology, MPI_Comm comm);
  ~GridSeries();

  /// Collective. A static field per element (e.g. tissue id), `values` holds this rank's owned
  /// elements (those whose lowest-index node it owns, in local order), `components` each.
  void write_cell_field(const std::string& name, const std::vector<double>& values, int components);

  /// Steps between flushes of the HDF5 file (each an MPI file sync) and XDMF rewrites.
  static constexpr std::size_t flush_every = 10;

  /// Collective. Writes one output step at `time` [ms].
  void write_step(double time, const std::vector<Field>& fields);

  std::size_t steps() const { return times_.size(); }
  /// Owned element box (element indices) of this rank.
  const GridBox& element_box() const { return element_box_; }
  const std::array<std::int64_t, 3>& element_counts() const { return element_counts_; }

 private:
  void write_xdmf() const;
  void publish();  // collective: flush, then list the steps on disk in the XDMF

  std::string directory_, name_;
  DM dm_;
  Topology topology_;
  MPI_Comm comm_;
  std::unique_ptr<Hdf5File> file_;
  std::array<std::int64_t, 3> nodes_{};
  std::array<std::int64_t, 3> element_counts_{};
  GridBox box_;
  GridBox element_box_;
  std::vector<double> times_;
  std::size_t published_ = 0;
  std::vector<std::pair<std::string, int>> step_fields_;  // name, components
  std::vector<std::pair<std::string, int>> cell_fields_;
};

}  // namespace muscle_emg
