#pragma once
// Independent pieces for checking and timing the partition method's reduced system
// (muscle_emg::PartitionReducedSystem), shared by tests/unit/fiber and bench/fiber:
// - TridiagonalFiber: one fiber's theta-scheme matrix A = M + theta dt c K (lumped or consistent
//   mass, element lengths given) and a plain Thomas solve of the whole fiber;
// - SplitFibers: F such fibers cut into segments, each segment solved on its own (y = A_r^-1 b_r,
//   u = A_r^-1 e_1, w = A_r^-1 e_n) and the reduced system's coefficients and right-hand side
//   in the layouts PartitionReducedSystem takes; `assemble` the full solution from the end values;
// - DenseReducedSystem: the reduced system of 2P unknowns factored as a dense LU with partial
//   pivoting, the algorithm Monodomain1D used before the O(P) solve (kept here as the baseline;
//   its solve applies the row swaps before the forward substitution, which the production code
//   interleaved with it: wrong once a pivot actually moved a row, e.g. implicit Euler at 10 ms).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace muscle_emg::test {

struct TridiagonalFiber {
  std::vector<double> diag, off;  // off[i]: entry (i, i+1) = (i+1, i)

  // Element lengths `h` [cm] (nodes = h.size() + 1), s = dt c [cm^2].
  TridiagonalFiber(const std::vector<double>& h, double s, double theta, bool consistent) {
    const std::size_t n = h.size() + 1;
    diag.assign(n, 0.0);
    off.assign(n, 0.0);
    for (std::size_t e = 0; e < h.size(); ++e) {
      const double m_d = consistent ? h[e] / 3.0 : h[e] / 2.0, m_o = consistent ? h[e] / 6.0 : 0.0;
      diag[e] += m_d + theta * s / h[e];
      diag[e + 1] += m_d + theta * s / h[e];
      off[e] = m_o - theta * s / h[e];
    }
  }

  // Solves rows [first, first + n) of A alone (the segment's block) in place.
  void solve_block(std::size_t first, std::size_t n, double* x) const {
    std::vector<double> c(n);
    double pivot = diag[first];
    x[0] /= pivot;
    for (std::size_t i = 1; i < n; ++i) {
      c[i - 1] = off[first + i - 1] / pivot;
      pivot = diag[first + i] - off[first + i - 1] * c[i - 1];
      x[i] = (x[i] - off[first + i - 1] * x[i - 1]) / pivot;
    }
    for (std::size_t i = n - 1; i-- > 0;) x[i] -= c[i] * x[i + 1];
  }
  void solve(double* x) const { solve_block(0, diag.size(), x); }
};

struct SplitFibers {
  std::vector<TridiagonalFiber> fibers;
  std::vector<std::size_t> first;            // first node of each segment, then the node count
  std::vector<std::vector<double>> b;        // per fiber: the right-hand side
  std::vector<std::vector<double>> y, u, w;  // per fiber: the segment solves (whole-fiber length)
  std::vector<double> coefficients;          // [segment][4][fiber]: alpha, gamma, beta, delta
  std::vector<double> rhs;                   // [segment][2][fiber]: g = y_1, h = y_n

  std::size_t segments() const { return first.size() - 1; }

  SplitFibers(std::vector<TridiagonalFiber> all, std::vector<std::size_t> segment_first,
              std::vector<std::vector<double>> right_hand_sides)
      : fibers(std::move(all)), first(std::move(segment_first)), b(std::move(right_hand_sides)) {
    const std::size_t F = fibers.size(), P = segments();
    coefficients.assign(4 * F * P, 0.0);
    rhs.assign(2 * F * P, 0.0);
    y = u = w = std::vector<std::vector<double>>(F, std::vector<double>(first.back(), 0.0));
    for (std::size_t f = 0; f < F; ++f)
      for (std::size_t r = 0; r < P; ++r) {
        const std::size_t a = first[r], n = first[r + 1] - a, last = a + n - 1;
        std::copy(b[f].begin() + a, b[f].begin() + a + n, y[f].begin() + a);
        u[f][a] = 1.0;
        w[f][last] = 1.0;
        fibers[f].solve_block(a, n, y[f].data() + a);
        fibers[f].solve_block(a, n, u[f].data() + a);
        fibers[f].solve_block(a, n, w[f].data() + a);
        const double a_below = r > 0 ? fibers[f].off[a - 1] : 0.0,
                     a_above = r + 1 < P ? fibers[f].off[last] : 0.0;
        const double c[4] = {a_below * u[f][a], a_below * u[f][last], a_above * w[f][a],
                             a_above * w[f][last]};
        for (int k = 0; k < 4; ++k) coefficients[(4 * r + k) * F + f] = c[k];
        rhs[(2 * r) * F + f] = y[f][a];
        rhs[(2 * r + 1) * F + f] = y[f][last];
      }
  }

