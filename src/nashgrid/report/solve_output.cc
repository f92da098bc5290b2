#include "nashgrid/report/solve_output.h"

#include <fmt/format.h>

#include <cmath>

#include "nashgrid/equilibrium/nplayer_pure.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {
namespace {

std::string num(double v) { return fmt::format("{}", v == 0 ? 0.0 : v); }
std::string num(const Rational& v) { return to_string(v); }
nlohmann::json jnum(double v) { return v == 0 ? 0.0 : v; }
nlohmann::json jnum(const Rational& v) { return to_string(v); }

template <class T>
void add_profiles(const std::vector<Equilibrium<T>>& eqs, SolveRendering& out) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : eqs) {
    std::string line = "NE";
    nlohmann::json strategies = nlohmann::json::array();
    for (const auto& s : e.strategies) {
      nlohmann::json js = nlohmann::json::array();
      for (const auto& v : s) {
        line += "," + num(v);
        js.push_back(jnum(v));
      }
      strategies.push_back(js);
    }
    nlohmann::json payoffs = nlohmann::json::array();
    for (const auto& v : e.payoffs) payoffs.push_back(jnum(v));
    out.text += line + "\n";
    list.push_back({{"strategies", strategies}, {"payoffs", payoffs}});
  }
  out.json["equilibria"] = list;
}

// Games read from a file (exact numbers) are solved exactly by the two-player methods even
// without --exact, and the results rounded once to the nearest double: correct to the last
// digit, unlike a floating-point solve.
void add_exact_or_rounded(const std::vector<Equilibrium<Rational>>& eqs, bool exact, SolveRendering& out) {
  if (exact)
    add_profiles(eqs, out);
  else
    add_profiles(nearest_doubles(eqs), out);
}

// The pure equilibria, written straight from their profiles: the lines and JSON of
// add_profiles(pure_equilibria(g)) without a dense strategy vector per equilibrium (on a
// 100000 x 2 game each is 100,002 numbers: 1.3 GB and 9 s for 92 equilibria).
void add_pure_profiles(const NormalFormGame<Rational>& g, const std::vector<std::size_t>& profiles,
                       const SolveRenderOptions& how, SolveRendering& out) {
  nlohmann::json list = nlohmann::json::array();
  for (const std::size_t k : profiles) {
    const auto a = g.profile(k);
    std::string line = "NE";
    nlohmann::json strategies = nlohmann::json::array(), payoffs = nlohmann::json::array();
    for (int p = 0; p < g.num_players(); ++p) {
      line.reserve(line.size() + 2 * static_cast<std::size_t>(g.num_actions(p)));
      nlohmann::json js = nlohmann::json::array();
      for (int b = 0; b < g.num_actions(p); ++b) {
        line += b == a[p] ? ",1" : ",0";
        if (how.json)
          js.push_back(how.exact ? nlohmann::json(b == a[p] ? "1" : "0")
                                 : nlohmann::json(b == a[p] ? 1.0 : 0.0));
      }
      if (how.json) {
        strategies.push_back(std::move(js));
        payoffs.push_back(how.exact ? jnum(g.payoff(k, p)) : jnum(nearest_double(g.payoff(k, p))));
      }
    }
    out.text += line + "\n";
    if (how.json) list.push_back({{"strategies", std::move(strategies)}, {"payoffs", std::move(payoffs)}});
  }
  out.json["equilibria"] = std::move(list);
}

// An upper bound on q as a double (q's nearest double, or the next one up).
double double_above(const Rational& q) {
  double d = nearest_double(q);
  if (rational_from_double(d) < q) d = std::nextafter(d, INFINITY);
  return d;
}

// What is exactly true of a profile found in doubles: an exact rational equilibrium, or exact
// bounds on every player's regret (an epsilon-equilibrium); JSON "certificate".
void add_certificate(const NplayerCertificate& c, bool exact_output, SolveRendering& out) {
  nlohmann::json j;
  nlohmann::json profile = nlohmann::json::array(), bound = nlohmann::json::array();
  for (const auto& sp : c.profile) {
    nlohmann::json js = nlohmann::json::array();
    for (const auto& v : sp) js.push_back(to_string(v));
    profile.push_back(js);
  }
  if (c.exact) {
    std::string line = "# certificate: exact equilibrium NE";
    for (const auto& sp : c.profile)
      for (const auto& v : sp) line += "," + to_string(v);
    out.text += line + " (zero regret in exact arithmetic)\n";
    j = {{"kind", "exact"}, {"profile", profile}};
  } else {
    std::string line = "# certificate: epsilon-equilibrium, regret of each player at most";
    nlohmann::json bd = nlohmann::json::array();
    for (std::size_t p = 0; p < c.regret_bound.size(); ++p) {
      line += (p ? ", " : " ") + fmt::format("{:.3g}", double_above(c.regret_bound[p]));
      bound.push_back(to_string(c.regret_bound[p]));
      bd.push_back(double_above(c.regret_bound[p]));
    }
    out.text += line + " (exact, for the printed " + (exact_output ? "rationals" : "doubles as rationals") +
                " scaled to sum to 1)\n";
    j = {{"kind", "epsilon"}, {"profile", profile}, {"regret_bound", bound}, {"regret_bound_double", bd}};
  }
  out.json["certificate"] = j;
}

