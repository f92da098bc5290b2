#include "nashgrid/report/analysis_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/core/error.h"

namespace nashgrid {
namespace {

using json = nlohmann::ordered_json;

// Numbers in JSON: doubles, or with --exact "n/d" strings and a decimal copy under key_decimal.
struct NumberStyle {
  bool exact = false;
  json num(const Rational& q) const { return exact ? json(to_string(q)) : json(nearest_double(q)); }
  template <class F>
  void put(json& obj, const std::string& key, F&& make) const {
    obj[key] = make(false);
    if (exact) obj[key + "_decimal"] = make(true);
  }
};

json vec(const std::vector<Rational>& v, bool exact, bool decimal) {
  json a = json::array();
  for (const auto& x : v) a.push_back(exact && !decimal ? json(to_string(x)) : json(nearest_double(x)));
  return a;
}

std::string status_name(Certificate::Status s) { return Certificate::status_name(s); }

bool has_self_loop(const StochasticGame& g, StateId s) {
  for (int j = 0; j < g.num_joint_actions(s); ++j)
    for (const Transition& t : g.transitions(s, j))
      if (t.next == s) return true;
  return false;
}

// ---- output ----------------------------------------------------------------------------------

json state_json(const AnalysisReport& a, StateId s, const NumberStyle& ns) {
  const StochasticGame& g = *a.game;
  const int n = g.num_players();
  StageTable t = stage_table(g, *a.cert, s);
  json o;
  o["state"] = g.state_label(s);
  ns.put(o, "values", [&](bool dec) { return vec(t.values, ns.exact, dec); });
  if (n == 2) {
    o["row_actions"] = t.action_names[0];
    o["col_actions"] = t.action_names[1];
    const int R = static_cast<int>(t.action_names[0].size()), C = static_cast<int>(t.action_names[1].size());
    ns.put(o, "q", [&](bool dec) {
      json rows = json::array();
      for (int i = 0; i < R; ++i) {
        json row = json::array();
        for (int j = 0; j < C; ++j) {
          std::vector<Rational> cell(t.q.begin() + (static_cast<std::ptrdiff_t>(i) * C + j) * 2,
                                     t.q.begin() + (static_cast<std::ptrdiff_t>(i) * C + j) * 2 + 2);
          row.push_back(vec(cell, ns.exact, dec));
        }
        rows.push_back(row);
      }
      return rows;
    });
  } else {
    // n players: every player's actions, the joint actions named (row-major, robot 1 most
    // significant) and q[joint][player] in the same order.
    o["actions"] = t.action_names;
    json joints = json::array();
    for (int j = 0; j < g.num_joint_actions(s); ++j) {
      json names = json::array();
      auto local = g.local_actions(s, j);
      for (int p = 0; p < n; ++p) names.push_back(t.action_names[p][local[p]]);
      joints.push_back(names);
    }
    o["joint_actions"] = joints;
    ns.put(o, "q", [&](bool dec) {
      json list = json::array();
      for (int j = 0; j < g.num_joint_actions(s); ++j) {
        std::vector<Rational> cell(t.q.begin() + static_cast<std::ptrdiff_t>(j) * n,
                                   t.q.begin() + static_cast<std::ptrdiff_t>(j + 1) * n);
        list.push_back(vec(cell, ns.exact, dec));
      }
      return list;
    });
  }
  json eqs = json::array();
  for (std::size_t k = 0; k < t.equilibria.size(); ++k) {
    const auto& e = t.equilibria[k];
    json eo;
    eo["play"] = describe_strategies(g, s, e.strategies);
    ns.put(eo, "strategies", [&](bool dec) {
      json st = json::array();
      for (const auto& x : e.strategies) st.push_back(vec(x, ns.exact, dec));
      return st;
    });
    ns.put(eo, "payoffs", [&](bool dec) { return vec(e.payoffs, ns.exact, dec); });
    eo["chosen"] = static_cast<int>(k) == t.chosen;
    eqs.push_back(eo);
  }
  o["equilibria"] = eqs;
  o["certified"] = t.certified;
  json path = json::array();
  for (const auto& step : equilibrium_path(g, a.cert->policy, s)) {
    json po;
    po["state"] = g.state_label(step.state);
    po["terminal"] = g.is_terminal(step.state);
    if (step.joint >= 0) {
      po["play"] = describe_strategies(g, step.state, step.strategies);
      ns.put(po, "probability", [&](bool dec) {
        return dec || !ns.exact ? json(nearest_double(step.probability)) : json(to_string(step.probability));
      });
    }
    path.push_back(po);
  }
  o["path"] = path;
  if (n == 2 && has_self_loop(g, s)) {
    json local = json::array();
    for (const auto& le : self_consistent_stage_equilibria(g, *a.cert, s)) {
      json lo;
      lo["play"] = describe_strategies(g, s, le.strategies);
      ns.put(lo, "values", [&](bool dec) { return vec(le.values, ns.exact, dec); });
      lo["certificate"] = status_name(le.certificate.status);
      lo["summary"] = le.certificate.summary(g);
      local.push_back(lo);
    }
    o["repeated_state_equilibria"] = local;
  }
  return o;
}

std::string render_json_impl(const AnalysisReport& a, const NumberStyle& ns) {
  const StochasticGame& g = *a.game;
  const int n = g.num_players();
  json root;
  root["scenario"] = a.scenario;
  root["selection"] = a.selection;
  if (!a.fallback.rule.empty())
    root["selection_fallback"] = {{"rule", a.fallback.rule},
                                  {"outcome", a.fallback.outcome},
                                  {"tried", a.fallback.tried},
                                  {"note", a.fallback.note},
                                  {"found", a.fallback.found}};
  root["discount"] = ns.num(g.discount_exact());
  root["start_state"] = g.state_label(g.start_state());
  std::vector<Rational> sv(a.cert->values.begin() + static_cast<std::ptrdiff_t>(g.start_state()) * n,
                           a.cert->values.begin() + static_cast<std::ptrdiff_t>(g.start_state() + 1) * n);
  ns.put(root, "start_values", [&](bool dec) { return vec(sv, ns.exact, dec); });
  json cert;
  cert["status"] = status_name(a.cert->status);
  cert["summary"] = a.cert->summary(g);
  ns.put(cert, "max_gain", [&](bool dec) {
    return dec || !ns.exact ? json(nearest_double(a.cert->max_gain)) : json(to_string(a.cert->max_gain));
  });
  ns.put(cert, "epsilon", [&](bool dec) {
    return dec || !ns.exact ? json(nearest_double(a.cert->epsilon)) : json(to_string(a.cert->epsilon));
  });
  root["certificate"] = cert;
  root["converged"] = a.vi->converged;
  root["iterations"] = a.vi->iterations;
  root["residual"] = a.vi->residual;
  if (!a.vi->converged) root["not_converged"] = a.vi->describe(g);
  root["nash_conv"] = a.nc.total;
  json states = json::array();
  for (StateId s : a.states) states.push_back(state_json(a, s, ns));
  root["states"] = states;
  json found = json::array();
  for (const auto& f : a.found) {
    json fo;
    fo["rules"] = f.rules;
    std::vector<Rational> v(
        f.certificate.values.begin() + static_cast<std::ptrdiff_t>(g.start_state()) * n,
        f.certificate.values.begin() + static_cast<std::ptrdiff_t>(g.start_state() + 1) * n);
    ns.put(fo, "start_values", [&](bool dec) { return vec(v, ns.exact, dec); });
    fo["certificate"] = status_name(f.certificate.status);
    fo["certified"] = f.certificate.certified();
    fo["converged"] = f.converged;
    if (!f.converged) fo["not_converged"] = f.outcome_text;
    fo["start_play"] = describe_strategies(g, g.start_state(), [&] {
      std::vector<std::vector<Rational>> st;
      for (int p = 0; p < n; ++p) {
        auto x = f.certificate.policy.strategy(g.start_state(), p);
        st.emplace_back(x.begin(), x.end());
      }
      return st;
    }());
    found.push_back(fo);
  }
  root["equilibria_found"] = found;
  if (!a.search_note.empty()) root["search"] = a.search_note;
  if (!a.comparisons.empty()) {
    json cmp = json::array();
    for (const auto& c : a.comparisons)
      cmp.push_back({{"what", c.what},
                     {"state", c.state},
                     {"ours", c.ours},
                     {"published", c.published},
                     {"differs", c.differs},
                     {"reason", c.reason}});
    root["compare_paper"] = cmp;
    // Each reason once, with the entries (indices into compare_paper) it explains.
    json findings = json::array();
    for (const auto& f : group_by_reason(a.comparisons)) {
      json idx = json::array();
      for (const auto* e : f.entries) idx.push_back(e - a.comparisons.data());
      findings.push_back({{"reason", f.reason}, {"differs", f.differs}, {"entries", idx}});
    }
    root["compare_paper_findings"] = findings;
  }
  return root.dump(2) + "\n";
}

std::string pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : s + std::string(w - s.size(), ' ');
}

// A grid with row and column headers, every column as wide as its widest entry.
std::string render_grid(const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                        const std::vector<std::vector<std::string>>& cell) {
  const int R = static_cast<int>(rows.size()), C = static_cast<int>(cols.size());
  std::size_t w0 = 0;
  for (const auto& s : rows) w0 = std::max(w0, s.size());
  std::vector<std::size_t> w(C);
  for (int j = 0; j < C; ++j) {
    w[j] = cols[j].size();
    for (int i = 0; i < R; ++i) w[j] = std::max(w[j], cell[i][j].size());
  }
  std::string out = "  " + pad("", w0) + " |";
  for (int j = 0; j < C; ++j) out += " " + pad(cols[j], w[j]) + " |";
  out += "\n  " + std::string(w0, '-') + "-+";
  for (int j = 0; j < C; ++j) out += std::string(w[j] + 2, '-') + "+";
  out += "\n";
  for (int i = 0; i < R; ++i) {
    out += "  " + pad(rows[i], w0) + " |";
    for (int j = 0; j < C; ++j) out += " " + pad(cell[i][j], w[j]) + " |";
    out += "\n";
  }
  return out;
}

// The joint action of a pure equilibrium (-1 if it mixes), in s's joint numbering.
int pure_joint(const StochasticGame& g, StateId s, const Equilibrium<Rational>& e) {
  std::vector<int> local;
  for (const auto& st : e.strategies) {
    auto one = std::find(st.begin(), st.end(), Rational(1));
    if (one == st.end()) return -1;
    local.push_back(static_cast<int>(one - st.begin()));
  }
  return g.joint_index(s, local);
}

// The Nash Q table of s: for two players rows robot 1, columns robot 2; for n players one
// block per action of robots 1..n-2 (Gambit's n-player tables), rows robot n-1, columns robot
// n. An entry lists every robot's Q-value, marked * when it is a pure stage equilibrium and #
// when it is the one played.
std::string render_table(const StochasticGame& g, StateId s, const StageTable& t) {
  const int n = g.num_players();
  std::vector<std::string> mark(static_cast<std::size_t>(g.num_joint_actions(s)));
  for (std::size_t k = 0; k < t.equilibria.size(); ++k)
    if (int j = pure_joint(g, s, t.equilibria[k]); j >= 0)
      mark[j] = static_cast<int>(k) == t.chosen ? " #" : " *";
  const auto& rows = t.action_names[n - 2];
  const auto& cols = t.action_names[n - 1];
  const int R = static_cast<int>(rows.size()), C = static_cast<int>(cols.size());
  const int blocks = g.num_joint_actions(s) / (R * C);
  std::string out;
  for (int b = 0; b < blocks; ++b) {
    if (n > 2) {
      auto local = g.local_actions(s, b * R * C);
      out += "  ";
      for (int p = 0; p + 2 < n; ++p)
        out += (p ? ", " : "") + g.player_names()[p] + " " + t.action_names[p][local[p]];
      out += ":\n";
    }
    std::vector<std::vector<std::string>> cell(R, std::vector<std::string>(C));
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) {
        const int joint = (b * R + i) * C + j;
        for (int p = 0; p < n; ++p)
          cell[i][j] += (p ? ", " : "") + exact_text(t.q[static_cast<std::size_t>(joint) * n + p]);
        cell[i][j] += mark[joint];
      }
    out += render_grid(rows, cols, cell);
  }
  return out;
}

