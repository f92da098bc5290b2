#include "nashgrid/report/paper_comparison.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/analysis/sweep.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/game/compile.h"

namespace nashgrid {

namespace detail {
extern const char kPublishedJson[];
}

namespace {
using json = nlohmann::ordered_json;
constexpr const char* kPublishedSource = "<builtin:data/paper_published.json>";
}  // namespace

const json& published_data() {
  static const json data = [] {
    try {
      return json::parse(std::string(detail::kPublishedJson));
    } catch (const json::exception& e) {
      throw InputError({kPublishedSource, 0, 0, ""}, std::string("not valid JSON: ") + e.what());
    }
  }();
  return data;
}

std::string exact_text(const Rational& q) {
  std::string e = to_string(q);
  if (q.get_den() == 1) return e;
  return fmt::format("{} ({:.6g})", e, nearest_double(q));
}

namespace {
double unit_of(const std::string& text) {
  auto dot = text.find('.');
  if (text.find('/') != std::string::npos) return 1e-9;
  if (dot == std::string::npos) return 1;
  return std::pow(10.0, -static_cast<double>(text.size() - dot - 1));
}

std::optional<Rational> rational_of(const json& j) {
  if (j.is_number()) return rational_from_double(j.get<double>());
  if (j.is_string()) return parse_rational(j.get<std::string>());
  return std::nullopt;
}

}  // namespace

// Why our exact value and the paper's differ, where the difference has a recognisable cause.
std::string difference_reason(const Rational& ours, double published, double decimals_unit, double beta) {
  const double o = nearest_double(ours);
  if (std::abs(o - published) <= decimals_unit / 2 + 1e-12) return "agrees to the published precision";
  if (std::abs(o * beta - published) <= decimals_unit / 2 + 1e-9)
    return "one discount step too many: the published number is ours times the discount (a reward that comes "
           "with the k-th move is worth beta^(k-1) of it, the paper counts beta^k)";
  if (std::abs(o / beta - published) <= decimals_unit / 2 + 1e-9)
    return "the paper discounts once too few: a reward that arrives with the k-th move is discounted k-1 "
           "times";
  if (std::abs(o * beta * beta - published) <= decimals_unit / 2 + 1e-9)
    return "the paper discounts twice more than the rules do";
  return "differs: the published number does not follow from the scenario's rules (ours is computed and "
         "certified exactly)";
}

std::vector<ComparisonFinding> group_by_reason(const std::vector<const PaperComparison*>& rows) {
  std::vector<ComparisonFinding> out;
  for (bool differs : {true, false})
    for (const PaperComparison* r : rows) {
      if (r->differs != differs) continue;
      auto it = std::find_if(out.begin(), out.end(), [&](const ComparisonFinding& f) {
        return f.differs == differs && f.reason == r->reason;
      });
      if (it == out.end()) {
        out.push_back({r->reason, differs, {}});
        it = out.end() - 1;
      }
      it->entries.push_back(r);
    }
  return out;
}

std::vector<ComparisonFinding> group_by_reason(const std::vector<PaperComparison>& rows) {
  std::vector<const PaperComparison*> ptrs;
  for (const auto& r : rows) ptrs.push_back(&r);
  return group_by_reason(ptrs);
}

std::string comparison_findings_text(const std::vector<PaperComparison>& rows) {
  std::string out;
  for (const auto& f : group_by_reason(rows)) {
    const bool says_so = f.reason.rfind("differs", 0) == 0 || f.reason.rfind("robot ", 0) == 0;
    out += fmt::format("{} {} ({} {}):\n", f.differs ? "!" : " ",
                       f.differs && !says_so ? "differs: " + f.reason : f.reason, f.entries.size(),
                       f.entries.size() == 1 ? "entry" : "entries");
    for (const auto* e : f.entries)
      out +=
          "      (" + e->state + ")  " + e->what + ": ours " + e->ours + ", published " + e->published + "\n";
  }
  return out;
}

namespace {

// The sweep a published threshold names: its parameter, its state and its range.
SweepOptions published_sweep(const json& th, const std::string& where) {
  SweepOptions so;
  so.param = th.at("param");
  so.states = {th.at("state").get<std::string>()};
  auto f = parse_rational(th.at("from").get<std::string>()),
       t = parse_rational(th.at("to").get<std::string>()),
       st = parse_rational(th.at("step").get<std::string>());
  if (!f || !t || !st) throw InputError({where, 0, 0, "from/to/step"}, "bad sweep range");
  so.from = *f;
  so.to = *t;
  so.step = *st;
  return so;
}

// The scenario compiled with `param` set to x (the other overrides kept).
std::function<StochasticGame(const Rational&)> compile_at(const std::string& scenario,
                                                          const ParamOverrides& overrides,
                                                          const std::string& param) {
  return [scenario, overrides, param](const Rational& x) {
    ParamOverrides ov = overrides;
    ov[param] = x;
    return compile(load_scenario(scenario, ov));
  };
}

// A hand condition of the paper ("B_2 >= 50 iff q >= 1/299"): with the given joint action held
// at the state, where the player's best deviation starts or stops paying, computed exactly
// over the sweep, beside the published bound; where they differ, what the player's value and
// deviation gain are at the published bound.
PaperComparison compare_play_threshold(const std::string& scenario, const ParamOverrides& overrides,
                                       const json& th) {
  const std::string where = std::string(kPublishedSource) + " " + scenario + ".play_thresholds";
  const SweepOptions so = published_sweep(th, where);
  const std::string& param = so.param;
  const std::string& label = so.states[0];
  const int player = th.at("player").get<int>() - 1;
  std::vector<std::string> play;
  for (const auto& a : th.at("play")) play.push_back(a.get<std::string>());
  auto pub = parse_rational(th.at("published").get<std::string>());
  if (!pub) throw InputError({where, 0, 0, "published"}, "bad number");
  const auto make = compile_at(scenario, overrides, param);
  std::string held = "(";
  for (std::size_t k = 0; k < play.size(); ++k) held += (k ? ", " : "") + play[k];
  held += ")";
  const std::string robot = "robot " + std::to_string(player + 1);
  PaperComparison cmp;
  cmp.what = th.value("what", "condition") + " [" + param + " swept " + to_string(so.from) + ".." +
             to_string(so.to) + ", " + held + " held]";
  cmp.state = label;
  cmp.published = param + " >= " + to_string(*pub);
  bool match = false;
  for (const auto& x : forced_play_thresholds(make, so, label, play)) {
    if (x.player != player) continue;
    cmp.ours += (cmp.ours.empty() ? "" : "; ") + param +
                " >= " + (x.exact ? to_string(*x.exact) : fmt::format("{:.10g}", x.value)) + " (" + x.change +
                ")";
    if (x.exact && *x.exact == *pub) match = true;
  }
  // The player's value and best deviation gain at a parameter value, or nothing where the
  // scenario does not accept it.
  auto at = [&](const Rational& x) -> std::optional<std::pair<Rational, Rational>> {
    try {
      ForcedPlay fp = forced_play(make(x), so.selection, label, play);
      return std::make_pair(fp.values[player], fp.gains[player]);
    } catch (const InputError&) {
      return std::nullopt;
    }
  };
  const bool in_range = *pub >= so.from && *pub <= so.to;
  if (cmp.ours.empty()) {
    auto lo = at(so.from);
    const bool gains = lo && sgn(lo->second) > 0;
    cmp.ours = "no sign change in the range: " + robot + (gains ? " gains" : " does not gain") +
               " by deviating at every " + param + " swept";
    auto edge = in_range ? std::nullopt : at(*pub);
    // The bound lies outside the range and is exactly the knife edge there: agreement.
    if (edge && sgn(edge->second) == 0) {
      match = true;
      cmp.reason = "agrees: " + robot + "'s best deviation gains exactly 0 at " + param + " = " +
                   to_string(*pub) + " (outside the range swept) and has one sign inside it";
    }
  }
  cmp.differs = !match;
  if (match && cmp.reason.empty()) cmp.reason = "agrees exactly";
  if (!match) {
    auto p = at(*pub);
    cmp.reason = "the sign of " + robot +
                 "'s best deviation gain changes where shown, not at the published " + param + " = " +
                 to_string(*pub);
    if (p)
      cmp.reason += fmt::format(": there, with {} held, {}'s value is {} and its best deviation {}", held,
                                robot, exact_text(p->first),
                                sgn(p->second) > 0 ? "still gains " + exact_text(p->second)
                                                   : "gains nothing (" + exact_text(p->second) + ")");
  }
  return cmp;
}

// A published threshold: where the selected equilibrium at the state changes over the sweep,
// beside the published value (null: the claim that it never changes in the range).
PaperComparison compare_threshold(const std::string& scenario, const ParamOverrides& overrides,
                                  const json& th) {
  const SweepOptions so = published_sweep(th, std::string(kPublishedSource) + " " + scenario + ".thresholds");
  const std::string& param = so.param;
  const std::string& label = so.states[0];
  auto res = sweep(compile_at(scenario, overrides, param), so);
  PaperComparison cmp;
  cmp.what = th.value("what", "threshold") + " [" + param + " swept " + to_string(so.from) + ".." +
             to_string(so.to) + "]";
  cmp.state = label;
  cmp.published = th.at("published").is_null() ? "no change" : th.at("published").get<std::string>();
  auto pub = parse_rational(cmp.published);
  bool match = th.at("published").is_null() && res.thresholds.empty();
  for (const auto& x : res.thresholds) {
    cmp.ours += (cmp.ours.empty() ? "" : "; ") +
                (x.exact ? to_string(*x.exact) : fmt::format("{:.10g}", x.value)) + " " + x.before + " -> " +
                x.after;
    if (pub && x.exact && *x.exact == *pub) match = true;
  }
  if (cmp.ours.empty()) cmp.ours = "no change of the selected equilibrium in the range";
  cmp.differs = !match;
  cmp.reason =
      match ? "agrees exactly"
            : "the equilibrium at this state changes where shown (or nowhere in the range), not at the "
              "published value";
  // A claim of no change is about every equilibrium, not only the selected one: where the
  // set of stage equilibria at the state changes, say where.
  if (th.at("published").is_null()) {
    std::string set_changes;
    for (const auto* list : {&res.set_thresholds, &res.repeated_thresholds})
      for (const auto& x : *list) set_changes += (set_changes.empty() ? "" : "; ") + x.change;
    if (!set_changes.empty()) {
      cmp.ours += "; but " + set_changes;
      cmp.differs = true;
      cmp.reason = "the selected equilibrium does not change, as claimed, but the set of equilibria at (" +
                   label + ") does: an equilibrium the selection hides appears or vanishes where shown";
    }
  }
  return cmp;
}

// The comparisons that read the solved game: published values, Q-table cells and claims
// about the stage equilibria of a state.
class SolvedGameComparison {
 public:
  SolvedGameComparison(const std::string& scenario, const StochasticGame& g, const Certificate& c,
                       std::vector<PaperComparison>& out)
      : scenario_(scenario), g_(g), c_(c), out_(out), n_(g.num_players()) {}

