#include "muscle_emg/util/error.hpp"

#include <cstdlib>
#include <sstream>

namespace muscle_emg {

namespace {
std::string format_input_error(const SourceLocation& where, const std::string& key, const std::string& what,
                               const std::string& expected) {
  std::ostringstream os;
  os << where.file;
  if (where.line > 0) os << ':' << where.line << ':' << where.column;
  os << ": ";
  if (!key.empty()) os << key << ": ";
  os << what;
  if (!expected.empty()) os << " (expected " << expected << ")";
  return os.str();
}
}  // namespace

InputError::InputError(const SourceLocation& where, const std::string& key, const std::string& what,
                       const std::string& expected)
    : std::runtime_error(format_input_error(where, key, what, expected)) {}

bool fault_requested(const std::string& fault) {
  const char* list = std::getenv("MUSCLE_EMG_FAULT");
  if (list == nullptr) return false;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');)
    if (item == fault) return true;
  return false;
}

void throw_verify_failure(const char* condition, const std::string& message, const char* file, int line) {
  std::ostringstream os;
  os << message << " [check '" << condition << "' failed at " << file << ':' << line << ']';
  throw RuntimeError(os.str());
}

}  // namespace muscle_emg
