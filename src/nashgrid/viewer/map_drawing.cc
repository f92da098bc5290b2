#include "nashgrid/viewer/map_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "nashgrid/game/compile.h"

namespace nashgrid {
namespace {

constexpr double kPad = 12;
constexpr double kLegendRow = 22;
constexpr int kManyCells = 400;

std::vector<Point> rectangle(Point c, double half) {
  return {{c[0] - half, c[1] - half},
          {c[0] + half, c[1] - half},
          {c[0] + half, c[1] + half},
          {c[0] - half, c[1] + half}};
}

std::vector<Point> regular(Point c, double r, int corners, double start_degrees) {
  std::vector<Point> out;
  for (int k = 0; k < corners; ++k) {
    double a = (start_degrees + 360.0 * k / corners) * M_PI / 180;
    out.push_back({c[0] + r * std::cos(a), c[1] + r * std::sin(a)});
  }
  return out;
}

struct Bounds {
  int lo[3] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max(),
               std::numeric_limits<int>::max()};
  int hi[3] = {std::numeric_limits<int>::min(), std::numeric_limits<int>::min(),
               std::numeric_limits<int>::min()};
  explicit Bounds(const Topology& t) {
    for (const auto& c : t.cells())
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c.coord[k]), hi[k] = std::max(hi[k], c.coord[k]);
    if (t.num_cells() == 0)
      for (int k = 0; k < 3; ++k) lo[k] = hi[k] = 0;
  }
};

}  // namespace

std::string robot_colour(int robot) {
  static const char* palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                  "#E69F00", "#56B4E9", "#8C6D1F", "#000000"};
  return palette[robot % 8];
}

MapLayout map_layout(const Scenario& scenario) {
  const Topology& t = scenario.topology;
  MapLayout L;
  Bounds b(t);
  const int cells = t.num_cells();
  L.centre.resize(cells);
  L.outline.resize(cells);
  double top = kPad;
  switch (t.kind()) {
    case TopologyKind::kSquare: {
      L.unit = 56;
      for (int c = 0; c < cells; ++c) {
        const auto& k = t.cell(c).coord;
        L.centre[c] = {kPad + (k[0] - b.lo[0] + 0.5) * L.unit, kPad + (k[1] - b.lo[1] + 0.5) * L.unit};
        L.outline[c] = rectangle(L.centre[c], L.unit / 2);
      }
      L.width = 2 * kPad + (b.hi[0] - b.lo[0] + 1) * L.unit;
      L.height = 2 * kPad + (b.hi[1] - b.lo[1] + 1) * L.unit;
      break;
    }
    case TopologyKind::kHex: {
      const double r = 34, h = std::sqrt(3.0) / 2 * r;  // centre to corner, half the height
      L.unit = 2 * h;
      for (int c = 0; c < cells; ++c) {
        const auto& k = t.cell(c).coord;
        L.centre[c] = {kPad + r + (k[0] - b.lo[0]) * 1.5 * r, kPad + h + (k[1] - b.lo[1]) * h};
        L.outline[c] = regular(L.centre[c], r - 1, 6, 0);
      }
      L.width = 2 * kPad + 2 * r + (b.hi[0] - b.lo[0]) * 1.5 * r;
      L.height = 2 * kPad + 2 * h + (b.hi[1] - b.lo[1]) * h;
      break;
    }
    case TopologyKind::kVoxel: {
      L.unit = 56;
      const int nx = b.hi[0] - b.lo[0] + 1, ny = b.hi[1] - b.lo[1] + 1;
      const double panel = nx * L.unit, gap = L.unit * 0.8;
      top = kPad + 20;
      for (int c = 0; c < cells; ++c) {
        const auto& k = t.cell(c).coord;
        const double left = kPad + (k[2] - b.lo[2]) * (panel + gap);
        L.centre[c] = {left + (k[0] - b.lo[0] + 0.5) * L.unit, top + (b.hi[1] - k[1] + 0.5) * L.unit};
        L.outline[c] = rectangle(L.centre[c], L.unit / 2);
      }
      for (int z = b.lo[2]; z <= b.hi[2]; ++z) {
        const double left = kPad + (z - b.lo[2]) * (panel + gap);
        std::string name = "floor z = " + std::to_string(z);
        if (b.hi[2] > b.lo[2]) name += z == b.lo[2] ? " (lowest)" : (z == b.hi[2] ? " (top)" : "");
        L.captions.push_back({{left + panel / 2, kPad + 8}, name});
      }
      const int floors = b.hi[2] - b.lo[2] + 1;
      L.width = 2 * kPad + floors * panel + (floors - 1) * gap;
      L.height = top + kPad + ny * L.unit;
      break;
    }
    case TopologyKind::kGraph: {
      L.unit = 56;
      const double step = L.unit * 1.6;
      // Cells left at the default coordinates (index, 0, 0) go round a circle instead of along
      // a line, so that links do not overlap.
      const bool on_a_line = b.lo[1] == b.hi[1] && cells > 2;
      const double radius = std::max(step, step * cells / (2 * M_PI));
      for (int c = 0; c < cells; ++c) {
        const auto& k = t.cell(c).coord;
        const double a = 2 * M_PI * c / cells - M_PI / 2;
        L.centre[c] = on_a_line ? Point{kPad + L.unit / 2 + radius * (1 + std::cos(a)),
                                        kPad + L.unit / 2 + radius * (1 + std::sin(a))}
                                : Point{kPad + L.unit / 2 + (k[0] - b.lo[0]) * step,
                                        kPad + L.unit / 2 + (k[1] - b.lo[1]) * step};
        L.outline[c] = regular(L.centre[c], L.unit / 2, 12, 15);
        for (int m = 0; m < t.num_moves(); ++m) {
          int to = t.neighbour(c, m);
          if (to != Topology::kNone && to != c) L.links.push_back({std::min(c, to), std::max(c, to)});
        }
      }
      std::sort(L.links.begin(), L.links.end());
      L.links.erase(std::unique(L.links.begin(), L.links.end()), L.links.end());
      L.width = 2 * kPad + L.unit + (on_a_line ? 2 * radius : (b.hi[0] - b.lo[0]) * step);
      L.height = 2 * kPad + L.unit + (on_a_line ? 2 * radius : (b.hi[1] - b.lo[1]) * step);
      break;
    }
  }
  L.legend_top = L.height;
  L.width = std::max(L.width, 260.0);
  L.height += kLegendRow * (scenario.num_robots() + 1) + kPad / 2;
  return L;
}

