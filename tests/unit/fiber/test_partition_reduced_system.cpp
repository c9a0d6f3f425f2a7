// The partition method's reduced system (PartitionReducedSystem, O(P) block LU) at P = 1..24
// segments: the fiber assembled from its segment solves and the reduced system's end values
// against a Thomas solve of the whole fiber (independent of the partition), and the end values
// against the dense LU with partial pivoting that Monodomain1D used before (the baseline kept in
// partition_reference.hpp). Cases: Crank-Nicolson with lumped and consistent mass (positive
// off-diagonals below dt = h^2 / (6 theta c)), implicit Euler at a 10 ms step (the segments couple
// strongly), graded element lengths, and segments of 1, 2 and 3 nodes.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "muscle_emg/fiber/monodomain_1d.hpp"
#include "muscle_emg/util/error.hpp"
#include "partition_reference.hpp"

using namespace muscle_emg;

namespace {

struct Case {
  const char* name;
  double dt, theta;  // [ms]
  bool consistent;
  bool graded;
};

constexpr double c = 3.828 / 500.0;  // sigma_eff / (Am Cm) [cm^2/ms]
constexpr std::size_t fibers = 5;

// Segment lengths that include 1-, 2- and 3-node segments between longer ones.
std::vector<std::size_t> segment_starts(int P) {
  const std::size_t pattern[] = {40, 1, 17, 2, 61, 3, 1, 29};
  std::vector<std::size_t> first{0};
  for (int r = 0; r < P; ++r) first.push_back(first.back() + pattern[r % 8]);
  return first;
}

test::SplitFibers split(const Case& k, int P) {
  const std::vector<std::size_t> first = segment_starts(P);
  const std::size_t n = first.back();
  std::vector<test::TridiagonalFiber> all;
  std::vector<std::vector<double>> b;
  for (std::size_t f = 0; f < fibers; ++f) {
    std::vector<double> h(n - 1);
    for (std::size_t e = 0; e < h.size(); ++e)
      h[e] = 0.01 * (1.0 + 0.1 * f) * (k.graded ? 0.5 + 1.5 * (0.5 + 0.5 * std::sin(0.37 * e + f)) : 1.0);
    all.emplace_back(h, k.dt * c, k.theta, k.consistent);
    std::vector<double> rhs(all.back().diag.size());
    for (std::size_t i = 0; i < rhs.size(); ++i)
      rhs[i] = -75.0 + 100.0 * std::exp(-0.01 * (i - 30.0 * f) * (i - 30.0 * f));
    b.push_back(rhs);
  }
  return test::SplitFibers(std::move(all), first, std::move(b));
}

}  // namespace

TEST_CASE("partition reduced system: equals the whole-fiber solve and the dense LU at 1 to 24 segments",
          "[fiber][partition]") {
  const Case cases[] = {{"CN lumped, 1 us", 0.001, 0.5, false, false},
                        {"CN consistent, 0.1 us (positive off-diagonals)", 1e-4, 0.5, true, false},
                        {"implicit Euler lumped, 10 ms", 10.0, 1.0, false, false},
                        {"CN consistent, graded elements, 50 us", 0.05, 0.5, true, true}};
  for (const Case& k : cases)
    for (int P = 1; P <= 24; ++P) {
      INFO(k.name << ", " << P << " segments");
      test::SplitFibers s = split(k, P);
      std::vector<double> ends = s.rhs, dense_ends = s.rhs;
      PartitionReducedSystem(P, fibers, s.coefficients.data()).solve(ends.data());
      test::DenseReducedSystem(P, fibers, s.coefficients.data()).solve(dense_ends.data());
      double to_dense = 0, to_whole = 0, scale = 0;
      for (std::size_t i = 0; i < ends.size(); ++i) {
        to_dense = std::max(to_dense, std::abs(ends[i] - dense_ends[i]));
        scale = std::max(scale, std::abs(dense_ends[i]));
      }
      for (std::size_t f = 0; f < fibers; ++f) {
        std::vector<double> whole = s.b[f];
        s.fibers[f].solve(whole.data());
        const std::vector<double> x = s.assemble(f, ends);
        for (std::size_t i = 0; i < x.size(); ++i) to_whole = std::max(to_whole, std::abs(x[i] - whole[i]));
      }
      CHECK(to_dense <= 1e-13 * scale);
      CHECK(to_whole <= 1e-12 * scale);
    }
}

TEST_CASE("partition reduced system: a system that is not diagonally dominant is refused",
          "[fiber][partition]") {
  // alpha_1 delta_0 = 1: the interface block [1 delta_0; alpha_1 1] is singular.
  std::vector<double> coefficients(4 * 2, 0.0);
  coefficients[3] = 1.0;      // delta_0
  coefficients[4 + 0] = 1.0;  // alpha_1
  CHECK_THROWS_AS(PartitionReducedSystem(2, 1, coefficients.data()), RuntimeError);
}