std::string render_text_impl(const AnalysisReport& a) {
  const StochasticGame& g = *a.game;
  const int n = g.num_players();
  std::string out = fmt::format(
      "{}: Nash value iteration, selection rule {} ({} after {} sweeps, residual {:.3g})\n", a.scenario,
      a.selection, a.vi->converged ? "converged" : "NOT converged", a.vi->iterations, a.vi->residual);
  if (!a.vi->converged) out += "Nash value iteration: " + a.vi->describe(g) + "\n";
  if (!a.fallback.rule.empty()) {
    std::string tried;
    for (const auto& r : a.fallback.tried) tried += (tried.empty() ? "" : ", ") + r;
    if (a.fallback.found)
      out += "Selection: the default rule " + a.fallback.rule + " reached no fixed point (" +
             a.fallback.outcome + "); tried after it: " + tried + "; analyzed " + a.selection + " (" +
             a.fallback.note + ")\n";
    else
      out += "Selection: the default rule " + a.fallback.rule +
             " reached no fixed point, nor did any rule tried after it (" + tried + "; " + a.fallback.note +
             ")\n";
  }
  out += "Certificate: " + a.cert->summary(g) + "\n";
  out += "Start state " + g.state_label(g.start_state()) + ": ";
  for (int p = 0; p < n; ++p)
    out += (p ? ", " : "") + g.player_names()[p] + " " +
           exact_text(a.cert->values[static_cast<std::size_t>(g.start_state()) * n + p]);
  out += fmt::format("\nNashConv of the profile at the start: {:.3g}\n", a.nc.total);
  for (StateId s : a.states) {
    StageTable t = stage_table(g, *a.cert, s);
    out += "\nState " + g.state_label(s) + (g.is_terminal(s) ? " (terminal)" : "") + ": values ";
    for (int p = 0; p < n; ++p) out += (p ? ", " : "") + exact_text(t.values[p]);
    out += t.certified ? "; no one-shot deviation gains here\n" : "; NOT an equilibrium here\n";
    if (g.is_terminal(s)) continue;
    if (n == 2) {
      out += "Nash Q table (rows " + g.player_names()[0] + ", columns " + g.player_names()[1] +
             "; entries: their Q-values; * a pure stage equilibrium, # the one played):\n";
    } else {
      out += "Nash Q table, one block per action of ";
      for (int p = 0; p + 2 < n; ++p) out += (p ? (p + 3 == n ? " and " : ", ") : "") + g.player_names()[p];
      out += " (rows " + g.player_names()[n - 2] + ", columns " + g.player_names()[n - 1] +
             "; entries: the Q-values of all " + std::to_string(n) +
             " robots; * a pure stage equilibrium, # the one played):\n";
    }
    out += render_table(g, s, t);
    out += fmt::format("Stage equilibria ({}):\n", t.equilibria.size());
    for (std::size_t k = 0; k < t.equilibria.size(); ++k) {
      const auto& e = t.equilibria[k];
      out += "  " + std::string(static_cast<int>(k) == t.chosen ? "# " : "  ") +
             describe_strategies(g, s, e.strategies) + "  payoffs ";
      for (int p = 0; p < n; ++p) out += (p ? ", " : "") + exact_text(e.payoffs[p]);
      out += "\n";
    }
    out += "Equilibrium path: ";
    auto path = equilibrium_path(g, a.cert->policy, s);
    for (std::size_t k = 0; k < path.size(); ++k) {
      out += path[k].state >= 0 ? g.state_label(path[k].state) : "?";
      if (path[k].joint >= 0)
        out += " -" + describe_strategies(g, path[k].state, path[k].strategies) +
               (path[k].probability != 1 ? " p=" + to_string(path[k].probability) : "") + "-> ";
    }
    out += g.is_terminal(path.back().state) ? " (end)\n" : " (repeats)\n";
    if (n == 2 && has_self_loop(g, s)) {
      // Only the mixed ones say something the table does not: their value solves v(s) with
      // s's own continuation (the pure ones repeat the table's entries).
      auto local = self_consistent_stage_equilibria(g, *a.cert, s);
      std::erase_if(local, [](const LocalEquilibrium& le) {
        for (const auto& st : le.strategies)
          for (const auto& x : st)
            if (sgn(x) > 0 && x != 1) return false;
        return true;
      });
      if (!local.empty()) {
        out +=
            "Mixed equilibria of this state played until it is left (v(s) solved with its own "
            "continuation, the rest of the profile kept):\n";
        for (const auto& le : local) {
          out += "  " + describe_strategies(g, s, le.strategies) + "  values ";
          for (int p = 0; p < n; ++p) out += (p ? ", " : "") + exact_text(le.values[p]);
          out += "  [" + status_name(le.certificate.status) + "]\n";
        }
      }
    }
  }
  if (!a.found.empty()) {
    out += fmt::format(
        "\nStationary equilibria found by {} selection rules ({} distinct):\n",
        [&] {
          std::size_t k = 0;
          for (const auto& f : a.found) k += f.rules.size();
          return k;
        }(),
        a.found.size());
    for (const auto& f : a.found) {
      if (!f.converged) {
        out += "  rule " + f.rules.front() + ": " + f.outcome_text + "\n";
        continue;
      }
      out += "  start values ";
      for (int p = 0; p < n; ++p)
        out += (p ? ", " : "") +
               exact_text(f.certificate.values[static_cast<std::size_t>(g.start_state()) * n + p]);
      out += "  [" + status_name(f.certificate.status) + "]  rules:";
      for (const auto& r : f.rules) out += " " + r;
      out += "\n";
    }
  }
  if (!a.search_note.empty()) out += "\n" + a.search_note + "\n";
  if (!a.comparisons.empty()) {
    out +=
        "\nCompared with the paper's published values (data/paper_published.json; each reason once, with the "
        "entries it explains; ! marks a difference):\n";
    out += comparison_findings_text(a.comparisons);
  }
  return out;
}

}  // namespace

SelectionFallback selection_fallback(const StochasticGame& game, const AnalyzedRule& ar) {
  SelectionFallback f;
  if (ar.tried.empty()) return f;
  f.rule = ar.runs.front().rule.name();
  f.outcome = ar.runs.front().vi.describe(game);
  f.tried = ar.tried;
  f.note = ar.note;
  f.found = ar.analyzed != 0;
  return f;
}

std::string analysis_text(const AnalysisReport& a) { return render_text_impl(a); }

std::string analysis_json(const AnalysisReport& a, bool exact) {
  return render_json_impl(a, NumberStyle{exact});
}

}  // namespace nashgrid
