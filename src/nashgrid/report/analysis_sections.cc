// Sections 1-4 of the reproduction report: the exact analysis of both scenarios beside the
// paper's Tables 1-4, its lower-floor discussion and its Sec. V-B thresholds.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/analysis/sweep.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/report/paper_comparison.h"
#include "nashgrid/report/reproduction_context.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {

namespace {

using json = nlohmann::ordered_json;

struct Solved {
  std::string name;
  StochasticGame game;
  Certificate certificate;
  std::vector<PaperComparison> comparisons;
};

Solved solve(const std::string& name, std::ostream& log) {
  log << "reproduce: solving " << name << " exactly\n";
  StochasticGame g = compile(load_scenario(name));
  NashValueIterationResult vi = nash_value_iteration(g, NashValueIterationOptions{});
  if (!vi.converged) throw SolverError(name + ": Nash value iteration did not converge");
  Certificate c = certify(g, vi.policy);
  auto cmp = compare_with_paper(name, {}, g, c);
  return {name, std::move(g), std::move(c), std::move(cmp)};
}

std::string pair_text(const std::vector<Rational>& q, std::size_t joint, int n, bool exact) {
  std::string out;
  for (int p = 0; p < n; ++p) {
    const Rational& x = q[joint * n + p];
    out += (p ? ", " : "") + (exact ? to_string(x) : fmt::format("{:.4f}", nearest_double(x)));
  }
  return out;
}

// The published Q entries of `scenario` at `state`, keyed by the action pair.
std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> published_cells(
    const std::string& scenario, const std::string& state, std::string* caption) {
  std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> out;
  const auto& data = published_data();
  if (!data.contains(scenario)) return out;
  for (const auto& t : data[scenario].value("q", json::array())) {
    if (t.at("state") != state) continue;
    auto text = [](const json& v) { return v.is_null() ? std::string("(formula)") : v.get<std::string>(); };
    out[{t.at("actions").at(0), t.at("actions").at(1)}] = {text(t.at("published").at(0)),
                                                           text(t.at("published").at(1))};
    if (caption && caption->empty()) *caption = t.value("what", "");
  }
  return out;
}

std::vector<const PaperComparison*> comparisons_at(const Solved& s, const std::string& state) {
  std::vector<const PaperComparison*> out;
  for (const auto& c : s.comparisons)
    if (c.state == state) out.push_back(&c);
  return out;
}

// One row per finding: the reason said once, then the entries it explains, their exact values
// and the published ones listed in the same order.
void comparison_table(ReproductionContext& ctx, const std::vector<const PaperComparison*>& rows,
                      const std::string& id, const std::string& caption) {
  if (rows.empty()) return;
  HtmlTable t;
  t.id = id;
  t.caption = caption + " (each reason once, with the entries it explains)";
  t.header = {"verdict", "entries", "ours (exact)", "published"};
  for (const auto& f : group_by_reason(rows)) {
    std::vector<std::string> what, ours, published;
    for (const auto* c : f.entries) {
      what.push_back("(" + c->state + ") " + c->what);
      ours.push_back(c->ours);
      published.push_back(c->published);
    }
    const std::size_t k = f.entries.size();
    const bool says_so = f.reason.rfind("differs", 0) == 0 || f.reason.rfind("robot ", 0) == 0;
    const std::string lead = f.differs && !says_so ? (k == 1 ? "differs: " : "differ: ") : "";
    std::string verdict = (k == 1 ? std::string() : fmt::format("all {} entries: ", k)) + lead + f.reason;
    t.rows.push_back({{verdict, f.differs},
                      {fmt::format("{}", fmt::join(what, "; "))},
                      {fmt::format("{}", fmt::join(ours, "; "))},
                      {fmt::format("{}", fmt::join(published, "; "))}});
  }
  ctx.html.table(t);
}

// The exact Q table at one state beside the published one, its stage equilibria and the
// comparisons there. Returns the table for numbers.json.
json state_tables(ReproductionContext& ctx, const Solved& s, const std::string& state, const std::string& id,
                  const std::string& title) {
  const StochasticGame& g = s.game;
  auto sid = g.find_state_by_label(state);
  if (!sid) throw ModelError(s.name + ": no state " + state);
  StageTable t = stage_table(g, s.certificate, *sid);
  const int n = g.num_players();
  const auto& rows = t.action_names[0];
  const auto& cols = t.action_names[1];
  std::string pub_caption;
  auto pub = published_cells(s.name, state, &pub_caption);

  // Which cells are pure stage equilibria.
  std::vector<char> pure_cell(rows.size() * cols.size(), 0);
  std::vector<std::string> pure_names, mixed_names;
  for (const auto& e : t.equilibria) {
    if (is_pure(e)) {
      std::size_t r = 0, c = 0;
      for (std::size_t k = 0; k < e.strategies[0].size(); ++k)
        if (e.strategies[0][k] == 1) r = k;
      for (std::size_t k = 0; k < e.strategies[1].size(); ++k)
        if (e.strategies[1][k] == 1) c = k;
      pure_cell[r * cols.size() + c] = 1;
      pure_names.push_back(describe_strategies(g, *sid, e.strategies));
    } else {
      mixed_names.push_back(describe_strategies(g, *sid, e.strategies) + " paying " +
                            exact_text(e.payoffs[0]) + ", " + exact_text(e.payoffs[1]));
    }
  }

  HtmlTable ours;
  ours.id = id + "-ours";
  ours.caption = title +
                 ": ours, exact (robot 1's Q, robot 2's Q; * = a pure stage equilibrium; orange = "
                 "differs from the published cell)";
  ours.css_class = "qtable";
  ours.header.push_back("robot 1 \\ robot 2");
  for (const auto& c : cols) ours.header.push_back(c);
  HtmlTable published = ours;
  published.id = id + "-published";
  published.caption = title + ": as published" + (pub_caption.empty() ? "" : " (" + pub_caption + ")");
  published.rows.clear();
  json jt = json::object();
  jt["state"] = state;
  jt["row_actions"] = rows;
  jt["col_actions"] = cols;
  jt["q"] = json::array();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<HtmlCell> orow{HtmlCell::row_header(rows[r])}, prow{HtmlCell::row_header(rows[r])};
    json jr = json::array();
    for (std::size_t c = 0; c < cols.size(); ++c) {
      std::size_t joint = r * cols.size() + c;
      std::string text = pair_text(t.q, joint, n, false) + (pure_cell[joint] ? " *" : "");
      HtmlCell cell{text, false, "exact: " + pair_text(t.q, joint, n, true)};
      jr.push_back({to_string(t.q[joint * n]), to_string(t.q[joint * n + 1])});
      auto it = pub.find({rows[r], cols[c]});
      if (it != pub.end()) {
        prow.push_back({it->second.first + ", " + it->second.second});
        for (const auto& cmp : s.comparisons)
          if (cmp.state == state && cmp.differs &&
              cmp.what.find("(" + rows[r] + ", " + cols[c] + ")") != std::string::npos) {
            cell.marked = true;
            cell.note += "; published " + it->second.first + ", " + it->second.second + ": " + cmp.reason;
          }
      } else {
        prow.push_back({"-"});
      }
      orow.push_back(cell);
    }
    jt["q"].push_back(jr);
    ours.rows.push_back(orow);
    published.rows.push_back(prow);
  }
  ctx.html.table(ours);
  if (!pub.empty()) ctx.html.table(published);
  ctx.html.paragraph(fmt::format("Stage equilibria of the exact table at ({}): {} pure{}{}; {} mixed{}{}.",
                                 state, pure_names.size(), pure_names.empty() ? "" : ": ",
                                 fmt::join(pure_names, ", "), mixed_names.size(),
                                 mixed_names.empty() ? "" : ": ", fmt::join(mixed_names, "; ")));
  jt["pure_equilibria"] = pure_names;
  jt["mixed_equilibria"] = mixed_names;
  jt["values"] = {to_string(t.values[0]), to_string(t.values[1])};
  comparison_table(ctx, comparisons_at(s, state), id + "-comparison",
                   "Published numbers at (" + state + ") beside ours");
  return jt;
}

