#pragma once
/// @file
/// SHA-256 (FIPS 180-4) of a byte string as 64 hex digits: the content hash of a CellML file and
/// its generator options (the table's source_hash, the plugin cache key). Private to src/cell.

#include <string>

namespace muscle_emg {

std::string sha256_hex(const std::string& bytes);

}  // namespace muscle_emg
