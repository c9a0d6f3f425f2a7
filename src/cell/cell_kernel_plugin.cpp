// Compiling a generated cell kernel into a cached plugin and loading it (see the header).
#include "muscle_emg/cell/cell_kernel_plugin.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cell_kernel_plugin_config.hpp"
#include "muscle_emg/util/error.hpp"

extern char** environ;

namespace muscle_emg {
namespace {

namespace fs = std::filesystem;
namespace config = cell_kernel_plugin_config;

constexpr const char* entry_point = "muscle_emg_cell_kernel";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// FNV-1a, 64 bits, over length-prefixed fields (so that ("ab", "c") and ("a", "bc") differ).
class KeyHash {
 public:
  void add(const std::string& field) {
    const std::string length = std::to_string(field.size()) + ":";
    bytes(length);
    bytes(field);
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(state_));
    return text;
  }

 private:
  void bytes(const std::string& data) {
    for (unsigned char c : data) {
      state_ ^= c;
      state_ *= 0x100000001b3ULL;
    }
  }
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

std::string safe_name(const std::string& name) {
  std::string out = name.empty() ? "cell_model" : name;
  for (char& c : out) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.';
    if (!keep) c = '_';
  }
  if (out.front() == '.') out.front() = '_';
  return out;
}

std::string host_and_pid() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "host");
  return std::string(host) + "." + std::to_string(getpid());
}

/// "origin: " when the model's origin is known.
std::string prefix(const CellKernelPluginOptions& options) {
  return options.origin.empty() ? std::string("cell model '" + options.name + "': ") : options.origin + ": ";
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw RuntimeError("cannot write " + path.string() + ": " + std::strerror(errno));
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// An exclusive fcntl lock on a file, held for the object's life. fcntl locks (unlike flock)
/// also hold across nodes on NFS; they are per process, which is what is needed here (one
/// thread of each process compiles), and die with it (a crashed compilation blocks nobody). On a
/// file system without locks (ENOLCK, e.g. NFS without lockd) it goes on unlocked: then two
/// processes may compile the same model at once, each into its own temporary file, and the
/// rename keeps the library whole either way.
class FileLock {
 public:
  explicit FileLock(const fs::path& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0)
      throw RuntimeError("cannot open the lock file " + path.string() + ": " + std::strerror(errno));
    struct flock lock = {};
    lock.l_type = F_WRLCK;
    lock.l_whence = SEEK_SET;
    while (::fcntl(fd_, F_SETLKW, &lock) != 0) {
      if (errno == EINTR) continue;
      if (errno == ENOLCK || errno == EOPNOTSUPP) return;
      const int error = errno;
      ::close(fd_);
      throw RuntimeError("cannot lock " + path.string() + ": " + std::strerror(error));
    }
  }
  ~FileLock() { ::close(fd_); }  // closing releases the lock
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

struct ProcessResult {
  int spawn_error = 0;  ///< errno of a failed start (ENOENT: no such compiler), else 0
  int exit_code = 0;    ///< the exit status, or 128 + signal
};

/// Runs argv[0] (looked up on PATH) with stdout and stderr appended to `log`, and waits.
/// posix_spawn, not fork: the MPI library's memory is not copied (Open MPI warns about fork).
ProcessResult run_process(const std::vector<std::string>& args, const fs::path& log) {
  {
    std::ofstream out(log, std::ios::app);
    out << "$";
    for (const std::string& arg : args) out << " " << arg;
    out << "\n";
  }
  std::vector<char*> argv;
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ProcessResult result;
  if (started != 0) {
    result.spawn_error = started;
    return result;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.exit_code = 127;
      return result;
    }
  }
  if (WIFEXITED(status))
    result.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    result.exit_code = 128 + WTERMSIG(status);
  return result;
}

/// The compiler's first error lines (lines with "error"; else the first lines of the log).
std::string first_error_lines(const std::string& log, std::size_t count = 8) {
  std::istringstream in(log);
  std::vector<std::string> errors, all;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() == '$') continue;
    all.push_back(line);
    if (line.find("error") != std::string::npos) errors.push_back(line);
  }
  const std::vector<std::string>& lines = errors.empty() ? all : errors;
  std::string text;
  for (std::size_t i = 0; i < lines.size() && i < count; ++i) text += "\n  " + lines[i];
  if (lines.size() > count) text += "\n  ...";
  return text;
}