// "Values at the start: robot 1 X, robot 2 Y." from the certificate's exact values.
std::string start_values_sentence(const Solved& s) {
  const std::size_t k = static_cast<std::size_t>(s.game.start_state()) * s.game.num_players();
  return fmt::format("Values at the start: robot 1 {}, robot 2 {}.", exact_text(s.certificate.values[k]),
                     exact_text(s.certificate.values[k + 1]));
}

void table_1(ReproductionContext& ctx, const Solved& s1) {
  ctx.html.begin_section("table-1", "Scenario I: Nash Q-values at the start state (Table 1)");
  const auto& g = s1.game;
  StateId s0 = g.start_state();
  ctx.html.paragraph(fmt::format(
      "Two drones on 2x2x2 voxels (scenario paper-1), start ({}), discount {}. Nash value iteration with the "
      "selection rule first:0, then an exact certificate: {}. {}",
      g.state_label(s0), to_string(g.discount_exact()), s1.certificate.summary(g),
      start_values_sentence(s1)));
  ctx.numbers["table_1"] = state_tables(ctx, s1, g.state_label(s0), "table-1", "Table 1, state (8,5)");
}

void lower_floor(ReproductionContext& ctx, const Solved& s1) {
  ctx.html.begin_section("second-stage", "Scenario I: the second stage on the lower floor");
  const auto& g = s1.game;
  const std::string state = "4,1";
  auto sid = g.find_state_by_label(state);
  if (!sid) throw ModelError("paper-1: no state 4,1");
  ctx.html.paragraph(
      "After (Down, Down) both drones are on the lower floor, each in the other's goal corner's "
      "neighbourhood: "
      "state (4,1). The paper calls the stage game here a discoordination game without pure equilibria, "
      "solved by mixing each move half of the times. The exact table shows why that is not so: the two "
      "non-colliding joint moves give both drones their goal on the next move, so both are pure equilibria; "
      "the mixed one exists too and is worse for both.");
  json j = state_tables(ctx, s1, state, "second-stage", "State (4,1)");
  auto local = self_consistent_stage_equilibria(g, s1.certificate, *sid);
  HtmlTable t;
  t.id = "second-stage-fixed-points";
  t.caption =
      "Stage equilibria of (4,1) with the state's own continuation solved exactly (collisions repeat "
      "the state)";
  t.header = {"strategies", "robot 1's value", "robot 2's value", "whole profile"};
  json jl = json::array();
  for (const auto& e : local) {
    std::string desc = describe_strategies(g, *sid, e.strategies);
    t.rows.push_back(
        {{desc}, {exact_text(e.values[0])}, {exact_text(e.values[1])}, {e.certificate.summary(g)}});
    jl.push_back({{"strategies", desc}, {"values", {to_string(e.values[0]), to_string(e.values[1])}}});
  }
  ctx.html.table(t);
  j["fixed_points"] = jl;
  ctx.numbers["second_stage"] = j;
}

