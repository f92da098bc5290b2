// Linear-programming solution concepts, solved with COIN-OR CLP: the minimax value and
// optimal strategies of a two-player zero-sum game (von Neumann; used by Minimax-Q and
// Foe-Q), correlated equilibria with the four objectives of CE-Q (Greenwald & Hall 2003,
// "Correlated-Q learning", sec. 3), and coarse correlated equilibria (Hannan; Moulin & Vial
// 1978), a weaker concept kept under its own name. All for n players over joint profiles.
#pragma once

#include <vector>

#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

// Player 0's payoffs are the zero-sum game (player 1's payoffs are ignored): `value` is the
// row player's minimax value, `row` a maximin strategy of player 0, `col` a minimax strategy
// of player 1. Two players only; throws Error otherwise, SolverError if the LP fails.
struct ZeroSumSolution {
  double value = 0;
  std::vector<double> row, col;
};
ZeroSumSolution solve_zero_sum(const NormalFormGame<double>& game);

// Player `player` against the coalition of all the others (Foe-Q for n players, Littman
// 2001): the maximin value max_x min_b sum_a x(a) u_player(a, b) over player's mixed
// strategies x and the coalition's joint pure actions b (the others' actions in player order,
// row-major; a pure reply suffices), and a maximin strategy x. One LP; for two players it is
// solve_zero_sum's row. Throws SolverError if the LP fails.
struct CoalitionMaximin {
  double value = 0;
  std::vector<double> strategy;  // over player's actions
};
CoalitionMaximin coalition_maximin(const NormalFormGame<double>& game, int player);

// Objectives of CE-Q: utilitarian maximizes the sum of expected payoffs, egalitarian the
// minimum of them, republican the maximum of them (the best over players; ties to the lowest
// player), libertarian the expected payoff of `player`.
enum class CeObjective { kUtilitarian, kEgalitarian, kRepublican, kLibertarian };

// A correlated equilibrium maximizing the objective: a probability distribution over pure
// profiles (indexed as NormalFormGame::profile_index) under which no player gains by
// deviating from a recommended action a to any a'. Throws SolverError if the LP fails.
std::vector<double> correlated_equilibrium(const NormalFormGame<double>& game, CeObjective objective,
                                           int player = 0);

// A coarse correlated equilibrium maximizing the objective: no player gains by committing to
// a fixed action a' before the recommendation (one constraint per player and action, not per
// pair). Every CE is a CCE, not conversely.
std::vector<double> coarse_correlated_equilibrium(const NormalFormGame<double>& game, CeObjective objective,
                                                  int player = 0);

// Expected payoff of every player under a distribution over profiles.
std::vector<double> expected_payoffs(const NormalFormGame<double>& game,
                                     const std::vector<double>& distribution);

// Largest gain of any player from a deviation (a -> a' for CE, committing to a' for CCE).
double correlated_regret(const NormalFormGame<double>& game, const std::vector<double>& distribution);
double coarse_correlated_regret(const NormalFormGame<double>& game, const std::vector<double>& distribution);

namespace detail {
// For the test that checks it: every program is solved on a copy of one untouched ClpSimplex
// (building a new one costs more than solving these small programs); with `on`, this thread
// constructs a new ClpSimplex per program instead, as before. The results are the same bit
// for bit.
void use_new_clp_models(bool on);
}  // namespace detail

}  // namespace nashgrid
