#include "muscle_emg/io/run_report.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <set>

namespace muscle_emg {

RunLog::RunLog(MPI_Comm comm) : comm_(comm) { MPI_Comm_rank(comm, &rank_); }

void RunLog::open(const std::string& path, bool append) {
  if (rank_ != 0) return;
  file_.open(path, append ? std::ios::app : std::ios::trunc);
  file_ << early_;
  file_.flush();
  early_.clear();
}

void RunLog::info(const std::string& line) {
  if (rank_ != 0) return;
  std::cout << line << std::endl;
  if (file_.is_open()) {
    file_ << line << '\n';
    file_.flush();
  } else {
    early_ += line + '\n';
  }
}

double peak_memory_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux reports KiB
}

nlohmann::json reduce_stats(double value, MPI_Comm comm) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  double lo = 0, hi = 0, sum = 0;
  MPI_Allreduce(&value, &lo, 1, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(&value, &hi, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&value, &sum, 1, MPI_DOUBLE, MPI_SUM, comm);
  return {{"min", lo}, {"mean", sum / ranks}, {"max", hi}};
}

nlohmann::json phase_summary(const PhaseTimer& timer, MPI_Comm comm) {
  // Every rank must reduce the same phases in the same order: the union of names, the
  // standard ones always present.
  std::set<std::string> names{"init", "0D", "1D", "3D", "output"};
  for (const auto& [name, seconds] : timer.phases()) names.insert(name);
  nlohmann::json out = nlohmann::json::object();
  // Names could differ across ranks only if a phase ran on some ranks alone; the phases of
  // this code run on all ranks, which the union above relies on.
  for (const auto& name : names) out[name] = reduce_stats(timer.seconds(name), comm);
  return out;
}

void write_json(const std::string& path, const nlohmann::json& summary, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << summary.dump(2) << '\n';
  }
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace muscle_emg
