#pragma once
/// @file
/// One run per output directory. Rank 0 holds a lock on DIR/muscle-emg.lock for the run's whole
/// lifetime: an open-file-description lock (fcntl F_OFD_SETLK), which the kernel releases when
/// the process ends however it ends, so a killed run leaves no stale lock. The file names the
/// holder (pid, host, start time, command line), so that a second run, an --overwrite or a
/// --restart on a directory in use is refused at once, naming the run that holds it. The lock is
/// taken before anything is written into the directory.

#include <mpi.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace muscle_emg {

class OutputLock {
 public:
  /// The lock file's name inside the output directory.
  static constexpr const char* file_name = "muscle-emg.lock";

  /// Reports a refusal: `what` is wrong with the directory, `expected` what would do. Must throw.
  using Refuse = std::function<void(const std::string& what, const std::string& expected)>;

  /// Collective. Creates DIR (and its missing parents), takes the lock on rank 0 and writes the
  /// holder's line (`holder`, after pid, host and time). Every rank calls `refuse` (the same
  /// text) when DIR cannot be created or written, or another run holds it.
  static std::unique_ptr<OutputLock> acquire(const std::string& directory, const std::string& holder,
                                             MPI_Comm comm, const Refuse& refuse);
  /// Rank 0 removes the lock file (still holding the lock) and then the folders acquire()
  /// created, where they are empty (a run refused before it wrote anything leaves nothing).
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  OutputLock() = default;
  int fd_ = -1;                       // rank 0's open lock file, -1 elsewhere
  std::string path_;                  // DIR/muscle-emg.lock
  std::vector<std::string> created_;  // the folders acquire() created, outermost first
};

}  // namespace muscle_emg
