#pragma once
/// @file
/// A time series of node fields on one structured grid: `NAME.h5` (collective parallel HDF5,
/// natural node ordering) plus `NAME.xdmf` (a temporal collection that ParaView's XDMF
/// readers and meshio open). Every `flush_every` steps (and at the end) the HDF5 file is flushed
/// and then the XDMF extended by the steps just flushed, so after a crash or a kill the XDMF lists
/// exactly the steps whose data are on disk (at most flush_every - 1 steps fewer than written).
/// The XDMF grows in place (its closing tags rewritten after the new steps), so publishing costs
/// the new steps only, not the whole series.
///
/// Layout of NAME.h5:
///   /mesh/coordinates   [N, 3]  node positions [cm]
///   /mesh/topology      [E, 2] (fibers: polyline segments) or [E, 8] (hexahedra, VTK order)
///   /mesh/<cell field>  [E] or [E, 3]   static element fields (tissue, fiber direction)
///   /steps/<nnnnnn>/<field>  [N] or [N, 3]  node fields of output step n
///   /time               [steps]  times [ms] of the steps on disk, extended at every flush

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

  /// Collective. Creates DIR/NAME.h5 and writes the mesh of `dm` (its coordinates). With
  /// `resume_steps` >= 0, continues the series of an earlier run instead: opens DIR/NAME.h5,
  /// keeps its first `resume_steps` steps (those of the checkpoint), drops later ones, and
  /// rewrites the XDMF to list the kept steps.
  GridSeries(const std::string& directory, const std::string& name, DM dm, Topology topology, MPI_Comm comm,
             long resume_steps = -1);
  ~GridSeries();

  /// Collective. A static field per element (e.g. tissue id), `values` holds this rank's owned
  /// elements (those whose lowest-index node it owns, in local order), `components` each. A
  /// resumed series keeps the field it already holds.
  void write_cell_field(const std::string& name, const std::vector<double>& values, int components);

  /// Steps between flushes of the HDF5 file (each an MPI file sync) and XDMF rewrites.
  static constexpr std::size_t flush_every = 10;

  /// Collective. Writes one output step at `time` [ms].
  void write_step(double time, const std::vector<Field>& fields);

  std::size_t steps() const { return times_.size(); }
  /// Collective. Flushes the steps written so far and lists them in the XDMF.
  void publish();
  /// Owned element box (element indices) of this rank.
  const GridBox& element_box() const { return element_box_; }
  const std::array<std::int64_t, 3>& element_counts() const { return element_counts_; }

 private:
  void write_mesh();
  void resume(long steps);
  void write_xdmf();  // rank 0: appends the steps [listed_, published_) to NAME.xdmf
  std::string xdmf_step(std::size_t step) const;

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
  std::size_t published_ = 0;                             // steps flushed (and their times in /time)
  std::size_t listed_ = 0;                                // steps in NAME.xdmf (every rank knows)
  bool xdmf_current_ = false;                             // NAME.xdmf exists with the current cell fields
  std::size_t xdmf_listed_ = 0;                           // rank 0: steps in the file
  long xdmf_tail_ = 0;                                    // rank 0: where NAME.xdmf's closing tags start
  std::vector<std::pair<std::string, int>> step_fields_;  // name, components
  std::vector<std::pair<std::string, int>> cell_fields_;
};

}  // namespace muscle_emg