// With a bound given, JSON says whether the list is complete; a list cut short by one says so
// in every format. `what` names what the method counts, `key` its JSON name; `found` is the
// number of equilibria found (simpdiv, which looks for one, says it found none instead).
void mark_bounded(const SolveResult& r, const SolveRenderOptions& how, const char* what, const char* key,
                  std::size_t found, SolveRendering& out) {
  if (r.bounded) out.json["complete"] = !r.stopped.has_value();
  if (!r.stopped) return;
  std::string stopped_by, bound;
  switch (*r.stopped) {
    case EnumerationStopped::kTimeLimit:
      stopped_by = "--time-limit";
      bound = fmt::format("--time-limit {}", how.time_limit);
      break;
    case EnumerationStopped::kMaxPivots:
      stopped_by = "--max-pivots";
      bound = fmt::format("--max-pivots {}", how.max_pivots);
      break;
    case EnumerationStopped::kSupportProfileLimit:
      stopped_by = "support-profile-limit";
      bound = "the search's limit of support profiles";
      break;
    default:
      stopped_by = "--max-vertices";
      bound = fmt::format("--max-vertices {}", how.max_vertices);
  }
  std::string tail = fmt::format("; the {} equilibria found are only part of the list", found);
  if (std::string(key) == "pivots")
    tail = fmt::format(" ({} runs of the homotopy); no equilibrium found", r.restarts) +
           (std::isfinite(r.smallest_regret)
                ? fmt::format(" (the best profile's largest regret is {:.3g})", r.smallest_regret)
                : std::string(" (no run ended)"));
  out.incomplete = fmt::format("incomplete: stopped by {} after {} {}{}", bound, r.steps, what, tail);
  out.text += "# " + out.incomplete + "\n";
  out.json["stopped_by"] = stopped_by;
  out.json[key] = r.steps;
}

// Support enumeration finds every equilibrium of a nondegenerate game only.
void mark_degenerate(const SolveResult& r, SolveRendering& out) {
  if (!r.degenerate.value_or(false)) return;
  const std::string why =
      "the game is degenerate (a strategy has more pure best responses than it plays actions), and "
      "support enumeration finds only equilibria whose two supports have the same size and determine "
      "them: the list may be incomplete (--method all lists every extreme equilibrium)";
  out.text += "# may be incomplete: " + why + "\n";
  out.json["degenerate"] = true;
  out.json["may_be_incomplete"] = true;
  out.notes.push_back(why);
}

void add_distribution(SolveMethod method, const SolveResult& r, SolveRendering& out) {
  std::string line = method == SolveMethod::kCorrelated ? "CE" : "CCE";
  nlohmann::json jd = nlohmann::json::array(), ju = nlohmann::json::array();
  for (double v : r.distribution) {
    line += "," + num(v);
    jd.push_back(jnum(v));
  }
  for (double v : r.distribution_payoffs) ju.push_back(jnum(v));
  out.text += line + "\n";
  out.json["distributions"] = nlohmann::json::array({{{"distribution", jd}, {"payoffs", ju}}});
}

}  // namespace

SolveRendering render_solution(const NormalFormGame<Rational>& g, SolveMethod method, const SolveResult& r,
                               const SolveRenderOptions& how) {
  SolveRendering out;
  switch (method) {
    case SolveMethod::kLemkeHowson:
      add_exact_or_rounded(r.exact, how.exact, out);
      break;
    case SolveMethod::kAllExtreme:
      add_exact_or_rounded(r.exact, how.exact, out);
      mark_bounded(r, how, "bases", "bases_visited", r.exact.size(), out);
      break;
    case SolveMethod::kSupport:
      if (g.num_players() == 2) {
        add_exact_or_rounded(r.exact, how.exact, out);
        mark_bounded(r, how, "pairs of supports", "support_pairs_checked", r.exact.size(), out);
        mark_degenerate(r, out);
      } else {
        add_profiles(r.floating, out);
        mark_bounded(r, how, "support profiles", "support_profiles_checked", r.floating.size(), out);
      }
      break;
    case SolveMethod::kSimplicial:
      if (how.exact)
        add_profiles(r.exact, out);
      else
        add_profiles(r.floating, out);
      if (r.certificate) add_certificate(*r.certificate, how.exact, out);
      out.json["restarts"] = r.restarts;
      out.json["pivots"] = r.pivots;
      mark_bounded(r, how, "pivots", "pivots", r.exact.size(), out);
      break;
    case SolveMethod::kPure:
      add_pure_profiles(g, r.pure_profiles, how, out);
      break;
    case SolveMethod::kMinimax:
      add_profiles(r.floating, out);
      out.json["value"] = *r.value;
      break;
    case SolveMethod::kCorrelated:
    case SolveMethod::kCoarseCorrelated:
      add_distribution(method, r, out);
      break;
  }
  if (r.may_be_incomplete)
    out.notes.push_back(
        "the support search for more than two players may miss equilibria; the list may be incomplete");
  return out;
}

}  // namespace nashgrid
