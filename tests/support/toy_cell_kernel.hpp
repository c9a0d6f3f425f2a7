#pragma once
// The toy cell kernel's source (tests/data/cell/fitzhugh_nagumo_kernel.cpp) with its
// placeholders filled in: what the plugin tests and bench/plugin hand to load_cell_kernel_plugin.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "muscle_emg/cell/cell_kernel_abi.h"

namespace muscle_emg::test {

inline std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// `source_dir`: the repository's root. `hash` becomes the table's source_hash, `epsilon` the
/// default of fhn/epsilon (C++ literal), `abi` its abi_version.
inline std::string toy_cell_kernel_source(const std::string& source_dir, const std::string& hash,
                                          const std::string& epsilon = "0.08",
                                          int abi = MUSCLE_EMG_CELL_KERNEL_ABI) {
  std::ifstream in(std::filesystem::path(source_dir) / "tests/data/cell/fitzhugh_nagumo_kernel.cpp");
  std::ostringstream text;
  text << in.rdbuf();
  std::string source = replace_all(text.str(), "TOY_SOURCE_HASH", hash);
  source = replace_all(source, "TOY_EPSILON", epsilon);
  return replace_all(source, "TOY_ABI_VERSION", std::to_string(abi));
}

}  // namespace muscle_emg::test
