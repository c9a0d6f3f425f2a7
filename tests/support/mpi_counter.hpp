#pragma once
// Test helper: MPI calls and bytes of this rank, counted by PMPI wrappers (mpi_counter.cpp). A
// test binary that compiles mpi_counter.cpp and exports its symbols (CMake ENABLE_EXPORTS) sees
// every MPI call it makes, muscle_emg_core's and PETSc's alike (the executable's MPI_* come first
// in the dynamic symbol lookup; each forwards to PMPI_*).
//
// Counted per MPI function: calls, bytes sent and bytes received by this rank (count times the
// datatype's size; collectives: this rank's contribution and what it receives; MPI_Start and
// MPI_Startall count the persistent requests they start under the name of the MPI_Send_init or
// MPI_Recv_init that made them, as "MPI_Send_init" / "MPI_Recv_init" starts).
#include <map>
#include <string>

namespace muscle_emg::test {

struct MpiCount {
  long long calls = 0, bytes_sent = 0, bytes_received = 0;
};
using MpiCounts = std::map<std::string, MpiCount>;

// Not collective. This rank's counts since MPI_Init.
MpiCounts mpi_counts();
// after - before, entries with no calls dropped.
MpiCounts mpi_count_difference(const MpiCounts& after, const MpiCounts& before);
// "MPI_Allgather 3 calls, 24576 B sent, 589824 B received; ..." (one line per function).
std::string describe(const MpiCounts& counts);

// The names of point-to-point operations (messages): sends and the starts of persistent sends.
bool is_send(const std::string& name);
// The names of reductions (MPI_Allreduce, MPI_Iallreduce, MPI_Reduce, MPI_Scan, ...).
bool is_reduction(const std::string& name);

}  // namespace muscle_emg::test
