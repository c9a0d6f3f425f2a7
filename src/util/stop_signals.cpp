#include "muscle_emg/util/stop_signals.hpp"

#include <cctype>
#include <csignal>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

constexpr int stop_signals[] = {SIGTERM, SIGUSR1, SIGHUP, SIGINT};

volatile std::sig_atomic_t stop_request = 0;
volatile std::sig_atomic_t stop_deferred = 0;

extern "C" void request_stop(int signal) {
  // A second Ctrl-C outside a checkpoint stops at once, as a user pressing it twice expects;
  // any other repeated signal (scancel twice, a SIGTERM after SIGUSR1) is absorbed: the run is
  // already on its way to a checkpoint.
  if (stop_request != 0 && signal == SIGINT && stop_deferred == 0) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  if (stop_request == 0) stop_request = signal;
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  action.sa_flags = SA_RESTART;  // a system call the signal interrupts goes on (HDF5, MPI, file reads)
  sigemptyset(&action.sa_mask);
  for (const int signal : stop_signals) sigaddset(&action.sa_mask, signal);
  for (const int signal : stop_signals) sigaction(signal, &action, nullptr);
}

void restore_default_handlers() {
  for (const int signal : stop_signals) std::signal(signal, SIG_DFL);
}

int stop_signal_received() { return static_cast<int>(stop_request); }

void set_stop_deferred(bool deferred) { stop_deferred = deferred ? 1 : 0; }

std::string signal_name(int signal) {
  switch (signal) {
    case SIGTERM:
      return "SIGTERM";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGHUP:
      return "SIGHUP";
    case SIGINT:
      return "SIGINT";
    default:
      return "signal " + std::to_string(signal);
  }
}

void inject_signal_faults(const std::string& phase, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  if (rank == ranks - 1) {
    for (const int signal : stop_signals) {
      std::string name = signal_name(signal).substr(3);
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (fault_requested("sig" + name + "-at-" + phase)) std::raise(signal);
      if (fault_requested("sig" + name + "-twice-at-" + phase)) {
        std::raise(signal);
        std::raise(signal);
      }
    }
  }
}

int agree_on_stop(const std::string& phase, MPI_Comm comm) {
  inject_signal_faults(phase, comm);
  int signal = stop_signal_received();
  MPI_Allreduce(MPI_IN_PLACE, &signal, 1, MPI_INT, MPI_MAX, comm);
  return signal;
}

}  // namespace muscle_emg
