// PMPI wrappers that count MPI calls and bytes (see mpi_counter.hpp).
#include "mpi_counter.hpp"

#include <mpi.h>

#include <mutex>
#include <sstream>
#include <unordered_map>

namespace muscle_emg::test {
namespace {

MpiCounts& table() {
  static MpiCounts counts;
  return counts;
}

struct Persistent {
  const char* name;
  long long bytes;
};
std::unordered_map<MPI_Request, Persistent>& persistent() {
  static std::unordered_map<MPI_Request, Persistent> requests;
  return requests;
}

long long bytes(long long count, MPI_Datatype type) {
  if (type == MPI_DATATYPE_NULL || count <= 0) return 0;
  int size = 0;
  PMPI_Type_size(type, &size);
  return count * size;
}
int comm_size(MPI_Comm comm) {
  int size = 1;
  PMPI_Comm_size(comm, &size);
  return size;
}
void note(const char* name, long long sent, long long received) {
  MpiCount& c = table()[name];
  ++c.calls;
  c.bytes_sent += sent;
  c.bytes_received += received;
}
void start(MPI_Request request) {
  const auto it = persistent().find(request);
  if (it == persistent().end()) return;
  const bool send = std::string(it->second.name) == "MPI_Send_init";
  note(send ? "MPI_Start(MPI_Send_init)" : "MPI_Start(MPI_Recv_init)", send ? it->second.bytes : 0,
       send ? 0 : it->second.bytes);
}

}  // namespace

MpiCounts mpi_counts() { return table(); }

MpiCounts mpi_count_difference(const MpiCounts& after, const MpiCounts& before) {
  MpiCounts d;
  for (const auto& [name, a] : after) {
    MpiCount b;
    if (const auto it = before.find(name); it != before.end()) b = it->second;
    if (a.calls == b.calls) continue;
    d[name] = {a.calls - b.calls, a.bytes_sent - b.bytes_sent, a.bytes_received - b.bytes_received};
  }
  return d;
}

std::string describe(const MpiCounts& counts) {
  std::ostringstream s;
  for (const auto& [name, c] : counts)
    s << name << " " << c.calls << " calls, " << c.bytes_sent << " B sent, " << c.bytes_received
      << " B received\n";
  return s.str();
}

bool is_send(const std::string& name) {
  return name == "MPI_Send" || name == "MPI_Isend" || name == "MPI_Ssend" || name == "MPI_Issend" ||
         name == "MPI_Rsend" || name == "MPI_Sendrecv" || name == "MPI_Start(MPI_Send_init)";
}

bool is_reduction(const std::string& name) {
  return name == "MPI_Allreduce" || name == "MPI_Iallreduce" || name == "MPI_Reduce" || name == "MPI_Scan" ||
         name == "MPI_Exscan" || name == "MPI_Reduce_scatter" || name == "MPI_Reduce_scatter_block";
}

}  // namespace muscle_emg::test

using muscle_emg::test::bytes;
using muscle_emg::test::comm_size;
using muscle_emg::test::note;

