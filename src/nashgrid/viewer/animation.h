// Exports of one path or episode for papers and slides: an animated SVG (SMIL, no script:
// it plays in a browser or an <img>) and a strip of its frames side by side (drawn to PNG by
// gnuplot, report/plot.h).
#pragma once

#include <string>

#include "nashgrid/experiment/episode_log.h"
#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/scenario/scenario.h"
#include "nashgrid/viewer/scene.h"

namespace nashgrid {

// Each step is held for most of `seconds_per_step` with its joint action drawn as arrows,
// then the robots glide to the next cells; the animation repeats.
std::string animated_svg(const Scenario& scenario, const StochasticGame& game, const RecordedEpisode& play,
                         double seconds_per_step = 0.8);
// At most `max_frames` frames (all of them when they fit, else evenly spread with the first
// and the last), each captioned with its step and state.
Scene frame_strip(const Scenario& scenario, const StochasticGame& game, const RecordedEpisode& play,
                  int max_frames);

}  // namespace nashgrid
