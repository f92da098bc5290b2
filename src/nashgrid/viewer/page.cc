#include "nashgrid/viewer/page.h"

#include "nashgrid/viewer/map_drawing.h"

namespace nashgrid {
namespace detail {
extern const char kViewerScript[];
}

namespace {

const char* kViewerCss = R"css(
.ng-viewer { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; margin: 1em 0;
  font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; font-size: 14px; color: #1b1b1b; }
.ng-left { flex: 1 1 420px; min-width: 300px; max-width: 640px; }
.ng-right { flex: 1 1 380px; min-width: 300px; }
.ng-map svg { width: 100%; height: auto; max-height: 78vh; border: 1px solid #d9dee5; background: #fff; }
.ng-robot { cursor: grab; }
.ng-controls { display: flex; flex-wrap: wrap; gap: 0.3em; align-items: center; margin: 0.4em 0; }
.ng-controls button { min-width: 2.2em; padding: 0.15em 0.4em; }
.ng-controls input[type=range] { flex: 1 1 160px; }
.ng-stepinfo { min-height: 2.6em; font-size: 0.92em; }
.ng-outcomes { margin: 0.2em 0 0 1.2em; padding: 0; }
.ng-outcomes li.ng-drawn { font-weight: bold; }
.ng-inspect table { border-collapse: collapse; margin: 0.4em 0 0.8em 0; font-variant-numeric: tabular-nums; }
.ng-inspect caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.2em; }
.ng-inspect th, .ng-inspect td { border: 1px solid #b9c3cf; padding: 0.15em 0.45em; text-align: center; font-size: 0.9em; }
.ng-inspect th { background: #eef2f7; }
.ng-inspect td.ng-pure { background: #d8f0d8; }
.ng-inspect td.ng-chosen { background: #8fd18f; font-weight: bold; }
.ng-inspect td.ng-played { outline: 2px solid #d55e00; outline-offset: -2px; }
.ng-inspect li.ng-chosen { font-weight: bold; }
.ng-note { color: #555; font-size: 0.88em; }
.ng-message { color: #a33; font-size: 0.9em; min-height: 1.2em; }
)css";

}  // namespace

std::string viewer_style() { return std::string("<style>") + kViewerCss + "</style>\n"; }

std::string viewer_script() { return std::string("<script>\n") + detail::kViewerScript + "\n</script>\n"; }

std::string viewer_fragment(const Scenario& sc, const StochasticGame& game,
                            const nlohmann::ordered_json& data) {
  MapLayout L = map_layout(sc);
  Scene map = map_scene(sc, L);
  Scene robots = robots_scene(sc, L, game.positions(game.start_state()));
  std::string extra = "<g class=\"ng-arrows\"></g>\n<g class=\"ng-static\">\n" + svg_shapes(robots.shapes) +
                      "</g>\n<g class=\"ng-robots\"></g>\n";
  // JSON inside <script>: "</" would end the element early.
  std::string json = data.dump();
  std::string safe;
  safe.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += json[i];
    }
  }
  std::string out = "<div class=\"ng-viewer\" data-scenario=\"" + xml_escape(sc.name) + "\">\n";
  // Small maps grow to at most twice their drawn size (text stays readable, not huge).
  out += "<div class=\"ng-left\">\n<div class=\"ng-map\" style=\"max-width:" +
         std::to_string(static_cast<int>(2 * map.width)) + "px\">\n" + svg_document(map, extra) + "</div>\n";
  out +=
      "<div class=\"ng-controls\">"
      "<select class=\"ng-source\" aria-label=\"what to play\"></select>"
      "<button class=\"ng-first\" title=\"first step\">|&#x25C0;</button>"
      "<button class=\"ng-prev\" title=\"step back\">&#x25C0;</button>"
      "<button class=\"ng-play\" title=\"play / pause\">play</button>"
      "<button class=\"ng-next\" title=\"step forward\">&#x25B6;</button>"
      "<button class=\"ng-last\" title=\"last step\">&#x25B6;|</button>"
      "<input class=\"ng-slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"step\">"
      "<select class=\"ng-speed\" aria-label=\"speed\"><option value=\"0.5\">0.5&#xD7;</option>"
      "<option value=\"1\" selected>1&#xD7;</option><option value=\"2\">2&#xD7;</option>"
      "<option value=\"4\">4&#xD7;</option><option value=\"16\">16&#xD7;</option></select>"
      "<span class=\"ng-counter\"></span></div>\n";
  out += "<div class=\"ng-message\"></div><div class=\"ng-stepinfo\"></div>\n";
  out += "<p class=\"ng-note ng-embedded\">" + xml_escape(data["embedded"]["note"].get<std::string>()) +
         " Drag a robot to another cell to see the equilibrium play from there.</p>\n";
  out +=
      "</div>\n<div class=\"ng-right ng-inspect\"><noscript>The player and the Q tables need JavaScript; "
      "the map shows the start.</noscript></div>\n";
  out += "<script type=\"application/json\" class=\"ng-data\">" + safe + "</script>\n</div>\n";
  return out;
}

std::string view_page(const Scenario& sc, const StochasticGame& game, const nlohmann::ordered_json& data) {
  std::string title = "nashgrid view: " + sc.name;
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + xml_escape(title) +
      "</title>\n" + viewer_style() +
      "<style>body { margin: 1em 1.5em; font-family: \"DejaVu Sans\", Helvetica, Arial, sans-serif; }"
      " h1 { font-size: 1.4em; margin: 0 0 0.2em 0; }</style>\n</head>\n<body>\n<h1>" +
      xml_escape(sc.name) + "</h1>\n";
  if (!sc.description.empty()) out += "<p class=\"ng-note\">" + xml_escape(sc.description) + "</p>\n";
  out += viewer_fragment(sc, game, data) + viewer_script() + "</body>\n</html>\n";
  return out;
}

}  // namespace nashgrid
