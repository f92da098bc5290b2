#include "nashgrid/scenario/describe.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace nashgrid {

namespace {

std::string cell_text(const Scenario& s, int c) {
  const Cell& cell = s.topology.cell(c);
  if (cell.blocked) return "#";
  std::string starts, goals;
  for (int i = 0; i < s.num_robots(); ++i) {
    if (s.robots[i].start == c) starts += std::to_string(i + 1);
    if (s.is_goal_of(i, c)) goals += std::to_string(i + 1);
  }
  std::string out = cell.label;
  if (!starts.empty() || !goals.empty()) {
    out += "(";
    if (!starts.empty()) out += "S" + starts;
    if (!starts.empty() && !goals.empty()) out += " ";
    if (!goals.empty()) out += "G" + goals;
    out += ")";
  }
  return out;
}

// Lays out cells of one plane given (column, row) per cell.
std::vector<std::string> plane(const Scenario& s, const std::vector<int>& cells, int col_of(const Cell&),
                               int row_of(const Cell&), std::size_t width) {
  int c0 = 1 << 30, c1 = -(1 << 30), r0 = 1 << 30, r1 = -(1 << 30);
  std::map<std::pair<int, int>, int> at;  // (row, column) -> cell
  for (int c : cells) {
    const Cell& cell = s.topology.cell(c);
    c0 = std::min(c0, col_of(cell));
    c1 = std::max(c1, col_of(cell));
    r0 = std::min(r0, row_of(cell));
    r1 = std::max(r1, row_of(cell));
    at[{row_of(cell), col_of(cell)}] = c;
  }
  std::vector<std::string> lines;
  for (int r = r0; r <= r1; ++r) {
    std::string line;
    for (int col = c0; col <= c1; ++col) {
      auto it = at.find({r, col});
      std::string tok = it == at.end() ? "" : cell_text(s, it->second);
      tok.resize(width, ' ');
      line += tok + " ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// Square maps too wide to draw with their labels: one character a position.
constexpr std::size_t kMaxDrawingWidth = 160;

bool compact_drawing(const Scenario& s) {
  if (s.topology.kind() != TopologyKind::kSquare) return false;
  std::size_t width = 1;
  int c0 = 1 << 30, c1 = -(1 << 30);
  for (int c = 0; c < s.topology.num_cells(); ++c) {
    width = std::max(width, cell_text(s, c).size());
    c0 = std::min(c0, s.topology.cell(c).coord[0]);
    c1 = std::max(c1, s.topology.cell(c).coord[0]);
  }
  return static_cast<std::size_t>(c1 - c0 + 1) * (width + 1) > kMaxDrawingWidth;
}

std::string compact_map(const Scenario& s) {
  const Topology& t = s.topology;
  int c0 = 1 << 30, c1 = -(1 << 30), r0 = 1 << 30, r1 = -(1 << 30);
  for (const auto& cell : t.cells()) {
    c0 = std::min(c0, cell.coord[0]);
    c1 = std::max(c1, cell.coord[0]);
    r0 = std::min(r0, cell.coord[1]);
    r1 = std::max(r1, cell.coord[1]);
  }
  const auto w = static_cast<std::size_t>(c1 - c0 + 1);
  std::vector<std::string> rows(static_cast<std::size_t>(r1 - r0 + 1), std::string(w, '@'));
  auto put = [&](int c, char ch) {
    char& at = rows[t.cell(c).coord[1] - r0][t.cell(c).coord[0] - c0];
    at = (at == '.' || at == '#' || at == '@') ? ch : '+';
  };
  for (int c = 0; c < t.num_cells(); ++c) put(c, t.cell(c).blocked ? '#' : '.');
  for (int i = 0; i < s.num_robots(); ++i) {
    put(s.robots[i].start, static_cast<char>('a' + i));
    for (int g : s.robots[i].goals) put(g, static_cast<char>('A' + i));
  }
  std::string out;
  for (const auto& r : rows) out += "  " + r + "\n";
  return out;
}

std::string rational_text(const Rational& q) {
  std::string t = to_string(q);
  if (q.get_den() != 1) {
    std::ostringstream d;
    d << q.get_d();
    t += " (" + d.str() + ")";
  }
  return t;
}

}  // namespace

std::string map_legend(const Scenario& s) {
  if (compact_drawing(s))
    return "one character a cell: . free, # obstacle, @ no cell, a = robot 1's start, A = its goal, + "
           "several";
  return "S1 = robot 1's start, G1 = its goal, # = obstacle";
}

std::string draw_map(const Scenario& s) {
  if (compact_drawing(s)) return compact_map(s);
  const Topology& t = s.topology;
  std::size_t width = 1;
  for (int c = 0; c < t.num_cells(); ++c) width = std::max(width, cell_text(s, c).size());
  std::vector<int> all;
  for (int c = 0; c < t.num_cells(); ++c) all.push_back(c);
  std::string out;
  auto col = [](const Cell& c) { return c.coord[0]; };
  auto row = [](const Cell& c) { return c.coord[1]; };
  switch (t.kind()) {
    case TopologyKind::kSquare:
    case TopologyKind::kHex:
      for (const auto& l : plane(s, all, col, row, width)) out += "  " + l + "\n";
      break;
    case TopologyKind::kVoxel: {
      int zmax = 0;
      for (const auto& c : t.cells()) zmax = std::max(zmax, c.coord[2]);
      auto back = [](const Cell& c) { return -c.coord[1]; };  // Forth at the top
      for (int z = zmax; z >= 0; --z) {
        std::vector<int> floor;
        for (int c = 0; c < t.num_cells(); ++c)
          if (t.cell(c).coord[2] == z) floor.push_back(c);
        if (floor.empty()) continue;
        out += "  floor " + std::to_string(z + 1) +
               (z == zmax ? " (top)"
                : z == 0  ? " (bottom)"
                          : "") +
               ":\n";
        for (const auto& l : plane(s, floor, col, back, width)) out += "    " + l + "\n";
      }
      break;
    }
    case TopologyKind::kGraph:
      for (int c = 0; c < t.num_cells(); ++c) {
        out += "  " + cell_text(s, c) + ":";
        for (int m = 0; m < t.num_moves(); ++m)
          if (int to = t.neighbour(c, m); to != Topology::kNone)
            out += " " + t.move_names()[m] + "->" + t.cell(to).label;
        out += "\n";
      }
      break;
  }
  return out;
}

std::string describe_rules(const Scenario& s) {
  const Topology& t = s.topology;
  std::string out;
  auto label = [&](int c) { return t.cell(c).label; };
  out += "Robots:\n";
  for (const auto& r : s.robots) {
    out += "  " + r.name + ": starts in " + label(r.start) + ", goal" + (r.goals.size() > 1 ? "s " : " ");
    for (std::size_t g = 0; g < r.goals.size(); ++g) out += (g ? ", " : "") + label(r.goals[g]);
    out += "; rewards: goal " + to_string(r.rewards.goal) + ", another robot's goal " +
           to_string(r.rewards.other_goal) + ", collision " + to_string(r.rewards.collision) +
           ", each step " + to_string(r.rewards.step) + "\n";
  }
  out += "Moves (in this order): ";
  auto names = s.action_names();
  for (std::size_t a = 0; a < names.size(); ++a) out += (a ? ", " : "") + names[a];
  out += "\nRules:\n";
  out += s.rules.blocked_moves == BlockedMoveRule::kUnavailable
             ? "  - A move that would leave the map or enter an obstacle is not available.\n"
             : "  - A move that would leave the map or enter an obstacle is allowed and leaves the robot in "
               "place.\n";
  out += s.rules.stay_action ? "  - Every robot may also Stay.\n" : "  - There is no Stay action.\n";
  out +=
      "  - Robots move simultaneously. A robot moving into a cell another robot also enters, or one whose "
      "robot"
      " stays or was bounced back, bounces back to its cell and gets the collision reward (the robot that"
      " stayed does not)";
  out += s.rules.collide_in_goals ? "; this holds in goal cells too.\n"
                                  : "; goal cells are the exception: they hold any number of robots.\n";
  out += s.rules.swap == SwapRule::kPass ? "  - Two robots exchanging cells pass through each other.\n"
                                         : "  - Two robots exchanging cells collide and bounce back.\n";
  out +=
      s.rules.end == EndRule::kFirstGoal
          ? "  - The game ends as soon as a robot reaches one of its goals.\n"
          : "  - The game ends when every robot is on one of its goals; a robot on its goal waits there.\n";
  out += "Discount: " + rational_text(s.discount) +
         (s.discount_is_default ? " (the default: the file gives no 'discount')" : "") + "\n";
  if (!s.parameters.empty()) {
    out += "Parameters:";
    for (const auto& p : s.parameters)
      out += " " + p.name + " = " + rational_text(p.value) +
             (p.overridden ? " (set; file: " + p.expression + ")" : "") + ";";
    out.pop_back();
    out += "\n";
  }
  for (const auto& b : s.barriers)
    out += "Barrier: move " + t.move_names()[b.move] + " from " + label(b.cell) +
           " fails (the robot stays) w.p. " + rational_text(b.fail) +
           (b.robot >= 0 ? " for " + s.robots[b.robot].name : "") + "\n";
  for (const auto& o : s.overrides) {
    out += "Override: in (";
    for (std::size_t i = 0; i < o.positions.size(); ++i) out += (i ? "," : "") + label(o.positions[i]);
    out += ") with (";
    for (std::size_t i = 0; i < o.actions.size(); ++i) out += (i ? ", " : "") + names[o.actions[i]];
    out += "):";
    for (const auto& oc : o.outcomes) {
      out += " " + to_string(oc.prob) + " -> (";
      for (std::size_t i = 0; i < oc.next.size(); ++i) out += (i ? "," : "") + label(oc.next[i]);
      out += ")";
      if (!oc.rewards.empty()) {
        out += " paying (";
        for (std::size_t i = 0; i < oc.rewards.size(); ++i) out += (i ? ", " : "") + to_string(oc.rewards[i]);
        out += ")";
      }
      out += ";";
    }
    out.pop_back();
    out += "\n";
  }
  return out;
}

}  // namespace nashgrid
