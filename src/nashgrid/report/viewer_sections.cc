// The reproduction report's section of viewers: each built-in's map with its equilibrium path
// from the start, played in the page (viewer/page.h), in place of paths written as text.
#include <fmt/format.h>

#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/report/reproduction_context.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/loader.h"
#include "nashgrid/viewer/page.h"
#include "nashgrid/viewer/view_data.h"

namespace nashgrid {

void write_viewer_section(ReproductionContext& ctx) {
  ctx.html.begin_section("viewers", "The equilibria on the map");
  ctx.html.paragraph(
      "Each built-in scenario with its equilibrium path from the start (selection rule first:0, "
      "certified exactly), played on the map: step through it, or drag a robot to another cell to see "
      "the equilibrium play from there. Beside the map: the state's exact Nash Q table, every stage "
      "equilibrium and the one played. nashgrid view NAME writes the same page for any scenario.");
  ctx.html.raw(viewer_style());
  for (const auto& name : builtin_scenario_names()) {
    Scenario sc = load_scenario(name);
    // Three and four robots have their own section; their stage games are n-player and slow.
    if (sc.num_robots() != 2) continue;
    StochasticGame g = compile(sc);
    NashValueIterationResult vi = nash_value_iteration(g, NashValueIterationOptions{});
    Certificate cert = certify(g, vi.policy);
    ViewInput in;
    in.scenario = &sc;
    in.game = &g;
    in.certificate = &cert;
    in.rule = "first:0";
    ctx.html.subheading(name + (sc.description.empty() ? "" : ": " + sc.description));
    ctx.html.raw(viewer_fragment(sc, g, view_data(in)));
  }
  ctx.html.raw(viewer_script());
}

}  // namespace nashgrid
