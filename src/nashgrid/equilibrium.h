// The standalone equilibrium library in one include: normal-form games (n players) and
// bimatrix games, Gambit .nfg input and output, Lemke-Howson, every extreme equilibrium
// (vertex enumeration, reverse search), support and pure enumeration, the LP solution concepts
// (minimax, correlated and coarse correlated equilibria), verification by regret and the
// selection rules. Link nashgrid::equilibrium; it knows nothing of grids. docs/equilibrium.md
// is its page, with a complete example (examples/solve_four_ways.cc).
#pragma once

#include "nashgrid/core/error.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/normal_form.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/nplayer_support.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/selection.h"
#include "nashgrid/equilibrium/solve_methods.h"
#include "nashgrid/equilibrium/support_enumeration.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"
