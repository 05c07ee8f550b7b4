//! \file fitting/internal/banded_solve.h
//! The O(n) solvers of patch fitting: a tridiagonal (Thomas) factorisation for the
//! interpolation systems of thesis 4.2.3 and a banded Cholesky factorisation for the
//! least-squares normal equations. Both factor once and solve for many right-hand
//! sides at once: the sides are rows of Vec3, `width` of them side by side, so the
//! inner loops run over contiguous memory.
#ifndef QUADPART_FITTING_INTERNAL_BANDED_SOLVE_H
#define QUADPART_FITTING_INTERNAL_BANDED_SOLVE_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace quadpart {
namespace internal {

//! Tridiagonal matrix, row k: sub[k−1] x_{k−1} + diag[k] x_k + super[k] x_{k+1},
//! factored without pivoting (Thomas; the systems here are strictly diagonally
//! dominant by rows, which keeps it stable).
class Tridiagonal_factor {
public:
  Tridiagonal_factor(const std::vector<double>& sub, const std::vector<double>& diag, const std::vector<double>& super)
      : a_(sub) {
    const std::size_t n = diag.size();
    inv_.resize(n);
    c_.resize(n);
    double prev_c = 0;
    for (std::size_t k = 0; k < n; ++k) {
      double den = diag[k] - (k ? a_[k - 1] * prev_c : 0.0);
      inv_[k] = 1.0 / den;
      c_[k] = k + 1 < n ? super[k] * inv_[k] : 0.0;
      prev_c = c_[k];
    }
  }
  std::size_t size() const { return inv_.size(); }

  //! Solves in place for `width` right-hand sides: unknown k of side s is
  //! x[k * row_stride + s * col_stride].
  void solve(Vec3* x, std::size_t width, std::size_t row_stride, std::size_t col_stride) const {
    const std::size_t n = inv_.size();
    for (std::size_t s = 0; s < width; ++s) x[s * col_stride] *= inv_[0];
    for (std::size_t k = 1; k < n; ++k) {
      Vec3* cur = x + k * row_stride;
      const Vec3* prev = cur - row_stride;
      const double e = a_[k - 1], inv = inv_[k];
      for (std::size_t s = 0; s < width; ++s) cur[s * col_stride] = (cur[s * col_stride] - e * prev[s * col_stride]) * inv;
    }
    for (std::size_t k = n - 1; k-- > 0;) {
      Vec3* cur = x + k * row_stride;
      const Vec3* next = cur + row_stride;
      const double c = c_[k];
      for (std::size_t s = 0; s < width; ++s) cur[s * col_stride] -= c * next[s * col_stride];
    }
  }

private:
  std::vector<double> a_, inv_, c_;
};

//! Symmetric positive definite band matrix of half-bandwidth w, stored by rows:
//! `at(i, j)` for i ≤ j ≤ i + w.
class Band_matrix {
public:
  Band_matrix(std::size_t n, std::size_t w) : n_(n), w_(w), a_(n * (w + 1), 0.0) {}
  std::size_t size() const { return n_; }
  std::size_t bandwidth() const { return w_; }
  double& at(std::size_t i, std::size_t j) { return a_[i * (w_ + 1) + (j - i)]; }
  double at(std::size_t i, std::size_t j) const { return a_[i * (w_ + 1) + (j - i)]; }
  //! Entry (i, j) of the full symmetric matrix (0 outside the band).
  double full(std::size_t i, std::size_t j) const {
    if (i > j) std::swap(i, j);
    return j - i <= w_ ? at(i, j) : 0.0;
  }
  //! The principal sub-block [first, first + count).
  Band_matrix block(std::size_t first, std::size_t count) const {
    Band_matrix b(count, w_);
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = i; j <= std::min(i + w_, count - 1); ++j) b.at(i, j) = at(first + i, first + j);
    return b;
  }

private:
  std::size_t n_, w_;
  std::vector<double> a_;
};

//! Banded Cholesky factor U^T U of a `Band_matrix` (U upper triangular, same band).
class Band_cholesky {
public:
  explicit Band_cholesky(const Band_matrix& m) : u_(m) {
    const std::size_t n = u_.size(), w = u_.bandwidth();
    for (std::size_t i = 0; i < n; ++i) {
      double d = u_.at(i, i);
      for (std::size_t k = i > w ? i - w : 0; k < i; ++k) d -= u_.at(k, i) * u_.at(k, i);
      if (!(d > 0)) throw Error("Band_cholesky: the normal equations are not positive definite at row " + std::to_string(i));
      const double r = std::sqrt(d);
      u_.at(i, i) = r;
      for (std::size_t j = i + 1; j <= std::min(i + w, n - 1); ++j) {
        double s = u_.at(i, j);
        for (std::size_t k = j > w ? j - w : 0; k < i; ++k) s -= u_.at(k, i) * u_.at(k, j);
        u_.at(i, j) = s / r;
      }
    }
  }

  //! Solves in place, the layout as in `Tridiagonal_factor::solve`.
  void solve(Vec3* x, std::size_t width, std::size_t row_stride, std::size_t col_stride) const {
    const std::size_t n = u_.size(), w = u_.bandwidth();
    for (std::size_t i = 0; i < n; ++i) {  // U^T y = b
      Vec3* xi = x + i * row_stride;
      for (std::size_t k = i > w ? i - w : 0; k < i; ++k) {
        const double c = u_.at(k, i);
        const Vec3* xk = x + k * row_stride;
        for (std::size_t s = 0; s < width; ++s) xi[s * col_stride] -= c * xk[s * col_stride];
      }
      const double inv = 1.0 / u_.at(i, i);
      for (std::size_t s = 0; s < width; ++s) xi[s * col_stride] *= inv;
    }
    for (std::size_t i = n; i-- > 0;) {  // U x = y
      Vec3* xi = x + i * row_stride;
      for (std::size_t j = i + 1; j <= std::min(i + w, n - 1); ++j) {
        const double c = u_.at(i, j);
        const Vec3* xj = x + j * row_stride;
        for (std::size_t s = 0; s < width; ++s) xi[s * col_stride] -= c * xj[s * col_stride];
      }
      const double inv = 1.0 / u_.at(i, i);
      for (std::size_t s = 0; s < width; ++s) xi[s * col_stride] *= inv;
    }
  }

private:
  Band_matrix u_;
};

} // namespace internal
} // namespace quadpart

#endif
