// The cell-kernel plugin loader: a hand-written FitzHugh-Nagumo kernel (tests/data/cell) is
// compiled, cached and loaded; its rhs and Heun step are checked against the equations written
// out here; the compiler is a wrapper that logs each invocation with its parent (the rank's
// process), so the tests see who compiled and how often. Run at 1 and 2 ranks.
#include <petscsys.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../support/over_ranks.hpp"
#include "../../support/toy_cell_kernel.hpp"
#include "muscle_emg/cell/cell_kernel_plugin.hpp"
#include "muscle_emg/util/error.hpp"

using namespace muscle_emg;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string toy_source(const std::string& hash, const std::string& epsilon = "0.08",
                       int abi = MUSCLE_EMG_CELL_KERNEL_ABI) {
  return test::toy_cell_kernel_source(MUSCLE_EMG_SOURCE_DIR, hash, epsilon, abi);
}

/// A fresh cache folder shared by all ranks, with the counting compiler's log in it; removed at
/// the end of the test case.
class TestCache {
 public:
  TestCache() {
    int rank = 0;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    std::string path;
    if (rank == 0) {
      std::string pattern = (fs::path(MUSCLE_EMG_BINARY_DIR) / "tests/plugin-cache-XXXXXX").string();
      fs::create_directories(fs::path(pattern).parent_path());
      path = mkdtemp(pattern.data());
    }
    unsigned long size = path.size();
    MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, 0, PETSC_COMM_WORLD);
    path.resize(size);
    MPI_Bcast(path.data(), static_cast<int>(size), MPI_CHAR, 0, PETSC_COMM_WORLD);
    folder = path;
    setenv("COUNTING_COMPILER_LOG", log().c_str(), 1);
    setenv("COUNTING_COMPILER_REAL", cell_kernel_compiler().c_str(), 1);
  }
  ~TestCache() {
    MPI_Barrier(PETSC_COMM_WORLD);
    int rank = 0;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    std::error_code ignored;
    if (rank == 0) fs::remove_all(folder, ignored);
  }
  fs::path log() const { return folder / "compiler.log"; }
  CellKernelPluginOptions options(const std::string& name = "fitzhugh_nagumo") const {
    CellKernelPluginOptions o;
    o.name = name;
    o.origin = "toy/" + name + ".cellml";
    o.cache = folder.string();
    o.compiler = (fs::path(MUSCLE_EMG_SOURCE_DIR) / "tests/mpi/cell/counting_compiler.sh").string();
    return o;
  }
  /// Collective. The compilations so far (invocations with -c) and how many processes ran them.
  std::pair<int, int> compilations() const {
    MPI_Barrier(PETSC_COMM_WORLD);
    std::ifstream in(log());
    int count = 0;
    std::set<std::string> parents;
    for (std::string line; std::getline(in, line);) {
      if (line.find(" -c ") == std::string::npos) continue;
      ++count;
      parents.insert(line.substr(0, line.find(' ')));
    }
    return {count, static_cast<int>(parents.size())};
  }

  fs::path folder;
};

struct Fhn {
  double a = 0.7, b = 0.8, epsilon = 0.08, i_app = 0.0;
  void f(double v, double w, double stim, double& dv, double& dw) const {
    dv = v - v * v * v / 3.0 - w + i_app + stim;
    dw = epsilon * (v + a - b * w);
  }
};

}  // namespace

