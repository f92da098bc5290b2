#include "nashgrid/equilibrium/nplayer_simpdiv.h"

#include <algorithm>
#include <cmath>

#include "nashgrid/equilibrium/nplayer_newton.h"

namespace nashgrid::nplayer {

// x (reduced, D entries) -> flat profile s by the retraction onto the product of simplices.
void SimplicialSubdivision::reduce_and_retract(const double* x, std::vector<double>& s) {
  s.assign(off_[n_], 0.0);
  int r = 0;
  for (int p = 0; p < n_; ++p) {
    const int m = game_->num_actions(p);
    double sum = 0;
    for (int a = 0; a < m - 1; ++a) sum += s[off_[p] + a] = x[r++];
    s[off_[p] + m - 1] = 1.0 - sum;
    project_to_simplex(&s[off_[p]], m, scratch_.data());
  }
}

// Column (1, g(vertex)) of a vertex of the triangulation (grid coordinates, last one = level).
void SimplicialSubdivision::label(const std::vector<int>& vertex, double* out) {
  out[0] = 1.0;
  for (int i = 0; i < d_; ++i) x_[i] = origin_[i] + delta_ * vertex[i];
  if (vertex[d_] == 0) {
    for (int i = 0; i < d_; ++i) out[1 + i] = x_[i] - v_[i];
    return;
  }
  reduce_and_retract(x_.data(), s_);
  deviation_values(*game_, off_, s_, u_);
  fs_ = s_;
  for (int p = 0; p < n_; ++p) {
    const int m = game_->num_actions(p);
    for (int a = 0; a < m; ++a) fs_[off_[p] + a] += alpha_ * u_[off_[p] + a];
    project_to_simplex(&fs_[off_[p]], m, scratch_.data());
  }
  int r = 0;
  for (int p = 0; p < n_; ++p)
    for (int a = 0; a < game_->num_actions(p) - 1; ++a, ++r) out[1 + r] = x_[r] - fs_[off_[p] + a];
}

// binv_ = inverse of b_ (both (D+1) x (D+1), column k of b_ = slot k) by Gauss-Jordan.
bool SimplicialSubdivision::refactor() {
  const int m = d_ + 1;
  std::vector<double> a(static_cast<std::size_t>(m) * m);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < m; ++c) a[r * m + c] = b_[c * m + r];  // b_ stored by column
  binv_.assign(static_cast<std::size_t>(m) * m, 0.0);
  for (int r = 0; r < m; ++r) binv_[r * m + r] = 1;
  for (int c = 0; c < m; ++c) {
    int piv = c;
    for (int r = c + 1; r < m; ++r)
      if (std::abs(a[r * m + c]) > std::abs(a[piv * m + c])) piv = r;
    if (!(std::abs(a[piv * m + c]) > 1e-300)) return false;
    if (piv != c)
      for (int k = 0; k < m; ++k) {
        std::swap(a[c * m + k], a[piv * m + k]);
        std::swap(binv_[c * m + k], binv_[piv * m + k]);
      }
    const double inv = 1.0 / a[c * m + c];
    for (int k = 0; k < m; ++k) {
      a[c * m + k] *= inv;
      binv_[c * m + k] *= inv;
    }
    for (int r = 0; r < m; ++r) {
      if (r == c) continue;
      const double f = a[r * m + c];
      if (f == 0) continue;
      for (int k = 0; k < m; ++k) {
        a[r * m + k] -= f * a[c * m + k];
        binv_[r * m + k] -= f * binv_[c * m + k];
      }
    }
  }
  return true;
}