  // x = y - a_below x_L u - a_above x_R w per segment, from the end values [segment][2][fiber].
  std::vector<double> assemble(std::size_t f, const std::vector<double>& ends) const {
    const std::size_t F = fibers.size(), P = segments();
    std::vector<double> x(first.back());
    for (std::size_t r = 0; r < P; ++r) {
      const std::size_t a = first[r], last = first[r + 1] - 1;
      const double x_left = r > 0 ? ends[(2 * (r - 1) + 1) * F + f] : 0.0;
      const double x_right = r + 1 < P ? ends[(2 * (r + 1)) * F + f] : 0.0;
      const double a_below = r > 0 ? fibers[f].off[a - 1] : 0.0,
                   a_above = r + 1 < P ? fibers[f].off[last] : 0.0;
      for (std::size_t i = a; i <= last; ++i)
        x[i] = y[f][i] - a_below * x_left * u[f][i] - a_above * x_right * w[f][i];
    }
    return x;
  }
};

// The reduced system as one dense matrix of R = 2P unknowns per fiber (p_0, q_0, p_1, q_1, ...),
// LU with partial pivoting once, forward and back substitution per solve: O(P^2) per fiber.
class DenseReducedSystem {
 public:
  DenseReducedSystem(int segments, std::ptrdiff_t fibers, const double* c)
      : P_(segments), F_(fibers), R_(2 * segments) {
    lu_.assign(static_cast<std::size_t>(F_ * R_ * R_), 0.0);
    pivots_.assign(static_cast<std::size_t>(F_ * R_), 0);
    for (std::ptrdiff_t f = 0; f < F_; ++f) {
      double* a = lu_.data() + f * R_ * R_;
      for (int r = 0; r < P_; ++r) {
        const double u[2] = {c[(4 * r) * F_ + f], c[(4 * r + 1) * F_ + f]};
        const double w[2] = {c[(4 * r + 2) * F_ + f], c[(4 * r + 3) * F_ + f]};
        for (int end = 0; end < 2; ++end) {
          double* row = a + (2 * r + end) * R_;
          row[2 * r + end] += 1.0;
          if (r > 0) row[2 * r - 1] += u[end];
          if (r + 1 < P_) row[2 * r + 2] += w[end];
        }
      }
      int* piv = pivots_.data() + f * R_;
      for (int col = 0; col < R_; ++col) {
        int p = col;
        for (int r = col + 1; r < R_; ++r)
          if (std::abs(a[r * R_ + col]) > std::abs(a[p * R_ + col])) p = r;
        piv[col] = p;
        if (p != col)
          for (int k = 0; k < R_; ++k) std::swap(a[col * R_ + k], a[p * R_ + k]);
        if (a[col * R_ + col] == 0.0) throw std::runtime_error("DenseReducedSystem: singular");
        for (int r = col + 1; r < R_; ++r) {
          const double l = a[r * R_ + col] / a[col * R_ + col];
          a[r * R_ + col] = l;
          for (int k = col + 1; k < R_; ++k) a[r * R_ + k] -= l * a[col * R_ + k];
        }
      }
    }
    z_.assign(static_cast<std::size_t>(R_), 0.0);
  }

  // `ends` [segment][2][fiber]: right-hand side in, end values out, as PartitionReducedSystem.
  void solve(double* ends) {
    for (std::ptrdiff_t f = 0; f < F_; ++f) {
      for (int i = 0; i < R_; ++i) z_[i] = ends[i * F_ + f];
      const double* a = lu_.data() + f * R_ * R_;
      const int* piv = pivots_.data() + f * R_;
      // The factorization swapped whole rows (its multipliers too): PA = LU, so all of P first.
      for (int col = 0; col < R_; ++col) std::swap(z_[col], z_[piv[col]]);
      for (int col = 0; col < R_; ++col)
        for (int r = col + 1; r < R_; ++r) z_[r] -= a[r * R_ + col] * z_[col];
      for (int col = R_ - 1; col >= 0; --col) {
        for (int k = col + 1; k < R_; ++k) z_[col] -= a[col * R_ + k] * z_[k];
        z_[col] /= a[col * R_ + col];
      }
      for (int i = 0; i < R_; ++i) ends[i * F_ + f] = z_[i];
    }
  }

  std::size_t factor_bytes() const { return lu_.size() * sizeof(double); }

 private:
  int P_;
  std::ptrdiff_t F_;
  int R_;
  std::vector<double> lu_;
  std::vector<int> pivots_;
  std::vector<double> z_;
};

}  // namespace muscle_emg::test
