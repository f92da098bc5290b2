#include "nashgrid/viewer/animation.h"

#include <fmt/format.h>

#include "nashgrid/viewer/map_drawing.h"

namespace nashgrid {
namespace {

constexpr double kCaption = 26;

// The states of a play, first to last (one more than its steps).
std::vector<StateId> states_of(const StochasticGame& g, const RecordedEpisode& play) {
  std::vector<StateId> out{play.start};
  for (const auto& st : play.steps) out.push_back(g.transitions(st.state, st.joint)[st.outcome].next);
  return out;
}

std::string times(const std::vector<double>& t) {
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i) out += (i ? ";" : "") + fmt::format("{:.4f}", t[i]);
  return out;
}

// An element shown only during [from, to) of a repeating timeline of `total` seconds.
std::string shown_during(double from, double to, double total) {
  std::vector<double> key;
  std::string values;
  if (from <= 0) {
    key = {0, to / total};
    values = "1;0";
  } else {
    key = {0, from / total, to / total};
    values = "0;1;0";
  }
  if (to >= total) key.pop_back(), values.resize(values.size() - 2);
  return fmt::format(
      "<animate attributeName=\"opacity\" calcMode=\"discrete\" values=\"{}\" keyTimes=\"{}\" "
      "dur=\"{:.3f}s\" "
      "repeatCount=\"indefinite\"/>",
      values, times(key), total);
}

std::string caption(const StochasticGame& g, const RecordedEpisode& play, std::size_t k, StateId s) {
  std::string text = fmt::format("step {} / {}: {}", k, play.steps.size(), g.state_label(s));
  if (g.is_terminal(s)) text += " (over)";
  return text;
}

}  // namespace

std::string animated_svg(const Scenario& sc, const StochasticGame& g, const RecordedEpisode& play,
                         double seconds_per_step) {
  MapLayout L = map_layout(sc);
  Scene base = map_scene(sc, L);
  Scene scene;
  scene.width = base.width;
  scene.height = base.height + kCaption;
  scene.add(base, 0, kCaption);
  const std::vector<StateId> states = states_of(g, play);
  const std::size_t frames = states.size();
  const double step = seconds_per_step, total = step * static_cast<double>(frames), hold = 0.6;
  std::string extra;
  for (std::size_t k = 0; k < frames; ++k) {
    Scene layer;
    layer.text({scene.width / 2, kCaption / 2 + 2}, caption(g, play, k, states[k]), 13, "#1b1b1b", true);
    if (k < play.steps.size()) {
      const auto& st = play.steps[k];
      layer.add(step_scene(L, g, st.state, step_marks(sc, g, st.state, st.joint, st.outcome)), 0, kCaption);
    }
    extra += "<g opacity=\"" + std::string(k == 0 ? "1" : "0") + "\">" +
             shown_during(step * static_cast<double>(k),
                          step * (static_cast<double>(k) + (k + 1 < frames ? hold : 1)), total) +
             "\n" + svg_shapes(layer.shapes) + "</g>\n";
  }
  for (int r = 0; r < sc.num_robots(); ++r) {
    std::vector<double> key;
    std::string values;
    for (std::size_t k = 0; k < frames; ++k) {
      Point p = robot_point(L, g.positions(states[k]), r);
      std::string v = fmt::format("{:.1f},{:.1f}", p[0], p[1] + kCaption);
      key.push_back(step * static_cast<double>(k) / total);
      values += (k ? ";" : "") + v;
      key.push_back(std::min(1.0, (step * (static_cast<double>(k) + hold)) / total));
      values += ";" + v;
    }
    key.back() = 1;
    if (key.size() >= 2 && key[key.size() - 2] >= 1) key[key.size() - 2] = 1 - 1e-4;
    Point p0 = robot_point(L, g.positions(states[0]), r);
    Scene robot;
    robot.circle({0, 0}, L.unit * 0.3 * (sc.num_robots() > 1 ? 0.85 : 1), robot_colour(r), "#ffffff", 2);
    robot.text({0, 0}, std::to_string(r + 1), L.unit * 0.26, "#ffffff", true);
    extra += fmt::format("<g transform=\"translate({:.1f},{:.1f})\"><title>{}</title>", p0[0],
                         p0[1] + kCaption, xml_escape(sc.robots[r].name));
    extra += fmt::format(
        "<animateTransform attributeName=\"transform\" type=\"translate\" values=\"{}\" keyTimes=\"{}\" "
        "dur=\"{:.3f}s\" repeatCount=\"indefinite\"/>\n",
        values, times(key), total);
    extra += svg_shapes(robot.shapes) + "</g>\n";
  }
  return svg_document(scene, extra);
}

Scene frame_strip(const Scenario& sc, const StochasticGame& g, const RecordedEpisode& play, int max_frames) {
  MapLayout L = map_layout(sc);
  Scene base = map_scene(sc, L);
  const std::vector<StateId> states = states_of(g, play);
  std::vector<std::size_t> chosen;
  const std::size_t count = states.size(), want = static_cast<std::size_t>(std::max(1, max_frames));
  if (count <= want) {
    for (std::size_t k = 0; k < count; ++k) chosen.push_back(k);
  } else {
    for (std::size_t i = 0; i < want; ++i)
      chosen.push_back(want == 1 ? 0
                                 : static_cast<std::size_t>(
                                       std::llround(static_cast<double>(i) * (count - 1) / (want - 1))));
  }
  const double gap = 16;
  Scene strip;
  strip.width = static_cast<double>(chosen.size()) * (base.width + gap) - gap;
  strip.height = base.height + kCaption;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const std::size_t k = chosen[i];
    Scene frame;
    frame.add(base, 0, kCaption);
    if (k < play.steps.size()) {
      const auto& st = play.steps[k];
      frame.add(step_scene(L, g, st.state, step_marks(sc, g, st.state, st.joint, st.outcome)), 0, kCaption);
    }
    frame.add(robots_scene(sc, L, g.positions(states[k])), 0, kCaption);
    frame.text({base.width / 2, kCaption / 2 + 2}, caption(g, play, k, states[k]), 13, "#1b1b1b", true);
    strip.add(frame, static_cast<double>(i) * (base.width + gap), 0);
  }
  return strip;
}

}  // namespace nashgrid