/// The outcome of a node leader's compile-or-find, broadcast to the node's ranks.
struct BuildResult {
  bool ok = false;
  bool compiled = false;
  double seconds = 0;
  std::string library, source, error;
};

struct PluginPaths {
  fs::path folder, library, source, log, object, include, lock;
};

PluginPaths plugin_paths(const std::string& source_text, const std::string& content_hash,
                         const CellKernelPluginOptions& options, const std::string& compiler) {
  const fs::path cache =
      options.cache.empty() ? fs::path(default_cell_kernel_cache()) : fs::path(options.cache);
  const std::string stem = safe_name(options.name);
  const std::string entry = stem + "-" + cell_kernel_plugin_key(source_text, content_hash, compiler);
  PluginPaths paths;
  const fs::path kernels = cache / "cell-kernels";
  paths.folder = kernels / entry;
  paths.library = paths.folder / (stem + ".so");
  paths.source = paths.folder / (stem + ".cpp");
  paths.object = paths.folder / (stem + ".o");
  paths.log = paths.folder / "compile.log";
  paths.include = paths.folder / "include";
  paths.lock = kernels / (entry + ".lock");
  return paths;
}

/// Compiles the plugin unless the cache has it. Called by one rank per node; other processes
/// (other nodes, other jobs) are kept out by the lock file.
BuildResult find_or_compile(const std::string& source_text, const PluginPaths& paths,
                            const std::string& compiler, const CellKernelPluginOptions& options) {
  BuildResult result;
  result.library = paths.library.string();
  result.source = paths.source.string();
  fs::path temporary;
  try {
    if (fs::exists(paths.library)) {  // renamed into place whole: existing means complete
      result.ok = true;
      return result;
    }
    std::error_code made;
    fs::create_directories(paths.folder.parent_path(), made);
    if (made)
      throw RuntimeError("cannot create the cell-kernel cache folder " + paths.folder.parent_path().string() +
                         ": " + made.message() +
                         " (choose another with cell.plugin_cache or MUSCLE_EMG_CACHE)");
    const FileLock lock(paths.lock);
    if (fs::exists(paths.library)) {  // another process compiled it while we waited
      result.ok = true;
      return result;
    }
    const auto start = std::chrono::steady_clock::now();
    fs::create_directories(paths.include / "muscle_emg" / "cell");
    write_file(paths.include / "muscle_emg" / "cell" / "cell_kernel_abi.h", config::abi_header);
    write_file(paths.include / "muscle_emg" / "cell" / "cell_kernel_math.hpp", config::math_header);
    write_file(paths.source, source_text);
    write_file(paths.log, "");
    std::vector<std::string> compile = {compiler};
    for (const char* flag : config::compile_flags) compile.emplace_back(flag);
    compile.insert(compile.end(),
                   {"-I" + paths.include.string(), "-c", paths.source.string(), "-o", paths.object.string()});
    temporary = paths.folder / (paths.library.filename().string() + ".tmp." + host_and_pid());
    std::vector<std::string> link = {compiler};
    for (const char* flag : config::link_flags) link.emplace_back(flag);
    link.insert(link.end(), {"-o", temporary.string(), paths.object.string()});
    for (const auto* step : {&compile, &link}) {
      const ProcessResult run = run_process(*step, paths.log);
      if (run.spawn_error != 0)
        throw RuntimeError(
            prefix(options) + "cannot run the C++ compiler '" + compiler +
            "': " + std::strerror(run.spawn_error) +
            " (a user's cell model is compiled with the compiler that built muscle-emg; install it "
            "or name another in CellKernelPluginOptions::compiler)");
      if (run.exit_code != 0)
        throw RuntimeError(prefix(options) + "compiling the generated cell kernel failed (exit code " +
                           std::to_string(run.exit_code) + "):" + first_error_lines(read_file(paths.log)) +
                           "\nsource kept at " + paths.source.string() + ", full log " + paths.log.string());
    }
    fs::rename(temporary, paths.library);
    fs::remove(paths.object);
    result.compiled = true;
    result.seconds = seconds_since(start);
    result.ok = true;
  } catch (const std::exception& error) {
    result.ok = false;
    result.error = error.what();
    std::error_code ignored;  // a failed link may leave a partial temporary file
    if (!temporary.empty()) fs::remove(temporary, ignored);
  }
  return result;
}