void scenario_2_tables(ReproductionContext& ctx, const Solved& s2) {
  ctx.html.begin_section("tables-2-4",
                         "Scenario II: Nash Q-values at (5,6), (4,6)/(5,4) and (2,3) (Tables 2-4)");
  const auto& g = s2.game;
  StateId s0 = g.start_state();
  ctx.html.paragraph(fmt::format(
      "Two robots on seven hexagons (scenario paper-2), start ({}), p = 1/3, q = 1/2, discount {}. {} {}",
      g.state_label(s0), to_string(g.discount_exact()), s2.certificate.summary(g),
      start_values_sentence(s2)));
  std::vector<const PaperComparison*> values;
  for (const auto& c : s2.comparisons)
    if (c.what.rfind("Sec. V-B", 0) == 0 && c.what.find("threshold") == std::string::npos &&
        c.what.find("swept") == std::string::npos && c.what.find("pure stage") == std::string::npos)
      values.push_back(&c);
  ctx.html.subheading("The values and closed forms of Sec. V-B");
  comparison_table(ctx, values, "scenario-2-values", "Closed forms of Sec. V-B, checked");
  json j = json::object();
  const std::pair<const char*, const char*> tables[] = {
      {"5,6", "Table 2, state (5,6)"},
      {"4,6", "State (4,6) (Table 3's caption)"},
      {"5,4", "State (5,4) (Table 3's row and column labels fit this state)"},
      {"2,3", "Table 4, state (2,3)"}};
  for (const auto& [state, title] : tables) {
    ctx.html.subheading(title);
    std::string id = std::string("scenario-2-") + state;
    std::replace(id.begin(), id.end(), ',', '-');
    j[state] = state_tables(ctx, s2, state, id, title);
  }
  ctx.numbers["tables_2_4"] = j;
}

