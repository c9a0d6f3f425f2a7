// Explicit firings: opendihu/OpenCMISS firing tables and fiber distributions, and the CSV.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "muscle_emg/motor/counter_random.hpp"
#include "muscle_emg/motor/firing_table_import.hpp"
#include "muscle_emg/util/error.hpp"

using namespace muscle_emg;

namespace {

const std::string data = std::string(MUSCLE_EMG_SOURCE_DIR) + "/tests/data/";

FiberColumns grid(PetscInt fx, PetscInt fy, PetscInt xs, PetscInt ys, PetscInt nx, PetscInt ny) {
  FiberColumns c;
  c.fibers_x = fx;
  c.fibers_y = fy;
  c.fiber_nodes = 5;
  c.box = {xs, ys, 0, nx, ny, 5};
  return c;
}

std::string temporary(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("muscle_emg_" + name);
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST_CASE("the opendihu sample firing table gives the firings written in it", "[motor]") {
  const FiringTable table = FiringTable::read(data + "MU_firing_times_sample.txt");
  REQUIRE(table.rows() == 8);
  REQUIRE(table.columns() == 5);
  // Read off the file by hand: row r fires at r * 10 ms.
  const FiringTimes once = table.firing_times(5, 10.0, 0.0, 80.0, false);
  CHECK(once[0] == std::vector<double>{0, 20, 40, 60});
  CHECK(once[1] == std::vector<double>{0, 30, 60});
  CHECK(once[2] == std::vector<double>{0, 40});
  CHECK(once[3] == std::vector<double>{0, 50});
  CHECK(once[4] == std::vector<double>{0, 60});
  // opendihu wraps the rows: row r mod 8 at r * 10 ms.
  const FiringTimes repeated = table.firing_times(5, 10.0, 0.0, 170.0, true);
  CHECK(repeated[3] == std::vector<double>{0, 50, 80, 130, 160});
  CHECK(table.firing_times(5, 10.0, 0.0, 170.0, false)[3] == std::vector<double>{0, 50});
  // Skipped rows before the start time, and MU numbers wrapping modulo the columns.
  CHECK(table.firing_times(5, 10.0, 25.0, 80.0, false)[0] == std::vector<double>{40, 60});
  CHECK(table.firing_times(7, 10.0, 0.0, 80.0, false)[6] == once[1]);
}

TEST_CASE("a random opendihu-format table reproduces every firing it encodes", "[motor]") {
  const int rows = 200, columns = 37;
  std::string text;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const bool fire = random_uniform(99, RandomStream::firing, static_cast<std::uint64_t>(r),
                                       static_cast<std::uint64_t>(c)) < 0.1;
      text += (c ? " " : "") + std::string(fire ? "1" : "0");
    }
    text += "\n";
  }
  const FiringTimes times =
      FiringTable::read(temporary("table.txt", text)).firing_times(columns, 2.5, 0.0, 1e9, false);
  for (int c = 0; c < columns; ++c) {
    std::vector<double> expected;
    for (int r = 0; r < rows; ++r) {
      if (random_uniform(99, RandomStream::firing, static_cast<std::uint64_t>(r),
                         static_cast<std::uint64_t>(c)) < 0.1) {
        expected.push_back(2.5 * r);
      }
    }
    CHECK(times[static_cast<std::size_t>(c)] == expected);
  }
}

TEST_CASE("malformed firing tables are input errors", "[motor]") {
  CHECK_THROWS_AS(FiringTable::read(temporary("bad1.txt", "1 0 1\n0 1\n")), InputError);
  CHECK_THROWS_AS(FiringTable::read(temporary("bad2.txt", "1 0 2\n")), InputError);
  CHECK_THROWS_AS(FiringTable::read(data + "does_not_exist.txt"), InputError);
}

