// The two-player game as two payoff matrices, the fast case of NormalFormGame: A holds the row
// player's (player 0's) payoffs, B the column player's, both row-major rows x cols.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

template <class T>
struct Bimatrix {
  int rows = 0, cols = 0;
  std::vector<T> a, b;  // row-major, rows * cols each

  Bimatrix() = default;
  Bimatrix(int r, int c) : rows(r), cols(c), a(static_cast<std::size_t>(r) * c, T(0)), b(a) {}
  // From row-major arrays.
  Bimatrix(int r, int c, std::vector<T> a_values, std::vector<T> b_values)
      : rows(r), cols(c), a(std::move(a_values)), b(std::move(b_values)) {
    if (a.size() != static_cast<std::size_t>(r) * c || b.size() != a.size())
      throw Error("Bimatrix: payoff arrays must have rows * cols entries");
  }
  // From a function f(r, c) -> {payoff of row player, payoff of column player}.
  template <class F>
  static Bimatrix from_function(int r, int c, F&& f) {
    Bimatrix g(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) {
        auto [x, y] = f(i, j);
        g.A(i, j) = x;
        g.B(i, j) = y;
      }
    return g;
  }

  T& A(int r, int c) { return a[static_cast<std::size_t>(r) * cols + c]; }
  T& B(int r, int c) { return b[static_cast<std::size_t>(r) * cols + c]; }
  const T& A(int r, int c) const { return a[static_cast<std::size_t>(r) * cols + c]; }
  const T& B(int r, int c) const { return b[static_cast<std::size_t>(r) * cols + c]; }

  // The same game with the players' roles exchanged (B^T, A^T).
  Bimatrix transposed() const {
    Bimatrix t(cols, rows);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        t.A(j, i) = B(i, j);
        t.B(j, i) = A(i, j);
      }
    return t;
  }
};

// Throws Error unless the game has exactly two players.
template <class T>
Bimatrix<T> to_bimatrix(const NormalFormGame<T>& game) {
  if (game.num_players() != 2)
    throw Error("to_bimatrix: the game has " + std::to_string(game.num_players()) + " players, not 2");
  Bimatrix<T> g(game.num_actions(0), game.num_actions(1));
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) {
      const std::size_t p = static_cast<std::size_t>(i) * g.cols + j;  // profile index (player 0 major)
      g.A(i, j) = game.payoff(p, 0);
      g.B(i, j) = game.payoff(p, 1);
    }
  return g;
}

template <class T>
NormalFormGame<T> to_normal_form(const Bimatrix<T>& g) {
  NormalFormGame<T> game({g.rows, g.cols});
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) {
      const std::size_t p = static_cast<std::size_t>(i) * g.cols + j;
      game.payoff(p, 0) = g.A(i, j);
      game.payoff(p, 1) = g.B(i, j);
    }
  return game;
}

}  // namespace nashgrid