Scene map_scene(const Scenario& sc, const MapLayout& L) {
  Scene s;
  s.width = L.width;
  s.height = L.height;
  const Topology& t = sc.topology;
  for (const auto& [a, b] : L.links) s.line(L.centre[a], L.centre[b], "#9aa7b5", 2);
  // Big maps: the cells in two shapes (free, obstacles) and no labels, so the page stays light.
  const bool big = t.num_cells() > kManyCells;
  if (big) {
    std::vector<std::vector<Point>> free, blocked;
    for (int c = 0; c < t.num_cells(); ++c) (t.cell(c).blocked ? blocked : free).push_back(L.outline[c]);
    s.polygons(free, "#f4f6f9", "#9aa7b5", 1.2, "ng-cell");
    s.polygons(blocked, "#4a4f57", "#9aa7b5", 1.2, "ng-obstacle");
  } else {
    for (int c = 0; c < t.num_cells(); ++c) {
      const bool blocked = t.cell(c).blocked;
      s.polygon(L.outline[c], blocked ? "#4a4f57" : "#f4f6f9", "#9aa7b5", 1.2,
                blocked ? "ng-obstacle" : "ng-cell");
    }
  }
  for (const auto& [at, text] : L.captions) s.text(at, text, 13, "#333333", true);
  // Goals: one ring per robot and goal cell, nested when robots share a goal.
  std::map<int, int> rings;
  for (int r = 0; r < sc.num_robots(); ++r)
    for (int g : sc.robots[r].goals) {
      int k = rings[g]++;
      s.circle(L.centre[g], L.unit * (0.42 - 0.05 * k), "none", robot_colour(r), 3, "ng-goal");
    }
  for (int c = 0; c < t.num_cells() && !big; ++c)
    if (!t.cell(c).blocked)
      s.text({L.centre[c][0], L.centre[c][1] - L.unit * 0.3}, t.cell(c).label, std::max(9.0, L.unit * 0.2),
             "#5b6470", false, "ng-label");
  double y = L.legend_top + kLegendRow / 2 + 4;
  for (int r = 0; r < sc.num_robots(); ++r, y += kLegendRow) {
    s.circle({kPad + 8, y}, 8, robot_colour(r), "#ffffff", 1);
    s.text({kPad + 8, y}, std::to_string(r + 1), 10, "#ffffff", true);
    std::string goals;
    for (int g : sc.robots[r].goals) goals += (goals.empty() ? "" : ", ") + t.cell(g).label;
    s.left_text({kPad + 22, y}, sc.robots[r].name + "  (goal " + goals + ")", 12, "#1b1b1b");
  }
  s.circle({kPad + 8, y}, 7, "none", "#555555", 3);
  s.left_text({kPad + 22, y}, "ring = a goal", 12, "#1b1b1b");
  return s;
}

