#include "muscle_emg/motor/firing_table_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

std::ifstream open_input(const std::string& path, const char* what) {
  std::error_code ec;
  // A device or a FIFO (/dev/zero, a pipe) would be read without end.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": the " + std::string(what) +
                     " file is not a regular file (a directory, device or pipe)");
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the " + std::string(what) + " file '" + path + "'");
  return in;
}

[[noreturn]] void fail_at(const std::string& path, long line, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

std::string fmt_fields(std::size_t n) {
  return n == 1 ? std::string("one field") : std::to_string(n) + " fields";
}

}  // namespace

// ---------------------------------------------------------------- MU_firing_times_*.txt

FiringTable FiringTable::read(const std::string& path) {
  std::ifstream in = open_input(path, "firing table");
  FiringTable table;
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream row(line);
    std::string token;
    std::vector<int> fires;
    std::size_t columns = 0;
    while (row >> token) {
      // np.genfromtxt reads floats: accept "1", "1.0", "0", "0.0".
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || (v != 0.0 && v != 1.0)) {
        fail_at(path, number,
                "entry '" + token + "' in column " + std::to_string(columns + 1) +
                    " is not 0 or 1 (expected a 0/1 table: rows = time steps, columns = MUs)");
      }
      if (v == 1.0) fires.push_back(static_cast<int>(columns));
      ++columns;
    }
    if (columns == 0) continue;  // blank line
    if (table.columns_ == 0) table.columns_ = columns;
    if (columns != table.columns_) {
      fail_at(path, number,
              "row has " + std::to_string(columns) + " columns, the first row " +
                  std::to_string(table.columns_) + " (expected one column per MU in every row)");
    }
    table.firing_columns_.push_back(std::move(fires));
  }
  if (table.firing_columns_.empty()) throw InputError(path + ": the firing table has no rows");
  return table;
}

FiringTimes FiringTable::firing_times(int mu_count, double interval, double start_time, double end_time,
                                      bool repeat) const {
  MUSCLE_EMG_VERIFY(interval > 0.0, "the row interval must be positive");
  FiringTimes times(static_cast<std::size_t>(mu_count));
  const auto first = static_cast<long>(std::ceil(std::max(0.0, start_time) / interval - 1e-9));
  const long last_row =
      repeat ? static_cast<long>(std::ceil(end_time / interval)) : static_cast<long>(rows());
  for (long r = first; r < last_row; ++r) {
    const double t = static_cast<double>(r) * interval;
    if (t >= end_time) break;
    const std::vector<int>& fires = firing_columns_[static_cast<std::size_t>(r) % rows()];
    if (fires.empty()) continue;
    // MU m reads column m mod columns (opendihu's wrap of the MU number).
    for (int m = 0; m < mu_count; ++m) {
      const int column = static_cast<int>(static_cast<std::size_t>(m) % columns_);
      if (std::binary_search(fires.begin(), fires.end(), column))
        times[static_cast<std::size_t>(m)].push_back(t);
    }
  }
  return times;
}

// ---------------------------------------------------------------- MU_fibre_distribution_*.txt

namespace {

// Calls visit(index, mu) for every entry of an opendihu fiber distribution (mu 0-based, -1 for
// "none"), streaming; returns the entry count.
template <class Visit>
long for_each_distribution_entry(const std::string& path, int mu_count, Visit visit) {
  std::ifstream in = open_input(path, "fiber distribution");
  std::string token;
  long index = 0, line = 1;
  auto take = [&] {
    char* end = nullptr;
    const long v = std::strtol(token.c_str(), &end, 10);
    if (end == token.c_str() || *end != '\0' || v < 1 || v > mu_count + 1) {
      fail_at(path, line,
              "entry " + std::to_string(index + 1) + " '" + token + "' is not an MU number in 1.." +
                  std::to_string(mu_count) + " (or " + std::to_string(mu_count + 1) + " for none)");
    }
    visit(index++, v == mu_count + 1 ? -1 : static_cast<int>(v - 1));
    token.clear();
  };
  char ch = 0;
  while (in.get(ch)) {
    if (std::isspace(static_cast<unsigned char>(ch))) {
      if (!token.empty()) take();
      if (ch == '\n') ++line;
    } else {
      token.push_back(ch);
    }
  }
  if (!token.empty()) take();
  return index;
}

}  // namespace

void check_fiber_distribution(const std::string& path, int mu_count) {
  if (for_each_distribution_entry(path, mu_count, [](long, int) {}) == 0) {
    throw InputError(path + ": the fiber distribution is empty");
  }
}

