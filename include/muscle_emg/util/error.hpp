#pragma once
/// @file
/// Errors and checks. Two kinds of failure are told apart because they map to
/// different exit codes: InputError (bad scenario or command line, exit 2) and
/// RuntimeError (the run itself failed, exit 1).

#include <stdexcept>
#include <string>

namespace muscle_emg {

/// A position in an input text (1-based line and column); line 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// Bad input: the message reads `FILE:LINE:COL: key.path: what is wrong (expected ...)`.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& key, const std::string& what,
             const std::string& expected = "");
  /// An input error that is not tied to a position in a file (e.g. a missing file).
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// The run failed for a reason that is not the user's input text (solver, I/O, NaN).
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A runtime failure that every rank meets at the same point of the run (each throws it, e.g.
/// after agreeing on a blow-up): the ranks can still flush their output together.
class CollectiveError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// Fault injection for the tests of failure handling: true when the environment variable
/// MUSCLE_EMG_FAULT (a comma-separated list) names `fault`. Documented in docs/checkpoint.md.
bool fault_requested(const std::string& fault);

[[noreturn]] void throw_verify_failure(const char* condition, const std::string& message, const char* file,
                                       int line);

}  // namespace muscle_emg

/// Always-on check: throws muscle_emg::RuntimeError with the condition, file and line.
#define MUSCLE_EMG_VERIFY(cond, msg)                                                   \
  do {                                                                                 \
    if (!(cond)) ::muscle_emg::throw_verify_failure(#cond, (msg), __FILE__, __LINE__); \
  } while (0)

/// Debug-only check (compiled out with NDEBUG).
#ifdef NDEBUG
#define MUSCLE_EMG_ASSERT(cond, msg) ((void)0)
#else
#define MUSCLE_EMG_ASSERT(cond, msg) MUSCLE_EMG_VERIFY(cond, msg)
#endif