Point robot_point(const MapLayout& L, std::span<const int> cells, int robot) {
  int same = 0, index = 0;
  for (int r = 0; r < static_cast<int>(cells.size()); ++r)
    if (cells[r] == cells[robot]) {
      if (r < robot) ++index;
      ++same;
    }
  Point p = L.centre[cells[robot]];
  if (same > 1) {
    double a = 2 * M_PI * index / same - M_PI / 2;
    p[0] += std::cos(a) * L.unit * 0.2;
    p[1] += std::sin(a) * L.unit * 0.2;
  }
  return p;
}

Scene robots_scene(const Scenario& sc, const MapLayout& L, std::span<const int> cells) {
  Scene s;
  for (int r = 0; r < sc.num_robots(); ++r) {
    Point p = robot_point(L, cells, r);
    s.circle(p, L.unit * 0.3 * (cells.size() > 1 ? 0.85 : 1), robot_colour(r), "#ffffff", 2);
    s.text(p, std::to_string(r + 1), L.unit * 0.26, "#ffffff", true);
  }
  return s;
}

StepMarks step_marks(const Scenario& sc, const StochasticGame& game, StateId s, int joint, int outcome) {
  const int n = game.num_players();
  StepMarks m;
  auto from_span = game.positions(s);
  std::vector<int> from(from_span.begin(), from_span.end());
  auto local = game.local_actions(s, joint);
  auto ts = game.transitions(s, joint);
  m.outcomes = static_cast<int>(ts.size());
  auto next = game.positions(ts[outcome].next);
  m.next.assign(next.begin(), next.end());
  m.bounced.assign(n, false);
  m.failed.assign(n, false);
  for (int p = 0; p < n; ++p) {
    m.actions.push_back(game.legal_actions(s, p)[local[p]]);
    const bool finished = sc.rules.end == EndRule::kAllGoals && sc.is_goal_of(p, from[p]);
    int t = finished ? from[p] : sc.action_target(from[p], m.actions[p]);
    m.target.push_back(t == Topology::kNone ? from[p] : t);
  }
  for (const auto& o : sc.overrides)
    if (o.positions == from && o.actions == m.actions) m.contest = true;
  if (m.contest) return m;
  // Which robots' moves failed at a barrier: the first set of them under which the rules
  // give the cells the step ended in; then who bounced under that set.
  std::vector<int> may_fail;
  for (int p = 0; p < n; ++p)
    if (m.target[p] != from[p])
      for (const auto& b : sc.barriers)
        if (b.cell == from[p] && b.move == m.actions[p] && (b.robot < 0 || b.robot == p))
          may_fail.push_back(p);
  for (std::uint32_t set = 0; set < (1u << may_fail.size()); ++set) {
    std::vector<int> target = m.target;
    for (std::size_t k = 0; k < may_fail.size(); ++k)
      if (set >> k & 1) target[may_fail[k]] = from[may_fail[k]];
    MoveResolution res = resolve_moves(sc, from, target);
    if (res.next != m.next) continue;
    for (std::size_t k = 0; k < may_fail.size(); ++k)
      if (set >> k & 1) m.failed[may_fail[k]] = true;
    m.bounced = res.collided;
    break;
  }
  return m;
}

Scene step_scene(const MapLayout& L, const StochasticGame& game, StateId s, const StepMarks& m) {
  Scene out;
  auto from = game.positions(s);
  for (int p = 0; p < game.num_players(); ++p) {
    Point a = robot_point(L, from, p);
    if (m.target[p] != from[p]) {
      Point from_point = a, b = L.centre[m.target[p]];
      // Robots swapping cells would draw one line twice: each arrow moves aside a little.
      const double dx = b[0] - a[0], dy = b[1] - a[1], len = std::hypot(dx, dy), side = 4.0 * (2 * p - 1);
      if (len > 0 && game.num_players() == 2) {
        from_point = {a[0] - dy / len * side, a[1] + dx / len * side};
        b = {b[0] - dy / len * side, b[1] + dx / len * side};
      }
      const bool missed = m.next[p] != m.target[p];
      out.arrow(from_point, b, robot_colour(p), 3, missed, "ng-arrow");
    }
    if (m.bounced[p]) out.circle(a, L.unit * 0.36, "none", "#d62728", 3, "ng-bounce");
  }
  if (m.contest) {
    std::map<int, int> aimed;
    for (int t : m.target) ++aimed[t];
    for (const auto& [cell, count] : aimed)
      if (count > 1 || aimed.size() == 1) {
        Point c = L.centre[cell];
        double r = L.unit * 0.16;
        out.polygon({{c[0], c[1] - r}, {c[0] + r, c[1]}, {c[0], c[1] + r}, {c[0] - r, c[1]}}, "#ff9f1c",
                    "#8a4b00", 1, "ng-contest");
      }
  }
  return out;
}

}  // namespace nashgrid