// The whole set of equilibria at the swept state, over runs of grid points where it stays the
// same, and where it changes: what the selected equilibrium alone would hide. Two sets: every
// extreme stage equilibrium of the exact Nash Q table (the selected continuation), and the
// pure stage equilibria with the state's own value as the unknown (it can repeat).
json stage_sets(ReproductionContext& ctx, const SweepResult& res, const std::string& param,
                const std::string& state) {
  json all = json::object();
  for (bool repeated : {false, true}) {
    auto sup = [&](std::size_t i) -> const std::vector<std::string>& {
      return repeated ? res.points[i].repeated_supports[0] : res.points[i].stage_supports[0];
    };
    auto eqs = [&](std::size_t i) -> const std::vector<std::string>& {
      return repeated ? res.points[i].repeated_equilibria[0] : res.points[i].stage_equilibria[0];
    };
    const std::string what =
        repeated ? "Pure stage equilibria at (" + state +
                       ") with its own value as the unknown (the other states' held)"
                 : "Every extreme stage equilibrium of the exact Nash Q table at (" + state + ")";
    HtmlTable t;
    t.id = std::string(repeated ? "repeated-set-" : "stage-set-") + param;
    t.caption = what + " as " + param + " varies (exactly, at the first point of each run)";
    t.header = {param, "points", "equilibria (supports)", "exactly, at the first point"};
    json runs = json::array();
    for (std::size_t i = 0; i < res.points.size();) {
      std::size_t j = i;
      while (j + 1 < res.points.size() && sup(j + 1) == sup(i)) ++j;
      std::string range =
          to_string(res.points[i].value) + (j > i ? " .. " + to_string(res.points[j].value) : "");
      t.rows.push_back({{range},
                        {std::to_string(j - i + 1)},
                        {sup(i).empty() ? std::string("none") : fmt::format("{}", fmt::join(sup(i), ", "))},
                        {fmt::format("{}", fmt::join(eqs(i), "; "))}});
      runs.push_back({{"from", to_string(res.points[i].value)},
                      {"to", to_string(res.points[j].value)},
                      {"supports", sup(i)},
                      {"equilibria_at_from", eqs(i)}});
      i = j + 1;
    }
    ctx.html.table(t);
    json changes = json::array();
    const auto& th = repeated ? res.repeated_thresholds : res.set_thresholds;
    for (const auto& x : th) {
      ctx.html.paragraph(fmt::format("{} = {}{}: {}.", x.param, fmt::format("{:.10g}", x.value),
                                     x.exact ? " (exactly " + to_string(*x.exact) + ")" : "", x.change));
      changes.push_back({{"value", x.value},
                         {"exact", x.exact ? json(to_string(*x.exact)) : json(nullptr)},
                         {"appeared", x.appeared},
                         {"vanished", x.vanished},
                         {"change", x.change}});
    }
    if (th.empty()) ctx.html.paragraph("This set does not change in the range.");
    json j = {{"runs", runs}, {"changes", changes}};
    // Equilibria at the low end of the range but not at the high end: those that exist only
    // for small values of the parameter.
    if (!res.points.empty()) {
      const std::size_t last = res.points.size() - 1;
      std::vector<std::string> small;
      for (std::size_t k = 0; k < sup(0).size(); ++k)
        if (std::find(sup(last).begin(), sup(last).end(), sup(0)[k]) == sup(last).end())
          small.push_back(eqs(0)[k]);
      if (!small.empty()) {
        std::string below;
        for (const auto& x : th)
          if (!x.vanished.empty()) {
            below = x.exact ? to_string(*x.exact) : fmt::format("{:.10g}", x.value);
            break;
          }
        ctx.html.paragraph(
            fmt::format("For small {} ({}) there {} at ({}) that the selected equilibrium does not show: {} "
                        "(at {} = {}).",
                        param, below.empty() ? "at the low end of the range" : "below " + below,
                        small.size() == 1 ? std::string("is an equilibrium")
                                          : fmt::format("are {} equilibria", small.size()),
                        state, fmt::join(small, "; "), param, to_string(res.points[0].value)));
      }
      j["small_only"] = small;
    }
    all[repeated ? "repeated_state" : "table"] = j;
  }
  return all;
}