std::vector<int> read_fiber_distribution(const std::string& path, const FiberColumns& c, int mu_count) {
  // Pass 1: the entry count L (opendihu gives fiber f the entry f mod L). Pass 2: the entries
  // of the local fibers, without holding the whole list.
  const long length = for_each_distribution_entry(path, mu_count, [](long, int) {});
  if (length == 0) throw InputError(path + ": the fiber distribution is empty");
  std::vector<std::pair<long, std::size_t>> wanted;  // (entry, local column)
  for (PetscInt j = c.box.ys; j < c.box.ys + c.box.ny && c.local_count() > 0; ++j) {
    for (PetscInt i = c.box.xs; i < c.box.xs + c.box.nx; ++i) {
      wanted.emplace_back(static_cast<long>(c.natural_index(i, j)) % length,
                          static_cast<std::size_t>(c.local_index(i, j)));
    }
  }
  std::sort(wanted.begin(), wanted.end());
  std::vector<int> local_mu(static_cast<std::size_t>(c.local_count()), -1);
  std::size_t next = 0;
  for_each_distribution_entry(path, mu_count, [&](long index, int mu) {
    for (; next < wanted.size() && wanted[next].first == index; ++next) local_mu[wanted[next].second] = mu;
  });
  return local_mu;
}

// ---------------------------------------------------------------- CSV of (mu, time)

// The firing CSV's one format (docs/motor_units.md): lines `mu,time`, a 0-based MU index and a
// finite time >= 0 in ms, comma-separated (spaces around the fields allowed); blank lines and
// `#` comments skipped; at most one header line before the first firing, which must not begin
// with a number; at least one firing. Each bad line is an error FILE:LINE: what is wrong.
FiringTimes read_firing_csv(const std::string& path, int mu_count, double end_time) {
  std::ifstream in = open_input(path, "firing CSV");
  FiringTimes times(static_cast<std::size_t>(mu_count));
  const std::string expected = " (expected 'mu,time': a 0-based MU index and a time in ms, e.g. '3,12.5')";
  std::string line;
  long number = 0, firings = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    if (line.size() > 4096) fail_at(path, number, "a line of more than 4096 characters" + expected);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line.find(';') != std::string::npos)
      fail_at(path, number,
              "fields separated by ';'" + std::string(" (expected ',': 'mu,time', e.g. '3,12.5')"));
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string field; std::getline(split, field, ',');) {
      const auto b = field.find_first_not_of(" \t\r"), e = field.find_last_not_of(" \t\r");
      fields.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
    }
    auto is_number = [](const std::string& text) {
      char* end = nullptr;
      std::strtod(text.c_str(), &end);
      return !text.empty() && end != text.c_str();
    };
    if (header_allowed && !fields.empty() && !is_number(fields[0])) {  // a header: `mu,time_ms`
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (fields.size() != 2) {
      fail_at(path, number, fmt_fields(fields.size()) + expected);
    }
    char* end_mu = nullptr;
    char* end_t = nullptr;
    const long mu = std::strtol(fields[0].c_str(), &end_mu, 10);
    const double t = std::strtod(fields[1].c_str(), &end_t);
    if (fields[0].empty() || *end_mu != '\0')
      fail_at(path, number, "'" + fields[0] + "' is not an MU index" + expected);
    if (fields[1].empty() || *end_t != '\0') {
      const bool unit = end_t != fields[1].c_str();  // "12.5 ms": a number and more
      fail_at(
          path, number,
          "'" + fields[1] + "' is not a time" +
              (unit ? std::string(" (expected a bare number in ms: the column's unit is ms, write no unit)")
                    : expected));
    }
    if (!std::isfinite(t)) fail_at(path, number, "'" + fields[1] + "' is not a finite time" + expected);
    if (mu < 0 || mu >= mu_count) {
      fail_at(path, number,
              "MU " + std::to_string(mu) + " outside 0.." + std::to_string(mu_count - 1) +
                  " (expected a 0-based index below motor_units.count)");
    }
    if (!(t >= 0.0)) fail_at(path, number, "negative firing time (expected a time >= 0 ms)");
    ++firings;
    if (t < end_time) times[static_cast<std::size_t>(mu)].push_back(t);
  }
  if (firings == 0) {
    throw InputError(path + ": no firing in it (" + std::to_string(number) +
                     " lines of header, comments or blanks; expected lines 'mu,time', e.g. '3,12.5')");
  }
  for (auto& v : times) std::sort(v.begin(), v.end());
  return times;
}

}  // namespace muscle_emg