  void values(const json& list) {
    for (const auto& v : list) {
      std::string label = v.at("state");
      StateId s = state_of(label, scenario_ + ".values");
      int p = v.at("player").get<int>() - 1;
      if (p < 0 || p >= n_) continue;
      add(v.value("what", "value"), label, c_.values[static_cast<std::size_t>(s) * n_ + p],
          v.at("published"));
    }
  }

  void q_cells(const json& list) {
    for (const auto& t : list) {
      std::string label = t.at("state");
      StateId s = state_of(label, scenario_ + ".q");
      auto q = state_q_exact(g_, s, c_.values);
      std::vector<int> local;
      bool ok = true;
      for (int p = 0; p < n_ && ok; ++p) {
        std::string name = t.at("actions").at(p);
        auto legal = g_.legal_actions(s, p);
        auto it =
            std::find_if(legal.begin(), legal.end(), [&](auto a) { return g_.action_names()[a] == name; });
        if (it == legal.end()) ok = false;
        local.push_back(static_cast<int>(it - legal.begin()));
      }
      std::string what = t.value("what", "Q") + " (" + t.at("actions").at(0).get<std::string>() + ", " +
                         t.at("actions").at(1).get<std::string>() + ")";
      if (!ok) {
        out_.push_back({what, label, "-", t.at("published").dump(),
                        "the paper's action is not a legal move here", true});
        continue;
      }
      int j = g_.joint_index(s, local);
      // One row per table cell: the players' numbers side by side.
      std::size_t first = out_.size();
      for (int p = 0; p < n_; ++p)
        add(what, label, q[static_cast<std::size_t>(j) * n_ + p], t.at("published").at(p));
      merge_rows(first);
    }
  }

