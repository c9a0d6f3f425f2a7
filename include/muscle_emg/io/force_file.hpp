#pragma once
/// @file
/// `force.h5`: the muscle's activation beside its EMG, per motor unit and over the muscle.
///
/// The cell model gives each fiber node a normalized active stress gamma in [0, 1] (Shorten
/// 2007: from its crossbridge states, the cell model's output "active_stress"; opendihu's
/// contraction coupling uses the same gamma). A fiber's activation is the mean of gamma over its
/// nodes; a motor unit's is the sum over its fibers, the muscle's the sum over all fibers. Both
/// count fully activated fiber equivalents: dimensionless, not Newtons (a force needs the fibers'
/// cross-sections, the maximal isometric stress and the force-length-velocity relations of a
/// mechanics model, which this code does not have). docs/output.md lists the datasets:
///
///   /time               [T]     sample times [ms]
///   /unit_activation    [T, U]  per motor unit: sum over its fibers of the fiber-mean gamma
///   /muscle_activation  [T]     sum over all fibers (those without a motor unit too)
///   /unit_fibers        [U]     fibers per motor unit (divide by it for the unit's mean gamma)
///   root attributes: quantity, units, source (the cell model's output), fibers, generator.
///
/// Samples are buffered and reduced over ranks in one MPI_Allreduce and written in one
/// collective write per dataset every `block` samples and at flush() / close(), as emg.h5.

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace muscle_emg {

class Hdf5File;
class MuscleMesh;
class MotorUnitPool;

/// Which fiber and motor unit each local fiber node belongs to, in the order of the values that
/// ForceFile::record takes.
struct ForceNodes {
  std::vector<std::int64_t> fiber;  ///< per local node: global index of its fiber (0 <= f < fibers)
  std::vector<int> unit;            ///< per local node: its fiber's motor unit, -1 for none
  std::int64_t fibers = 0;          ///< fibers of the whole muscle
  int units = 0;                    ///< motor units
};

/// Not collective. The nodes of `mesh`'s owned fiber box in its local storage order (i fastest,
/// then j, then k: the order of the fiber state Vecs), fiber (i, j) = i + Fx j, with the motor
/// units of `pool` (nullptr: a run without motor units, only the muscle's sum).
ForceNodes force_nodes(const MuscleMesh& mesh, const MotorUnitPool* pool);

class ForceFile {
 public:
  /// Collective on `comm`. Creates `path` and writes the unit sizes; `source` names the cell
  /// model's output the values are (e.g. "active_stress"). With `resume_samples` >= 0,
  /// continues the file of an earlier run from that many samples (those of its checkpoint).
  ForceFile(const std::string& path, ForceNodes nodes, const std::string& source, MPI_Comm comm,
            long resume_samples = -1);
  ~ForceFile();
  ForceFile(const ForceFile&) = delete;
  ForceFile& operator=(const ForceFile&) = delete;

  /// Not collective until a block is full (then collective: call on every rank at the same
  /// times). Records `activation` (one value per local node, gamma, dimensionless) at `time`
  /// [ms]. Throws RuntimeError on a NaN or infinite value (named with its time).
  void record(double time, const double* activation);
  /// Samples recorded so far (written or buffered).
  long samples() const { return samples_; }
  /// Samples in the file (after flush(): all of them), for a checkpoint.
  long written_samples() const { return written_; }
  /// Collective. Writes the buffered samples and flushes the file.
  void flush();
  /// Collective. flush(), then closes the file (later calls do nothing).
  void close();

  static constexpr std::size_t block = 256;  ///< samples per reduction and write

 private:
  void write_buffer();
  std::unique_ptr<Hdf5File> file_;
  MPI_Comm comm_;
  std::vector<int> unit_;       // per local node
  std::vector<double> weight_;  // per local node: 1 / (nodes of its fiber)
  int units_ = 0;
  std::vector<double> times_;    // buffered times [T]
  std::vector<double> partial_;  // this rank's shares [T x (U + 1)]: units, then the muscle
  long samples_ = 0, written_ = 0;
};

}  // namespace muscle_emg
