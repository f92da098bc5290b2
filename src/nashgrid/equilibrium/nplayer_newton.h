// Numerical kernels of the n-player solvers (nplayer_solver.h), in doubles over a
// NormalFormGame<double>. Mixed profiles are flat: player p's probabilities occupy
// [offset(p), offset(p) + num_actions(p)), players in order.
// - deviation values U[p][a] = u_p(a, s_-p), in one pass over the profiles (prefix and suffix
//   products of the others' probabilities), O(profiles * n);
// - Euclidean projection onto the probability simplex (the sort-based rule of Held, Wolfe &
//   Crowder 1974; see also Duchi et al. 2008);
// - Newton's method on the support system of a guessed support: every supported action of p
//   pays the same v_p and p's probabilities sum to one (Porter, Nudelman & Shoham 2008, the
//   system solved for one support), with a Levenberg-Marquardt step where the Jacobian is
//   singular (degenerate games have whole segments of solutions).
#pragma once

#include <span>
#include <vector>

#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid::nplayer {

// Offsets of each player's block in a flat profile; offsets.back() is the total.
std::vector<int> action_offsets(const std::vector<int>& num_actions);

// U[offset(p) + a] = player p's expected payoff from action a against s_-p.
void deviation_values(const NormalFormGame<double>& game, const std::vector<int>& offsets,
                      std::span<const double> s, std::span<double> u);

// Max over players of (best deviation - expected payoff); also each player's in `per_player`
// when it is not empty. `u` is a scratch of the profile's size.
double max_regret(const NormalFormGame<double>& game, const std::vector<int>& offsets,
                  std::span<const double> s, std::span<double> u, std::span<double> per_player = {});

// Projects y (k entries) onto {x >= 0, sum x = 1} in place; `scratch` has room for k.
void project_to_simplex(double* y, int k, double* scratch);

struct NewtonOptions {
  int iterations = 30;
  double residual = 1e-13;  // stop when every equation holds within this times the payoff range
};

// Newton on the support system of `support` (flat, true = supported) from the profile `s`
// (flat; unsupported entries are ignored and set to 0). On success `s` holds a profile with
// support within `support`, nonnegative, summing to one per player, whose supported actions
// pay equally within the residual; the caller still checks its regret (an unsupported action
// may pay more). Returns false when Newton does not converge or leaves the simplex.
bool support_newton(const NormalFormGame<double>& game, const std::vector<int>& offsets,
                    const std::vector<char>& support, std::vector<double>& s, double payoff_range,
                    const NewtonOptions& options = {});

}  // namespace nashgrid::nplayer