void broadcast(std::string& text, int root, MPI_Comm comm) {
  unsigned long size = text.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, root, comm);
  text.resize(size);
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, root, comm);
}

void broadcast(BuildResult& result, int root, MPI_Comm comm) {
  int flags[2] = {result.ok, result.compiled};
  MPI_Bcast(flags, 2, MPI_INT, root, comm);
  result.ok = flags[0] != 0;
  result.compiled = flags[1] != 0;
  MPI_Bcast(&result.seconds, 1, MPI_DOUBLE, root, comm);
  broadcast(result.library, root, comm);
  broadcast(result.source, root, comm);
  broadcast(result.error, root, comm);
}

/// Collective: a barrier at which the ranks that arrive early sleep instead of spinning (MPI
/// implementations poll in blocking collectives), so that the node's waiting ranks leave the
/// cores to the compiler. Polls without pause for 2 ms (a cache hit), then sleeps from 1 ms,
/// backing off to 20 ms.
void wait_idle(MPI_Comm comm) {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Ibarrier(comm, &request);
  int done = 0;
  const double spin_until = MPI_Wtime() + 2e-3;
  while (!done && MPI_Wtime() < spin_until) MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  for (long pause_us = 1000; !done; pause_us = std::min(2 * pause_us, 20000L)) {
    ::usleep(static_cast<useconds_t>(pause_us));
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  }
}

/// Collective: throws on every rank the error of the lowest rank that has one.
void agree_or_throw(const std::string& error, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int mine = error.empty() ? size : rank;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  std::string message = error;
  broadcast(message, first, comm);
  throw RuntimeError(message);
}

/// The table's checks: what this muscle-emg relies on before it calls into the plugin.
std::string table_problem(const CellKernelTable* table, const std::string& content_hash) {
  if (table == nullptr) return std::string(entry_point) + "() returned no table";
  if (table->abi_version != MUSCLE_EMG_CELL_KERNEL_ABI)
    return "the plugin has cell-kernel ABI version " + std::to_string(table->abi_version) +
           ", this muscle-emg reads version " + std::to_string(MUSCLE_EMG_CELL_KERNEL_ABI) +
           " (its source was generated for another version of muscle-emg: regenerate it)";
  if (table->source_hash == nullptr || content_hash != table->source_hash)
    return std::string("the plugin's source hash '") + (table->source_hash ? table->source_hash : "(none)") +
           "' is not the model's '" + content_hash + "'";
  if (table->name == nullptr) return "the table has no name";
  if (table->state_count <= 0) return "the table has " + std::to_string(table->state_count) + " states";
  if (table->state_names == nullptr || table->state_units == nullptr || table->initial_states == nullptr)
    return "the table lacks state names, units or initial values";
  if (table->parameter_count < 0 || (table->parameter_count > 0 && (table->parameter_names == nullptr ||
                                                                    table->parameter_units == nullptr ||
                                                                    table->default_parameters == nullptr)))
    return "the table's parameters are incomplete";
  if (table->vm_state < 0 || table->vm_state >= table->state_count)
    return "vm_state " + std::to_string(table->vm_state) + " is not a state";
  for (const int index : {table->capacitance_parameter, table->temperature_parameter})
    if (index < -1 || index >= table->parameter_count)
      return "parameter index " + std::to_string(index) + " is out of range";
  if (table->heun_step == nullptr || table->rhs == nullptr) return "the table lacks heun_step or rhs";
  if (table->output_count < 0 ||
      (table->output_count > 0 && (table->output_names == nullptr || table->outputs == nullptr)))
    return "the table's outputs are incomplete";
  return "";
}

}  // namespace