  void claims(const json& list) {
    for (const auto& cl : list) {
      std::string label = cl.at("state");
      StateId s = state_of(label, scenario_ + ".claims");
      StageTable t = stage_table(g_, c_, s);
      int pure = 0;
      std::string names;
      for (const auto& e : t.equilibria) {
        if (!is_pure(e)) continue;
        ++pure;
        names += (names.empty() ? "" : ", ") + describe_strategies(g_, s, e.strategies);
      }
      int claimed = cl.at("pure_equilibria").get<int>();
      PaperComparison cmp{cl.value("what", "claim") + ": pure stage equilibria",
                          label,
                          std::to_string(pure),
                          std::to_string(claimed),
                          "",
                          pure != claimed};
      cmp.reason = pure == claimed ? "agrees"
                                   : "the exact table has " + std::to_string(pure) + " pure equilibria" +
                                         (names.empty() ? "" : ": " + names);
      out_.push_back(cmp);
    }
  }

 private:
  StateId state_of(const std::string& label, const std::string& field) const {
    auto s = g_.find_state_by_label(label);
    if (!s) throw InputError({kPublishedSource, 0, 0, field}, "no state " + label + " in " + scenario_);
    return *s;
  }

  void add(const std::string& what, const std::string& label, const Rational& ours, const json& pub) {
    PaperComparison cmp;
    cmp.what = what;
    cmp.state = label;
    cmp.ours = exact_text(ours);
    if (pub.is_null()) {
      cmp.published = "(no number: a formula)";
      cmp.reason = "the paper gives only a formula here";
      out_.push_back(cmp);
      return;
    }
    std::string text = pub.is_string() ? pub.get<std::string>() : pub.dump();
    cmp.published = text;
    auto p = rational_of(pub);
    if (!p) {
      cmp.reason = "unreadable published value";
    } else {
      const double beta = g_.discount();
      double unit = unit_of(text);
      if (text.find('/') != std::string::npos) {
        cmp.differs = *p != ours;
        cmp.reason = cmp.differs ? difference_reason(ours, nearest_double(*p), 0, beta) : "agrees exactly";
      } else {
        cmp.differs = std::abs(nearest_double(ours) - nearest_double(*p)) > unit / 2 + 1e-12;
        cmp.reason = difference_reason(ours, nearest_double(*p), unit, beta);
      }
    }
    out_.push_back(cmp);
  }

