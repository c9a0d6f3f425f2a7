#pragma once
/// @file
/// A user's cell model as a plugin: the C++ source that the CellML generator writes for one
/// model (one self-contained translation unit that defines
/// `extern "C" const CellKernelTable* muscle_emg_cell_kernel(void)`, see cell_kernel_abi.h) is
/// compiled once into a shared library with the compiler and kernel flags that built
/// muscle-emg, kept in a cache folder under a key of everything that shapes the library, and
/// loaded with dlopen. A second run with the same model loads the cached library without
/// compiling; a changed model (file, generator options, source), compiler, flags or ABI gets a
/// new key and is compiled. docs/cell_plugin.md describes the cache and its folder.
///
/// On many ranks one rank per node compiles (node rank 0) while the others wait; across
/// processes that share the cache (ranks of other nodes, concurrent jobs) a lock file (fcntl)
/// makes sure that one model is never compiled twice at once, and the library is written
/// under a temporary name and renamed, so nobody loads half a file.

#include <mpi.h>

#include <string>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"

namespace muscle_emg {

struct CellKernelPluginOptions {
  /// The model's name, used in the cache folder's name and in messages (e.g. the CellML
  /// file's stem). Letters, digits, '_', '-' and '.' are kept, anything else becomes '_'.
  std::string name = "cell_model";
  /// Where the source came from (e.g. the CellML file's path), named in error messages.
  std::string origin;
  /// The cache folder; empty: default_cell_kernel_cache() (environment, then home).
  std::string cache;
  /// The C++ compiler; empty: the one that built muscle-emg (cell_kernel_compiler()). For
  /// tests (a wrapper that counts its invocations) and for users whose build compiler is not
  /// on the compute nodes.
  std::string compiler;
};

/// What load_cell_kernel_plugin did, for logs and tests.
struct CellKernelPluginInfo {
  std::string library;         ///< path of the loaded shared library
  std::string source;          ///< path of the kept source beside it
  bool compiled = false;       ///< whether this call compiled it (on any rank of the communicator)
  double compile_seconds = 0;  ///< wall time of the compilation (0 when loaded from the cache)
  double load_seconds = 0;     ///< wall time of the whole call on this rank
};

/// Collective on `comm`. Compiles (unless cached) and loads the plugin whose source is
/// `source_text`; `content_hash` is the hash of the model's definition (CellML bytes and
/// generator options) that the generated table carries as its source_hash, and is checked
/// against it. Returns the plugin's table, which stays valid for the life of the process (the
/// library is never unloaded). Every rank returns the same table or throws the same error:
/// RuntimeError for a missing compiler, a failed compilation (the compiler's first error lines,
/// the kept source and the full log's paths), an unusable cache folder, a library that does
/// not load, exports no entry point, or carries another ABI version or source hash.
const CellKernelTable& load_cell_kernel_plugin(const std::string& source_text,
                                               const std::string& content_hash, MPI_Comm comm,
                                               const CellKernelPluginOptions& options = {},
                                               CellKernelPluginInfo* info = nullptr);

/// The cache folder when none is given: $MUSCLE_EMG_CACHE, else $XDG_CACHE_HOME/muscle-emg,
/// else $HOME/.cache/muscle-emg. Throws RuntimeError when none of these is set.
std::string default_cell_kernel_cache();

/// The compiler that built muscle-emg (CMAKE_CXX_COMPILER at configure time).
std::string cell_kernel_compiler();
/// The flags a plugin is compiled with (the kernel flags, position-independent code, the C++
/// standard), without the include folder of the ABI header (which the loader writes beside
/// the source).
std::vector<std::string> cell_kernel_compile_flags();
/// The flags it is linked with (-shared; not the fast-math flags: with GCC 12 they would link
/// crtfastmath.o, whose constructor switches the whole process to flush denormals to zero).
std::vector<std::string> cell_kernel_link_flags();

/// The cache key of a plugin: 16 hex digits of a hash over the source, the content hash, the
/// compiler, the flags and the ABI header's text. Deterministic across runs and machines.
std::string cell_kernel_plugin_key(const std::string& source_text, const std::string& content_hash,
                                   const std::string& compiler);

}  // namespace muscle_emg
