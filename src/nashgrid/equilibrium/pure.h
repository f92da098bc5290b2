// Pure-strategy Nash equilibria of an n-player normal-form game: the profiles at which no
// player gains by a unilateral deviation, by direct check of every profile.
#pragma once

#include <vector>

#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

// Every pure equilibrium as a profile of degenerate mixed strategies, in increasing order of
// the profile index (player 0's action most significant). Exact for Rational; doubles are
// compared exactly too (a deviation must pay strictly more to break an equilibrium).
template <class T>
std::vector<Equilibrium<T>> pure_equilibria(const NormalFormGame<T>& game);

// The pure profile of that index as degenerate mixed strategies, with its payoffs.
template <class T>
Equilibrium<T> pure_profile_as_equilibrium(const NormalFormGame<T>& game, std::size_t profile);

// The profile indices of the same, without building strategies, by the direct check of every
// deviation from every profile: the definition, for tests. Its work is the number of profiles
// times the sum of the action counts (quadratic on m x 2 games); pure_equilibria and
// PureEquilibriumMarks (nplayer_pure.h) take one pass per player.
template <class T>
std::vector<std::size_t> pure_equilibrium_profiles(const NormalFormGame<T>& game);

}  // namespace nashgrid