SimplicialPath SimplicialSubdivision::run(const NormalFormGame<double>& game,
                                          const std::vector<double>& start, double delta, double step,
                                          long max_pivots, std::chrono::steady_clock::time_point deadline) {
  SimplicialPath out;
  game_ = &game;
  n_ = game.num_players();
  off_ = action_offsets(game.num_actions());
  d_ = off_[n_] - n_;
  delta_ = delta;
  const auto [lo, hi] = std::minmax_element(game.payoffs().begin(), game.payoffs().end());
  alpha_ = step / (*hi - *lo > 0 ? *hi - *lo : 1.0);
  const int m = d_ + 1;  // rows of the basis
  int maxk = 1;
  for (int p = 0; p < n_; ++p) maxk = std::max(maxk, game.num_actions(p));
  scratch_.assign(maxk, 0.0);
  u_.assign(off_[n_], 0.0);
  x_.assign(d_, 0.0);
  col_.assign(m, 0.0);
  dir_.assign(m, 0.0);
  v_.assign(d_, 0.0);
  {
    int r = 0;
    for (int p = 0; p < n_; ++p)
      for (int a = 0; a < game.num_actions(p) - 1; ++a) v_[r++] = start[off_[p] + a];
  }
  // Grid origin: v is the barycentre of the start facet (base 0, steps e_0, ..., e_{D-1}).
  origin_.assign(d_, 0.0);
  for (int j = 0; j < d_; ++j) origin_[j] = v_[j] - delta * static_cast<double>(d_ - j) / (d_ + 1);
  if (d_ == 0) {  // every player has one action
    out.ended = true;
    out.s.assign(off_[n_], 1.0);
    return out;
  }
  y0_.assign(m, 0);
  perm_.resize(m);
  for (int i = 0; i < m; ++i) perm_[i] = i;  // index d_ is the level
  slot_of_pos_.resize(m + 1);
  slot_vertex_.assign(m, std::vector<int>(m, 0));
  b_.assign(static_cast<std::size_t>(m) * m, 0.0);
  std::vector<int> vert(m);
  auto vertex_at = [&](int pos) {
    vert = y0_;
    for (int j = 0; j < pos; ++j) ++vert[perm_[j]];
  };
  for (int pos = 0; pos < m; ++pos) {
    vertex_at(pos);
    slot_vertex_[pos] = vert;
    slot_of_pos_[pos] = pos;
    label(vert, &b_[static_cast<std::size_t>(pos) * m]);
  }
  slot_of_pos_[m] = -1;
  if (!refactor()) return out;
  int enter = m;  // position of the vertex entering the basis
  std::vector<double> row_r(m);
  for (long pivot = 0; pivot < max_pivots; ++pivot) {
    if ((pivot & 255) == 255 && deadline != std::chrono::steady_clock::time_point{} &&
        std::chrono::steady_clock::now() >= deadline) {
      out.out_of_time = true;
      return out;
    }
    ++out.pivots;
    vertex_at(enter);
    label(vert, col_.data());
    for (int i = 0; i < m; ++i) {
      double s = 0;
      for (int k = 0; k < m; ++k) s += binv_[i * m + k] * col_[k];
      dir_[i] = s;
    }
    double dmax = 0;
    for (double v : dir_) dmax = std::max(dmax, std::abs(v));
    const double eps = 1e-12 * std::max(1.0, dmax);
    int r = -1;
    for (int i = 0; i < m; ++i) {
      if (!(dir_[i] > eps)) continue;
      if (r < 0) {
        r = i;
        continue;
      }
      // lexicographic minimum of row / dir
      for (int k = 0; k < m; ++k) {
        const double a = binv_[i * m + k] / dir_[i], b = binv_[r * m + k] / dir_[r];
        if (a < b - 1e-15 * (std::abs(a) + std::abs(b))) {
          r = i;
          break;
        }
        if (a > b + 1e-15 * (std::abs(a) + std::abs(b))) break;
      }
    }
    if (r < 0) return out;  // no leaving vertex: numerical breakdown
    // Pivot: the entering column takes slot r.
    const double inv = 1.0 / dir_[r];
    for (int k = 0; k < m; ++k) row_r[k] = binv_[r * m + k] * inv;
    for (int i = 0; i < m; ++i) {
      if (i == r) continue;
      const double f = dir_[i];
      if (f == 0) continue;
      for (int k = 0; k < m; ++k) binv_[i * m + k] -= f * row_r[k];
    }
    for (int k = 0; k < m; ++k) binv_[r * m + k] = row_r[k];
    std::copy(col_.begin(), col_.end(), b_.begin() + static_cast<std::ptrdiff_t>(r) * m);
    slot_vertex_[r] = vert;
    int leave = 0;
    while (slot_of_pos_[leave] != r) ++leave;
    slot_of_pos_[enter] = r;
    slot_of_pos_[leave] = -1;
    if ((pivot + 1) % 64 == 0 && !refactor()) return out;
    // The facet left behind lies at level 1: the path has ended.
    if (leave == 0 && perm_[0] == d_) {
      std::vector<double> xhat(d_, 0.0);
      for (int slot = 0; slot < m; ++slot) {
        const double lam = binv_[slot * m + 0];
        for (int i = 0; i < d_; ++i) xhat[i] += lam * (origin_[i] + delta_ * slot_vertex_[slot][i]);
      }
      reduce_and_retract(xhat.data(), out.s);
      out.ended = true;
      return out;
    }
    if (leave == m && perm_[m - 1] == d_) return out;  // back at level 0: breakdown
    // Freudenthal's pivot: replace the vertex at `leave` by its reflection.
    if (leave == 0) {
      ++y0_[perm_[0]];
      std::rotate(perm_.begin(), perm_.begin() + 1, perm_.end());
      std::rotate(slot_of_pos_.begin(), slot_of_pos_.begin() + 1, slot_of_pos_.end());
      enter = m;
    } else if (leave == m) {
      --y0_[perm_[m - 1]];
      std::rotate(perm_.begin(), perm_.end() - 1, perm_.end());
      std::rotate(slot_of_pos_.begin(), slot_of_pos_.end() - 1, slot_of_pos_.end());
      enter = 0;
    } else {
      std::swap(perm_[leave - 1], perm_[leave]);
      enter = leave;
    }
  }
  return out;
}

}  // namespace nashgrid::nplayer