std::string default_cell_kernel_cache() {
  if (const char* cache = std::getenv("MUSCLE_EMG_CACHE"); cache != nullptr && *cache != '\0') return cache;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
    return (fs::path(xdg) / "muscle-emg").string();
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return (fs::path(home) / ".cache" / "muscle-emg").string();
  throw RuntimeError(
      "no folder for compiled cell models: set cell.plugin_cache, MUSCLE_EMG_CACHE, XDG_CACHE_HOME or HOME");
}

std::string cell_kernel_compiler() { return config::compiler; }

std::vector<std::string> cell_kernel_compile_flags() {
  return {std::begin(config::compile_flags), std::end(config::compile_flags)};
}

std::vector<std::string> cell_kernel_link_flags() {
  return {std::begin(config::link_flags), std::end(config::link_flags)};
}

std::string cell_kernel_plugin_key(const std::string& source_text, const std::string& content_hash,
                                   const std::string& compiler) {
  KeyHash hash;
  hash.add(source_text);
  hash.add(content_hash);
  hash.add(compiler);
  for (const char* flag : config::compile_flags) hash.add(flag);
  for (const char* flag : config::link_flags) hash.add(flag);
  hash.add(config::abi_header);
  hash.add(config::math_header);
  return hash.hex();
}

const CellKernelTable& load_cell_kernel_plugin(const std::string& source_text,
                                               const std::string& content_hash, MPI_Comm comm,
                                               const CellKernelPluginOptions& options,
                                               CellKernelPluginInfo* info) {
  const auto start = std::chrono::steady_clock::now();
  const std::string compiler = options.compiler.empty() ? cell_kernel_compiler() : options.compiler;

  // Where: every rank computes the same paths (an unset cache is everyone's error).
  PluginPaths paths;
  std::string error;
  try {
    paths = plugin_paths(source_text, content_hash, options, compiler);
  } catch (const std::exception& e) {
    error = e.what();
  }
  agree_or_throw(error, comm);

  // One rank per node finds or compiles the library; its node's ranks wait for the answer.
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int node_rank = 0;
  MPI_Comm_rank(node, &node_rank);
  BuildResult build;
  if (node_rank == 0) build = find_or_compile(source_text, paths, compiler, options);
  wait_idle(node);
  broadcast(build, 0, node);
  MPI_Comm_free(&node);
  agree_or_throw(build.ok ? "" : build.error, comm);

  // Every rank loads the same file and checks what it exports.
  const CellKernelTable* table = nullptr;
  error.clear();
  void* library = dlopen(build.library.c_str(), RTLD_NOW | RTLD_LOCAL);
  const std::string cached_hint =
      build.compiled ? "" : " (a cached plugin: delete " + paths.folder.string() + " to compile it again)";
  if (library == nullptr) {
    error = prefix(options) + "cannot load the cell-kernel plugin " + build.library + ": " + dlerror() +
            cached_hint;
  } else if (auto* entry = reinterpret_cast<CellKernelEntry>(dlsym(library, entry_point)); entry == nullptr) {
    error = prefix(options) + "the cell-kernel plugin " + build.library + " exports no " + entry_point +
            "() (source " + build.source + ")";
  } else {
    table = entry();
    if (const std::string problem = table_problem(table, content_hash); !problem.empty())
      error = prefix(options) + "the cell-kernel plugin " + build.library + " is refused: " + problem +
              " (source " + build.source + ")" + cached_hint;
  }
  // The library stays loaded for the process's life (its table is returned); never dlclose.
  agree_or_throw(error, comm);

  int compiled = build.compiled, any_compiled = 0;
  MPI_Allreduce(&compiled, &any_compiled, 1, MPI_INT, MPI_LOR, comm);
  double compile_seconds = build.seconds, max_seconds = 0;
  MPI_Allreduce(&compile_seconds, &max_seconds, 1, MPI_DOUBLE, MPI_MAX, comm);
  if (info != nullptr) {
    info->library = build.library;
    info->source = build.source;
    info->compiled = any_compiled != 0;
    info->compile_seconds = max_seconds;
    info->load_seconds = seconds_since(start);
  }
  return *table;
}

}  // namespace muscle_emg
