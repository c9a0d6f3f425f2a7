#pragma once
/// @file
/// `emg.h5`: the electrode signals of a run (docs/output-emg.md lists every dataset).
/// Samples are collected in memory (every rank holds the same small table: electrodes x
/// 3D solves) and written collectively by `close()` (or the destructor).
///
///   /time                      [T]        sample times [ms]
///   /phi_e                     [T, E]     phi_e at every electrode [mV]
///   /electrodes/position       [E, 3]     positions [cm]
///   /electrodes/grid           [E]        grid index, -1 for a needle
///   /electrodes/row, /column   [E]        place in the grid, -1 for a needle
///   /grids/<g>/phi_e           [T, R, C]  grid g's monopolar signals [mV]
///   /grids/<g>/bipolar         [T, R-1, C] row r+1 minus row r (montage "bipolar") [mV]
///   /grids/<g>/position        [R, C, 3]  [cm]
///   root attributes: needle_names, grid_names (comma separated), grid_faces, generator.

#include <mpi.h>

#include <string>
#include <vector>

#include "muscle_emg/volume/electrodes.hpp"

namespace muscle_emg {

class EmgFile {
 public:
  /// Not collective; nothing is written before close(). `electrodes` must outlive this.
  EmgFile(std::string path, const Electrodes& electrodes, MPI_Comm comm);
  ~EmgFile();
  EmgFile(const EmgFile&) = delete;
  EmgFile& operator=(const EmgFile&) = delete;

  /// Not collective: stores one sample row (the values of Electrodes::sample, same on all ranks).
  void record(double time, const std::vector<double>& values);
  std::size_t samples() const { return times_.size(); }
  /// Collective. Writes the file (once; later calls do nothing).
  void close();

 private:
  std::string path_;
  const Electrodes& electrodes_;
  MPI_Comm comm_;
  std::vector<double> times_, values_;
  bool closed_ = false;
};

}  // namespace muscle_emg