  // The rows from `first` on (one per player of a table cell) become one row; where the
  // players' reasons differ, the reason names the robots whose numbers differ.
  void merge_rows(std::size_t first) {
    PaperComparison merged = out_[first];
    bool same_reason = true;
    for (std::size_t k = first + 1; k < out_.size(); ++k) {
      merged.ours += ", " + out_[k].ours;
      merged.published += ", " + out_[k].published;
      merged.differs = merged.differs || out_[k].differs;
      same_reason = same_reason && out_[k].reason == out_[first].reason;
    }
    if (!same_reason) {
      merged.reason.clear();
      for (std::size_t k = first; k < out_.size(); ++k)
        if (out_[k].differs)
          merged.reason += (merged.reason.empty() ? "" : "; ") + std::string("robot ") +
                           std::to_string(k - first + 1) + ": " + out_[k].reason;
    }
    out_.resize(first);
    out_.push_back(merged);
  }

  const std::string& scenario_;
  const StochasticGame& g_;
  const Certificate& c_;
  std::vector<PaperComparison>& out_;
  const int n_;
};

}  // namespace

std::vector<PaperComparison> compare_with_paper(const std::string& scenario, const ParamOverrides& overrides,
                                                const StochasticGame& g, const Certificate& c) {
  const json& data = published_data();
  if (!data.contains(scenario))
    throw InputError({kPublishedSource, 0, 0, scenario},
                     "no published values for this scenario (only paper-1 and paper-2 have them)");
  const json& sc = data[scenario];
  std::vector<PaperComparison> out;
  SolvedGameComparison solved(scenario, g, c, out);
  solved.values(sc.value("values", json::array()));
  solved.q_cells(sc.value("q", json::array()));
  solved.claims(sc.value("claims", json::array()));
  for (const auto& th : sc.value("thresholds", json::array()))
    out.push_back(compare_threshold(scenario, overrides, th));
  for (const auto& th : sc.value("play_thresholds", json::array()))
    out.push_back(compare_play_threshold(scenario, overrides, th));
  return out;
}

}  // namespace nashgrid