void thresholds(ReproductionContext& ctx, const Solved& s2) {
  ctx.html.begin_section("thresholds", "Scenario II: the thresholds on p and q (Sec. V-B)");
  ctx.html.paragraph(
      "Each parameter is swept over the range below; at every point the game is solved and certified, and "
      "where the equilibrium at the state changes, the threshold is located by bisection to 1e-9 and, where "
      "rational, verified exactly.");
  std::vector<const PaperComparison*> rows;
  for (const auto& c : s2.comparisons)
    if (c.what.find("swept") != std::string::npos) rows.push_back(&c);
  comparison_table(ctx, rows, "thresholds-comparison", "Thresholds: ours beside the published ones");
  json jt = json::array();
  const auto& data = published_data();
  for (const auto& th : data["paper-2"].value("thresholds", json::array())) {
    const std::string param = th.at("param"), state = th.at("state");
    SweepOptions so;
    so.param = param;
    so.states = {state};
    so.from = *parse_rational(th.at("from").get<std::string>());
    so.to = *parse_rational(th.at("to").get<std::string>());
    so.step = *parse_rational(th.at("step").get<std::string>());
    ctx.log << "reproduce: sweeping " << param << " at (" << state << ")\n";
    auto res = sweep([&](const Rational& x) { return compile(load_scenario("paper-2", {{param, x}})); }, so);
    PlotFigure fig;
    fig.title = "Equilibrium values at (" + state + ") against " + param + " (paper-2)";
    fig.xlabel = param;
    fig.ylabel = "value";
    std::string csv = param + ",robot1,robot2,equilibrium\n";
    for (int p = 0; p < 2; ++p) {
      PlotSeries ser;
      ser.title = "robot " + std::to_string(p + 1);
      ser.style = PlotSeries::Style::kLines;
      for (const auto& pt : res.points) {
        ser.x.push_back(nearest_double(pt.value));
        ser.y.push_back(pt.state_values[0][p]);
      }
      fig.series.push_back(std::move(ser));
    }
    for (const auto& pt : res.points)
      csv += fmt::format("{},{:.17g},{:.17g},\"{}\"\n", to_string(pt.value), pt.state_values[0][0],
                         pt.state_values[0][1], pt.equilibrium[0]);
    ctx.data_file("sweep_" + param + ".csv", csv);
    json jth = json::array();
    for (const auto& x : res.thresholds) {
      jth.push_back({{"param", x.param},
                     {"value", x.value},
                     {"exact", x.exact ? json(to_string(*x.exact)) : json(nullptr)},
                     {"state", x.state},
                     {"change", x.change}});
      ctx.html.paragraph(fmt::format("{} = {}{}: {}", x.param, fmt::format("{:.10g}", x.value),
                                     x.exact ? " (exactly " + to_string(*x.exact) + ")" : "", x.change));
    }
    if (res.thresholds.empty())
      ctx.html.paragraph(fmt::format("No change of the selected equilibrium at ({}) for {} in [{}, {}].",
                                     state, param, to_string(so.from), to_string(so.to)));
    jt.push_back({{"param", param}, {"state", state}, {"thresholds", jth}});
    jt.back()["stage_sets"] = stage_sets(ctx, res, param, state);
    ctx.figure(fig, "sweep_" + param,
               "Values at (" + state + ") of the certified equilibrium as " + param + " varies");
  }
  ctx.numbers["thresholds"] = jt;
}

}  // namespace

void write_analysis_sections(ReproductionContext& ctx) {
  Solved s1 = solve("paper-1", ctx.log);
  table_1(ctx, s1);
  lower_floor(ctx, s1);
  Solved s2 = solve("paper-2", ctx.log);
  scenario_2_tables(ctx, s2);
  thresholds(ctx, s2);
  json all = json::array();
  for (const Solved* s : {&s1, &s2})
    for (const auto& c : s->comparisons) {
      ++ctx.compared;
      if (c.differs) ++ctx.differences;
      all.push_back({{"scenario", s->name},
                     {"what", c.what},
                     {"state", c.state},
                     {"ours", c.ours},
                     {"published", c.published},
                     {"differs", c.differs},
                     {"reason", c.reason}});
    }
  ctx.numbers["paper_comparisons"] = all;
}

}  // namespace nashgrid