TEST_CASE("an opendihu fiber distribution assigns the local fibers", "[motor]") {
  // The file, 1-based MUs of fibers i + 5 j; 5 means none.
  const std::vector<int> file{1, 2, 2, 3, 1, 4, 4, 2, 3, 3, 1, 2, 5, 4, 2, 3, 1, 1, 4, 4, 2, 3, 3, 4, 1};
  const auto whole =
      read_fiber_distribution(data + "MU_fibre_distribution_5x5.txt", grid(5, 5, 0, 0, 5, 5), 4);
  REQUIRE(whole.size() == 25);
  for (std::size_t f = 0; f < 25; ++f) CHECK(whole[f] == (file[f] == 5 ? -1 : file[f] - 1));
  // A rank owning the box i in [2, 5), j in [1, 4) reads only its own fibers.
  const FiberColumns part = grid(5, 5, 2, 1, 3, 3);
  const auto local = read_fiber_distribution(data + "MU_fibre_distribution_5x5.txt", part, 4);
  for (PetscInt j = 1; j < 4; ++j) {
    for (PetscInt i = 2; i < 5; ++i) {
      const int v = file[static_cast<std::size_t>(i + 5 * j)];
      CHECK(local[static_cast<std::size_t>(part.local_index(i, j))] == (v == 5 ? -1 : v - 1));
    }
  }
  // A larger grid wraps the list (opendihu: fiber f takes entry f mod 25).
  const auto wrapped =
      read_fiber_distribution(data + "MU_fibre_distribution_5x5.txt", grid(7, 7, 0, 0, 7, 7), 4);
  for (std::size_t f = 0; f < 49; ++f) CHECK(wrapped[f] == (file[f % 25] == 5 ? -1 : file[f % 25] - 1));
  CHECK_THROWS_AS(read_fiber_distribution(data + "MU_fibre_distribution_5x5.txt", grid(5, 5, 0, 0, 5, 5), 3),
                  InputError);
}

TEST_CASE("the firing CSV round-trips MU indices and times", "[motor]") {
  const FiringTimes t = read_firing_csv(data + "firings_sample.csv", 3, 200.0);
  CHECK(t[0] == std::vector<double>{3.25});  // 250 ms lies beyond the end time
  CHECK(t[1] == std::vector<double>{100.0});
  CHECK(t[2] == std::vector<double>{4.0, 15.5});
  CHECK_THROWS_AS(read_firing_csv(data + "firings_sample.csv", 2, 200.0), InputError);  // MU 2 of 2
  CHECK_THROWS_AS(read_firing_csv(temporary("bad.csv", "mu,time\n1,2\nx,3\n"), 3, 10.0), InputError);
}

namespace {
// The message of the InputError reading TEXT as a firing CSV of 3 MUs raises, "" when none.
std::string csv_error(const std::string& name, const std::string& text) {
  try {
    read_firing_csv(temporary(name, text), 3, 100.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a bad line of a firing CSV is located FILE:LINE with what is wrong", "[motor]") {
  using Catch::Matchers::Contains;
  using Catch::Matchers::EndsWith;
  CHECK_THAT(csv_error("semi.csv", "mu;time\n0;1.5\n"), Contains("semi.csv:1: fields separated by ';'"));
  CHECK_THAT(csv_error("unit.csv", "0,1.5 ms\n1,2\n"),
             Contains("unit.csv:1: '1.5 ms' is not a time (expected a bare number in ms"));
  CHECK_THAT(csv_error("inf.csv", "mu,time\n0,1\n1,inf\n"),
             Contains("inf.csv:3: 'inf' is not a finite time"));
  CHECK_THAT(csv_error("nan.csv", "0,nan\n"), Contains("nan.csv:1: 'nan' is not a finite time"));
  CHECK_THAT(csv_error("three.csv", "0,1,2\n"), Contains("three.csv:1: 3 fields"));
  CHECK_THAT(csv_error("one.csv", "mu,time\n5\n"), Contains("one.csv:2: one field"));
  CHECK_THAT(csv_error("header.csv", "# firings\nmu,time_ms\n\n"),
             EndsWith("header.csv: no firing in it (3 lines of header, comments or blanks; expected lines "
                      "'mu,time', e.g. '3,12.5')"));
  CHECK_THAT(csv_error("two_headers.csv", "mu,time\nmu,time\n0,1\n"),
             Contains("two_headers.csv:2: 'mu' is not an MU index"));
  CHECK_THAT(csv_error("spaces.csv", "mu , time\n 0 , 1.5 \n2,3\n"), Contains(""));
  CHECK(csv_error("spaces.csv", "mu , time\n 0 , 1.5 \n2,3\n").empty());
  // A device is read without end: refused before it is opened.
  try {
    read_firing_csv("/dev/zero", 3, 100.0);
    FAIL("/dev/zero was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("/dev/zero: the firing CSV file is not a regular file"));
  }
}