TEST_CASE("a FitzHugh-Nagumo plugin compiles once, loads on every rank and computes its equations",
          "[cell][plugin][mpi]") {
  const TestCache cache;
  CellKernelPluginInfo info;
  const CellKernelTable& table =
      load_cell_kernel_plugin(toy_source("fhn-1"), "fhn-1", PETSC_COMM_WORLD, cache.options(), &info);
  REQUIRE(info.compiled);
  REQUIRE(fs::exists(info.library));
  REQUIRE(read_text(info.source) == toy_source("fhn-1"));
  // One rank compiled (one node here), once: one compile invocation from one process.
  REQUIRE(cache.compilations() == std::pair<int, int>{1, 1});

  REQUIRE(table.abi_version == MUSCLE_EMG_CELL_KERNEL_ABI);
  REQUIRE(std::string(table.name) == "fitzhugh_nagumo");
  REQUIRE(table.state_count == 2);
  REQUIRE(std::string(table.state_names[1]) == "fhn/w");
  REQUIRE(table.default_parameters[2] == 0.08);

  // rhs at (v, w) = (0.5, 0.2), i_stim 0.1: dv = 0.5 - 0.125/3 - 0.2 + 0.1, dw = 0.08 (0.5 + 0.7 - 0.16).
  const double y[2] = {0.5, 0.2};
  double dydt[2] = {};
  table.rhs(table.default_parameters, 0.0, y, 0.1, dydt);
  REQUIRE(dydt[0] == Approx(0.4 - 0.125 / 3.0).epsilon(1e-14));
  REQUIRE(dydt[1] == Approx(0.0832).epsilon(1e-14));

  // One Heun step of three cells, each its own state and stimulus, against Heun written out here.
  std::vector<double> v = {-1.2, 0.5, 2.0}, w = {-0.6, 0.2, 1.0};
  const std::vector<double> stim = {0.0, 0.1, -0.5};
  const double dt = 0.05;
  double* states[2] = {v.data(), w.data()};
  const std::vector<double> v0 = v, w0 = w;
  table.heun_step(table.default_parameters, 0.0, dt, 3, states, stim.data());
  const Fhn fhn;
  for (int i = 0; i < 3; ++i) {
    double dv1, dw1, dv2, dw2;
    fhn.f(v0[i], w0[i], stim[i], dv1, dw1);
    fhn.f(v0[i] + dt * dv1, w0[i] + dt * dw1, stim[i], dv2, dw2);
    REQUIRE(v[i] == Approx(v0[i] + 0.5 * dt * (dv1 + dv2)).epsilon(1e-13));
    REQUIRE(w[i] == Approx(w0[i] + 0.5 * dt * (dw1 + dw2)).epsilon(1e-13));
  }
  // The optional output.
  REQUIRE(table.output_count == 1);
  REQUIRE(std::string(table.output_names[0]) == "active_stress");
  std::vector<double> stress(3);
  double* out[1] = {stress.data()};
  const double* const in[2] = {v.data(), w.data()};
  table.outputs(table.default_parameters, 0.0, 3, in, out);
  REQUIRE(stress[2] == Approx(w[2] * w[2]));

  // Loading the plugin did not switch the process to flush denormals to zero (the link step
  // leaves out -ffast-math, whose crtfastmath.o would).
  volatile double tiny = std::numeric_limits<double>::min();
  volatile double half = tiny / 2.0;
  REQUIRE(half != 0.0);

  // A second load (as a second run would) finds the library in the cache: no compilation, the
  // file untouched.
  const auto written = fs::last_write_time(info.library);
  CellKernelPluginInfo again;
  const CellKernelTable& cached =
      load_cell_kernel_plugin(toy_source("fhn-1"), "fhn-1", PETSC_COMM_WORLD, cache.options(), &again);
  REQUIRE_FALSE(again.compiled);
  REQUIRE(again.library == info.library);
  REQUIRE(fs::last_write_time(again.library) == written);
  REQUIRE(cache.compilations().first == 1);
  REQUIRE(&cached == &table);
}

TEST_CASE("a changed model or source compiles a new plugin", "[cell][plugin][mpi]") {
  const TestCache cache;
  CellKernelPluginInfo first, changed_source, changed_hash;
  load_cell_kernel_plugin(toy_source("fhn-1"), "fhn-1", PETSC_COMM_WORLD, cache.options(), &first);
  const CellKernelTable& table = load_cell_kernel_plugin(toy_source("fhn-1", "0.1"), "fhn-1",
                                                         PETSC_COMM_WORLD, cache.options(), &changed_source);
  REQUIRE(changed_source.compiled);
  REQUIRE(changed_source.library != first.library);
  REQUIRE(table.default_parameters[2] == 0.1);
  load_cell_kernel_plugin(toy_source("fhn-2"), "fhn-2", PETSC_COMM_WORLD, cache.options(), &changed_hash);
  REQUIRE(changed_hash.compiled);
  REQUIRE(cache.compilations() == std::pair<int, int>{3, 1});
}

TEST_CASE("processes that share a cache never compile the same model twice", "[cell][plugin][mpi]") {
  // Each rank loads on its own (MPI_COMM_SELF), as concurrent jobs would, at the same moment:
  // the lock file lets one compile, the others wait and load its library.
  const TestCache cache;
  MPI_Barrier(PETSC_COMM_WORLD);
  CellKernelPluginInfo info;
  const CellKernelTable& table =
      load_cell_kernel_plugin(toy_source("fhn-1"), "fhn-1", MPI_COMM_SELF, cache.options(), &info);
  REQUIRE(test::sum_over_ranks(table.state_count) == 2 * test::ranks());
  REQUIRE(test::sum_over_ranks(info.compiled ? 1 : 0) == 1);
  REQUIRE(cache.compilations() == std::pair<int, int>{1, 1});
}

TEST_CASE("a plugin of another ABI version or another model's hash is refused", "[cell][plugin][mpi]") {
  const TestCache cache;
  const int stale = MUSCLE_EMG_CELL_KERNEL_ABI + 7;
  REQUIRE_THROWS_WITH(
      load_cell_kernel_plugin(toy_source("fhn-1", "0.08", stale), "fhn-1", PETSC_COMM_WORLD, cache.options()),
      Catch::StartsWith("toy/fitzhugh_nagumo.cellml: the cell-kernel plugin " + cache.folder.string()) &&
          Catch::Contains("fitzhugh_nagumo.so is refused: the plugin has cell-kernel ABI version " +
                          std::to_string(stale) + ", this muscle-emg reads version " +
                          std::to_string(MUSCLE_EMG_CELL_KERNEL_ABI)) &&
          Catch::EndsWith("fitzhugh_nagumo.cpp)"));
  REQUIRE_THROWS_WITH(
      load_cell_kernel_plugin(toy_source("fhn-1"), "fhn-other", PETSC_COMM_WORLD, cache.options()),
      Catch::Contains("source hash 'fhn-1' is not the model's 'fhn-other'"));
}

