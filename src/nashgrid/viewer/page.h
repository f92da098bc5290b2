// The viewer page: the map drawn in inline SVG, the controls, the inspector beside it, the
// data of view_data.h as JSON and the small script of our own (viewer.js, embedded at build
// time) that plays paths and episodes. No network, no external script or font: the page
// works from file:// and, without scripts, still shows the map at the start.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/scenario/scenario.h"

namespace nashgrid {

// One viewer (a <div class="ng-viewer">), for a page of its own or inside another page (the
// reproduction report has one per built-in); `data` is view_data()'s.
std::string viewer_fragment(const Scenario& scenario, const StochasticGame& game,
                            const nlohmann::ordered_json& data);
// The viewer's CSS (<style>) and script (<script>): once per page, the script after the fragments.
std::string viewer_style();
std::string viewer_script();
// A whole page with one viewer.
std::string view_page(const Scenario& scenario, const StochasticGame& game,
                      const nlohmann::ordered_json& data);

}  // namespace nashgrid
