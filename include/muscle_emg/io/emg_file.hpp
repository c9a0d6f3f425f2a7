#pragma once
/// @file
/// `emg.h5`: the electrode signals of a run (docs/output.md lists every dataset).
/// The electrodes' positions are written when the file is created; every sample appends one
/// row to the extendible time series, so a run that stops early keeps what it recorded up
/// to the last flush() (the app buffers samples and writes them in blocks, see EmgPhase).
///
///   /time                      [T]        sample times [ms]
///   /phi_e                     [T, E]     phi_e at every electrode [mV]
///   /electrodes/position       [E, 3]     positions [cm]
///   /electrodes/grid           [E]        grid index, -1 for a needle
///   /electrodes/row, /column   [E]        place in the grid, -1 for a needle
///   /grids/<g>/phi_e           [T, R, C]  grid g's monopolar signals [mV]
///   /grids/<g>/bipolar         [T, R-1, C] row r+1 minus row r (montage "bipolar") [mV]
///   /grids/<g>/position        [R, C, 3]  [cm]
///   /per_unit/phi_e            [T, U+1, E] each motor unit's own phi_e (electrodes.per_unit; row U:
///                                         fibers without a unit); summed over units, /phi_e [mV]
///   root attributes: needle_names, grid_names (comma separated), grid_faces, generator, and
///   the unit of every dataset (time_unit ms, phi_e_unit mV, position_unit cm).

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

#include "muscle_emg/volume/electrodes.hpp"

namespace muscle_emg {

class Hdf5File;

class EmgFile {
 public:
  /// Collective. Creates the file and writes the electrodes. `electrodes` must outlive this.
  /// With `resume_samples` >= 0, continues the file of an earlier run instead, keeping its
  /// first `resume_samples` samples (those of its checkpoint).
  EmgFile(const std::string& path, const Electrodes& electrodes, MPI_Comm comm, long resume_samples = -1);
  ~EmgFile();
  EmgFile(const EmgFile&) = delete;
  EmgFile& operator=(const EmgFile&) = delete;

  /// Collective. Appends one sample (the values of Electrodes::sample, same on all ranks).
  void record(double time, const std::vector<double>& values);
  /// Collective. Appends T samples at once: `times` [T], `values` [T x E] row-major (one
  /// collective write per dataset, however many samples).
  void record_rows(const std::vector<double>& times, const std::vector<double>& values);
  /// Collective. Appends T rows of per-unit signals, `values` [T x B x E] (B = units + 1, the
  /// last for fibers without a unit), to /per_unit/phi_e, after record_rows of the same times.
  void record_per_unit_rows(std::size_t rows, int buckets, const std::vector<double>& values);
  std::size_t samples() const { return samples_; }
  /// Collective. Flushes the samples so far to disk.
  void flush();
  /// Collective. Flushes and closes the file (later calls do nothing).
  void close();

 private:
  const Electrodes& electrodes_;
  std::unique_ptr<Hdf5File> file_;
  std::size_t samples_ = 0;
};

}  // namespace muscle_emg