TEST_CASE("a compile failure shows the compiler's first error and keeps the source", "[cell][plugin][mpi]") {
  const TestCache cache;
  const std::string broken =
      "#include \"muscle_emg/cell/cell_kernel_abi.h\"\nint f() { return undeclared_name; }\n";
  std::string message;
  try {
    load_cell_kernel_plugin(broken, "broken", PETSC_COMM_WORLD, cache.options("broken"));
  } catch (const RuntimeError& error) {
    message = error.what();
  }
  INFO(message);
  REQUIRE_THAT(message, Catch::StartsWith(
                            "toy/broken.cellml: compiling the generated cell kernel failed (exit code 1):"));
  REQUIRE_THAT(message, Catch::Contains("broken.cpp:2:") && Catch::Contains("undeclared_name"));
  const std::string kept = message.substr(message.find("source kept at ") + 15,
                                          message.find(", full log") - message.find("source kept at ") - 15);
  REQUIRE(read_text(kept) == broken);
  // The next attempt (the user fixed nothing) compiles again rather than loading half a result.
  REQUIRE_THROWS_AS(load_cell_kernel_plugin(broken, "broken", PETSC_COMM_WORLD, cache.options("broken")),
                    RuntimeError);
  REQUIRE(cache.compilations().first == 2);
}

TEST_CASE("a missing compiler or an unusable cache folder is a clear error", "[cell][plugin][mpi]") {
  const TestCache cache;
  CellKernelPluginOptions options = cache.options();
  options.compiler = "/nonexistent/bin/c++";
  REQUIRE_THROWS_WITH(load_cell_kernel_plugin(toy_source("fhn-1"), "fhn-1", PETSC_COMM_WORLD, options),
                      Catch::StartsWith("toy/fitzhugh_nagumo.cellml: cannot run the C++ compiler "
                                        "'/nonexistent/bin/c++': No such file or directory"));
  options = cache.options();
  const fs::path file = cache.folder / "a-file";
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) std::ofstream(file) << "x";
  MPI_Barrier(PETSC_COMM_WORLD);
  options.cache = (file / "cache").string();
  REQUIRE_THROWS_WITH(
      load_cell_kernel_plugin(toy_source("fhn-1"), "fhn-1", PETSC_COMM_WORLD, options),
      Catch::StartsWith("cannot create the cell-kernel cache folder " + (file / "cache").string()));
}

TEST_CASE("the default cache folder comes from MUSCLE_EMG_CACHE, XDG_CACHE_HOME or HOME", "[cell][plugin]") {
  const auto saved = [](const char* name) {
    const char* value = std::getenv(name);
    return value ? std::optional<std::string>(value) : std::nullopt;
  };
  const auto cache = saved("MUSCLE_EMG_CACHE"), xdg = saved("XDG_CACHE_HOME"), home = saved("HOME");
  setenv("MUSCLE_EMG_CACHE", "/scratch/me/cache", 1);
  setenv("XDG_CACHE_HOME", "/xdg", 1);
  setenv("HOME", "/home/me", 1);
  CHECK(default_cell_kernel_cache() == "/scratch/me/cache");
  unsetenv("MUSCLE_EMG_CACHE");
  CHECK(default_cell_kernel_cache() == "/xdg/muscle-emg");
  unsetenv("XDG_CACHE_HOME");
  CHECK(default_cell_kernel_cache() == "/home/me/.cache/muscle-emg");
  unsetenv("HOME");
  CHECK_THROWS_AS(default_cell_kernel_cache(), RuntimeError);
  const auto restore = [](const char* name, const std::optional<std::string>& value) {
    if (value)
      setenv(name, value->c_str(), 1);
    else
      unsetenv(name);
  };
  restore("MUSCLE_EMG_CACHE", cache);
  restore("XDG_CACHE_HOME", xdg);
  restore("HOME", home);
}

// Run by test_second_run.sh (hidden from the default run): one start-up of a process against the
// cache in $MUSCLE_EMG_CACHE, the default folder; prints whether it compiled.
TEST_CASE("one run's load of the toy plugin from the default cache", "[.second-run]") {
  CellKernelPluginInfo info;
  CellKernelPluginOptions options;
  options.name = "fitzhugh_nagumo";
  const CellKernelTable& table =
      load_cell_kernel_plugin(toy_source("fhn-run"), "fhn-run", PETSC_COMM_WORLD, options, &info);
  REQUIRE(table.state_count == 2);
  if (test::rank() == 0)
    std::printf("plugin: compiled %s, library %s\n", info.compiled ? "yes" : "no", info.library.c_str());
}
