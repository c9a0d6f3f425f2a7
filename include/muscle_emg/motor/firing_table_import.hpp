#pragma once
/// @file
/// Explicit firings from files, so that scenarios of opendihu and OpenCMISS can be rerun:
///
///  - `MU_firing_times_*.txt` (opendihu, OpenCMISS): a table of 0/1 separated by white space,
///    one row per time step, one column per MU (column c is opendihu's MU number c + 1). Row r
///    fires at time r * interval; opendihu reads it with `np.genfromtxt`, takes the row
///    round(t * f) at its stimulation checks every 1/f (f = `stimulation_frequency`, usually
///    100 Hz, i.e. an interval of 10 ms), wraps rows modulo their count and MU numbers modulo the
///    column count (FastMonodomainSolver). OpenCMISS's Fortran example reads one row per
///    period of its main loop.
///  - `MU_fibre_distribution_*.txt` (opendihu): the 1-based MU number of every fiber, separated
///    by white space (one line), fibers in natural order i + Fx j (opendihu's generator loops j
///    outer, i inner); opendihu wraps the fiber number modulo the list length. Its mode-2
///    generator writes n + 1 for a fiber without MU.
///  - A CSV of firings (the ground-truth CSV this code writes): lines `mu,time` with the MU
///    index 0-based and the time in ms; `#` comments and a header line are skipped.
///
/// Every rank reads the (small, text) files itself and keeps only what it needs: the whole
/// firing list (replicated, like the MU table) and the MUs of its own fibers.

#include <string>
#include <vector>

#include "muscle_emg/motor/fiber_columns.hpp"

namespace muscle_emg {

/// Firing times [ms] per MU, each sorted ascending.
using FiringTimes = std::vector<std::vector<double>>;

/// An opendihu/OpenCMISS 0/1 firing table, kept sparse: the firing columns of each row.
class FiringTable {
 public:
  /// Reads `path`; InputError (with file and line) on a malformed table.
  static FiringTable read(const std::string& path);

  std::size_t rows() const { return firing_columns_.size(); }
  std::size_t columns() const { return columns_; }
  /// Columns holding 1 in row r.
  const std::vector<int>& firing_columns(std::size_t r) const { return firing_columns_[r]; }

  /// The firings of `mu_count` MUs in [start_time, end_time): row r at r * interval, MU m
  /// reads column m mod columns(); with `repeat` rows wrap modulo rows() (as in opendihu),
  /// otherwise the table ends after its last row.
  FiringTimes firing_times(int mu_count, double interval, double start_time, double end_time,
                           bool repeat) const;

 private:
  std::size_t columns_ = 0;
  std::vector<std::vector<int>> firing_columns_;
};

/// The MUs (0-based; -1 = none) of the local fibers from an opendihu `MU_fibre_distribution`
/// file, in local column order (i fastest). Entries must lie in 1..mu_count (mu_count + 1 means
/// "no MU"); InputError otherwise. Not collective: each rank streams the file and keeps its own.
std::vector<int> read_fiber_distribution(const std::string& path, const FiberColumns& columns, int mu_count);

/// Reads an opendihu `MU_fibre_distribution` file through and throws its InputError (empty, or
/// an entry outside 1..mu_count + 1), keeping nothing: the check before a run.
void check_fiber_distribution(const std::string& path, int mu_count);

/// Firings from a CSV `mu,time` (MU 0-based, time [ms]); InputError on malformed lines or an
/// MU outside 0..mu_count-1. Only firings in [0, end_time) are kept.
FiringTimes read_firing_csv(const std::string& path, int mu_count, double end_time);

}  // namespace muscle_emg