extern "C" {

// ---- point to point
int MPI_Send(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c) {
  note("MPI_Send", bytes(n, t), 0);
  return PMPI_Send(b, n, t, dest, tag, c);
}
int MPI_Ssend(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c) {
  note("MPI_Ssend", bytes(n, t), 0);
  return PMPI_Ssend(b, n, t, dest, tag, c);
}
int MPI_Rsend(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c) {
  note("MPI_Rsend", bytes(n, t), 0);
  return PMPI_Rsend(b, n, t, dest, tag, c);
}
int MPI_Isend(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c, MPI_Request* r) {
  note("MPI_Isend", bytes(n, t), 0);
  return PMPI_Isend(b, n, t, dest, tag, c, r);
}
int MPI_Issend(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c, MPI_Request* r) {
  note("MPI_Issend", bytes(n, t), 0);
  return PMPI_Issend(b, n, t, dest, tag, c, r);
}
int MPI_Recv(void* b, int n, MPI_Datatype t, int src, int tag, MPI_Comm c, MPI_Status* s) {
  note("MPI_Recv", 0, bytes(n, t));
  return PMPI_Recv(b, n, t, src, tag, c, s);
}
int MPI_Irecv(void* b, int n, MPI_Datatype t, int src, int tag, MPI_Comm c, MPI_Request* r) {
  note("MPI_Irecv", 0, bytes(n, t));
  return PMPI_Irecv(b, n, t, src, tag, c, r);
}
int MPI_Sendrecv(const void* sb, int sn, MPI_Datatype st, int dest, int stag, void* rb, int rn,
                 MPI_Datatype rt, int src, int rtag, MPI_Comm c, MPI_Status* s) {
  note("MPI_Sendrecv", dest == MPI_PROC_NULL ? 0 : bytes(sn, st), src == MPI_PROC_NULL ? 0 : bytes(rn, rt));
  return PMPI_Sendrecv(sb, sn, st, dest, stag, rb, rn, rt, src, rtag, c, s);
}
int MPI_Send_init(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c, MPI_Request* r) {
  note("MPI_Send_init", 0, 0);
  const int e = PMPI_Send_init(b, n, t, dest, tag, c, r);
  muscle_emg::test::persistent()[*r] = {"MPI_Send_init", bytes(n, t)};
  return e;
}
int MPI_Recv_init(void* b, int n, MPI_Datatype t, int src, int tag, MPI_Comm c, MPI_Request* r) {
  note("MPI_Recv_init", 0, 0);
  const int e = PMPI_Recv_init(b, n, t, src, tag, c, r);
  muscle_emg::test::persistent()[*r] = {"MPI_Recv_init", bytes(n, t)};
  return e;
}
int MPI_Start(MPI_Request* r) {
  muscle_emg::test::start(*r);
  return PMPI_Start(r);
}
int MPI_Startall(int n, MPI_Request* r) {
  for (int i = 0; i < n; ++i) muscle_emg::test::start(r[i]);
  return PMPI_Startall(n, r);
}
int MPI_Request_free(MPI_Request* r) {
  muscle_emg::test::persistent().erase(*r);
  return PMPI_Request_free(r);
}

// ---- collectives
int MPI_Barrier(MPI_Comm c) {
  note("MPI_Barrier", 0, 0);
  return PMPI_Barrier(c);
}
int MPI_Bcast(void* b, int n, MPI_Datatype t, int root, MPI_Comm c) {
  int rank = 0;
  PMPI_Comm_rank(c, &rank);
  note("MPI_Bcast", rank == root ? bytes(n, t) : 0, rank == root ? 0 : bytes(n, t));
  return PMPI_Bcast(b, n, t, root, c);
}
int MPI_Allreduce(const void* sb, void* rb, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c) {
  note("MPI_Allreduce", bytes(n, t), bytes(n, t));
  return PMPI_Allreduce(sb, rb, n, t, op, c);
}
int MPI_Iallreduce(const void* sb, void* rb, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c, MPI_Request* r) {
  note("MPI_Iallreduce", bytes(n, t), bytes(n, t));
  return PMPI_Iallreduce(sb, rb, n, t, op, c, r);
}
int MPI_Reduce(const void* sb, void* rb, int n, MPI_Datatype t, MPI_Op op, int root, MPI_Comm c) {
  note("MPI_Reduce", bytes(n, t), 0);
  return PMPI_Reduce(sb, rb, n, t, op, root, c);
}
int MPI_Scan(const void* sb, void* rb, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c) {
  note("MPI_Scan", bytes(n, t), bytes(n, t));
  return PMPI_Scan(sb, rb, n, t, op, c);
}
int MPI_Exscan(const void* sb, void* rb, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c) {
  note("MPI_Exscan", bytes(n, t), bytes(n, t));
  return PMPI_Exscan(sb, rb, n, t, op, c);
}
int MPI_Reduce_scatter_block(const void* sb, void* rb, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c) {
  note("MPI_Reduce_scatter_block", bytes(static_cast<long long>(n) * comm_size(c), t), bytes(n, t));
  return PMPI_Reduce_scatter_block(sb, rb, n, t, op, c);
}
int MPI_Reduce_scatter(const void* sb, void* rb, const int* n, MPI_Datatype t, MPI_Op op, MPI_Comm c) {
  int rank = 0;
  PMPI_Comm_rank(c, &rank);
  long long all = 0;
  for (int i = 0, size = comm_size(c); i < size; ++i) all += n[i];
  note("MPI_Reduce_scatter", bytes(all, t), bytes(n[rank], t));
  return PMPI_Reduce_scatter(sb, rb, n, t, op, c);
}
int MPI_Allgather(const void* sb, int sn, MPI_Datatype st, void* rb, int rn, MPI_Datatype rt, MPI_Comm c) {
  note("MPI_Allgather", sb == MPI_IN_PLACE ? bytes(rn, rt) : bytes(sn, st),
       bytes(static_cast<long long>(rn) * comm_size(c), rt));
  return PMPI_Allgather(sb, sn, st, rb, rn, rt, c);
}
int MPI_Allgatherv(const void* sb, int sn, MPI_Datatype st, void* rb, const int* rn, const int* displs,
                   MPI_Datatype rt, MPI_Comm c) {
  long long all = 0;
  for (int i = 0, size = comm_size(c); i < size; ++i) all += rn[i];
  note("MPI_Allgatherv", sb == MPI_IN_PLACE ? 0 : bytes(sn, st), bytes(all, rt));
  return PMPI_Allgatherv(sb, sn, st, rb, rn, displs, rt, c);
}
int MPI_Gather(const void* sb, int sn, MPI_Datatype st, void* rb, int rn, MPI_Datatype rt, int root,
               MPI_Comm c) {
  note("MPI_Gather", sb == MPI_IN_PLACE ? 0 : bytes(sn, st), 0);
  return PMPI_Gather(sb, sn, st, rb, rn, rt, root, c);
}
int MPI_Gatherv(const void* sb, int sn, MPI_Datatype st, void* rb, const int* rn, const int* displs,
                MPI_Datatype rt, int root, MPI_Comm c) {
  note("MPI_Gatherv", sb == MPI_IN_PLACE ? 0 : bytes(sn, st), 0);
  return PMPI_Gatherv(sb, sn, st, rb, rn, displs, rt, root, c);
}
int MPI_Scatter(const void* sb, int sn, MPI_Datatype st, void* rb, int rn, MPI_Datatype rt, int root,
                MPI_Comm c) {
  note("MPI_Scatter", 0, rb == MPI_IN_PLACE ? 0 : bytes(rn, rt));
  return PMPI_Scatter(sb, sn, st, rb, rn, rt, root, c);
}
int MPI_Scatterv(const void* sb, const int* sn, const int* displs, MPI_Datatype st, void* rb, int rn,
                 MPI_Datatype rt, int root, MPI_Comm c) {
  note("MPI_Scatterv", 0, rb == MPI_IN_PLACE ? 0 : bytes(rn, rt));
  return PMPI_Scatterv(sb, sn, displs, st, rb, rn, rt, root, c);
}
int MPI_Alltoall(const void* sb, int sn, MPI_Datatype st, void* rb, int rn, MPI_Datatype rt, MPI_Comm c) {
  const int size = comm_size(c);
  note("MPI_Alltoall", bytes(static_cast<long long>(sn) * size, st),
       bytes(static_cast<long long>(rn) * size, rt));
  return PMPI_Alltoall(sb, sn, st, rb, rn, rt, c);
}
int MPI_Alltoallv(const void* sb, const int* sn, const int* sd, MPI_Datatype st, void* rb, const int* rn,
                  const int* rd, MPI_Datatype rt, MPI_Comm c) {
  long long out = 0, in = 0;
  for (int i = 0, size = comm_size(c); i < size; ++i) {
    out += sn[i];
    in += rn[i];
  }
  note("MPI_Alltoallv", bytes(out, st), bytes(in, rt));
  return PMPI_Alltoallv(sb, sn, sd, st, rb, rn, rd, rt, c);
}
int MPI_Ibarrier(MPI_Comm c, MPI_Request* r) {
  note("MPI_Ibarrier", 0, 0);
  return PMPI_Ibarrier(c, r);
}
int MPI_Comm_split(MPI_Comm c, int colour, int key, MPI_Comm* out) {
  note("MPI_Comm_split", 0, 0);
  return PMPI_Comm_split(c, colour, key, out);
}
int MPI_Comm_dup(MPI_Comm c, MPI_Comm* out) {
  note("MPI_Comm_dup", 0, 0);
  return PMPI_Comm_dup(c, out);
}

}  // extern "C"
