// Nash value iteration and the exact certificate shared over K ranks (core/distributed.h): the
// ranks here are K threads of one process (ThreadGroup), each running the whole call with its
// own communicator, as K MPI processes run it. Every rank must end with exactly the result of
// one process (bit for bit), and must have received the other ranks' shares (else nothing
// was shared out and the comparison would prove nothing).
#include "nashgrid/core/distributed.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/sweep.h"
#include "nashgrid/analysis/test_games.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

using Order = NashValueIterationOptions::Order;
using test_games::contest_game;

StochasticGame scenario_game(const std::string& name) {
  return compile(load_scenario(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/" + name + ".yaml"));
}

// Runs f() on K ranks (threads), returning each rank's result and the bytes it received.
template <class R, class F>
std::vector<std::pair<R, std::uint64_t>> on_ranks(int K, F f) {
  ThreadGroup group(K);
  std::vector<std::optional<R>> out(K);
  std::vector<std::uint64_t> bytes(K);
  std::vector<std::thread> threads;
  for (int r = 0; r < K; ++r)
    threads.emplace_back([&, r] {
      ScopedCommunicator use(group.rank(r));
      // A rank that throws would leave the others waiting in a collective: end the test run.
      try {
        out[r].emplace(f());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "rank %d: %s\n", r, e.what());
        std::terminate();
      }
      bytes[r] = group.rank(r).bytes_received();
    });
  for (auto& t : threads) t.join();
  std::vector<std::pair<R, std::uint64_t>> result;
  for (int r = 0; r < K; ++r) result.emplace_back(std::move(*out[r]), bytes[r]);
  return result;
}

bool same_policy(const StochasticGame& g, const StationaryPolicy& a, const StationaryPolicy& b) {
  for (StateId s = 0; s < g.num_states(); ++s) {
    auto x = a.state_strategies(s), y = b.state_strategies(s);
    if (!std::equal(x.begin(), x.end(), y.begin(), y.end())) return false;
  }
  return true;
}

void expect_same_run_on_ranks(const StochasticGame& g, const NashValueIterationOptions& o) {
  const auto one = nash_value_iteration(g, o);
  for (int K : {2, 3}) {
    auto ranks = on_ranks<NashValueIterationResult>(K, [&] { return nash_value_iteration(g, o); });
    for (int r = 0; r < K; ++r) {
      const auto& [x, bytes] = ranks[r];
      const std::string where = "K=" + std::to_string(K) + " rank " + std::to_string(r);
      EXPECT_GT(bytes, 0u) << where;
      EXPECT_EQ(x.outcome, one.outcome) << where;
      EXPECT_EQ(x.iterations, one.iterations) << where;
      EXPECT_EQ(x.residual, one.residual) << where;
      EXPECT_EQ(x.period, one.period) << where;
      EXPECT_EQ(x.oscillating_states, one.oscillating_states) << where;
      EXPECT_TRUE(x.values == one.values) << where;  // bit for bit
      EXPECT_TRUE(x.q == one.q) << where;
      EXPECT_TRUE(same_policy(g, x.policy, one.policy)) << where;
    }
  }
}

TEST(DistributedValueIteration, SameBitsOnEveryRankAsOneProcess) {
  auto g = scenario_game("room-6x6");  // 1,262 states, levels of up to a few hundred
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("first:1");
  o.order = Order::kLevels;
  const auto one = nash_value_iteration(g, o);
  ASSERT_TRUE(one.converged) << one.describe(g);
  expect_same_run_on_ranks(g, o);
  o.keep_q = false;
  o.selection = SelectionRule::parse("welfare");
  expect_same_run_on_ranks(g, o);
}

TEST(DistributedValueIteration, SameOutcomeWhenTheSelectionOscillatesOrTheBudgetEnds) {
  // The oscillation detector hashes every state's selected supports: each rank must fold in
  // the states the others solved.
  auto g = scenario_game("room-5x5");
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("first:0");
  o.order = Order::kLevels;
  o.max_iterations = 400;
  expect_same_run_on_ranks(g, o);
  o.detect_oscillation = false;
  o.max_iterations = 7;
  expect_same_run_on_ranks(g, o);
}

TEST(DistributedValueIteration, ThreeRobots) {
  auto g = scenario_game("warehouse");
  ASSERT_EQ(g.num_players(), 3);
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("first:0");
  o.order = Order::kLevels;
  expect_same_run_on_ranks(g, o);
}

TEST(DistributedCertificate, SameVerdictsAndWorstDeviationOnEveryRank) {
  auto g = scenario_game("room-6x6");
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("welfare");
  o.order = Order::kLevels;
  auto r = nash_value_iteration(g, o);
  ASSERT_TRUE(r.converged);
  ExactPolicy pi = rationalize(g, r.policy);
  // A deliberately wrong profile in some states, so that some gains are positive and the
  // worst one must be found across the ranks' shares.
  for (StateId s = 0; s < g.num_states(); s += 37) {
    if (g.is_terminal(s)) continue;
    auto st = pi.strategy(s, 0);
    for (auto x : st) x = Rational(1, static_cast<long>(st.size()));
  }
  const Certificate one = certify_exact(g, pi);
  ASSERT_EQ(one.status, Certificate::Status::kViolated);
  const Certificate good = certify(g, r.policy);
  ASSERT_TRUE(good.certified());
  for (int K : {2, 3}) {
    auto ranks = on_ranks<Certificate>(K, [&] { return certify_exact(g, pi); });
    auto goods = on_ranks<Certificate>(K, [&] { return certify(g, r.policy); });
    for (int k = 0; k < K; ++k) {
      const auto& [c, bytes] = ranks[k];
      const std::string where = "K=" + std::to_string(K) + " rank " + std::to_string(k);
      EXPECT_GT(bytes, 0u) << where;
      EXPECT_EQ(c.status, one.status) << where;
      EXPECT_EQ(c.max_gain, one.max_gain) << where;
      EXPECT_EQ(c.epsilon, one.epsilon) << where;
      EXPECT_EQ(c.worst_state, one.worst_state) << where;
      EXPECT_EQ(c.worst_player, one.worst_player) << where;
      EXPECT_EQ(c.worst_action, one.worst_action) << where;
      EXPECT_EQ(c.state_ok, one.state_ok) << where;
      EXPECT_EQ(c.values, one.values) << where;
      const auto& gc = goods[k].first;
      EXPECT_EQ(gc.status, good.status) << where;
      EXPECT_EQ(gc.max_gain, good.max_gain) << where;
      EXPECT_EQ(gc.state_ok, good.state_ok) << where;
    }
  }
}

// ---- parameter sweeps: the grid's points shared out ----

std::string hex(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", x);
  return b;
}

// Everything a sweep found, in one string (doubles bit for bit).
std::string dump(const SweepResult& r) {
  std::string s;
  auto strings = [&](const std::vector<std::string>& v) {
    for (const auto& x : v) s += x + ";";
    s += "\n";
  };
  for (const auto& p : r.points) {
    s += to_string(p.value) + (p.certified ? " certified\n" : " not certified\n");
    for (double v : p.start_values) s += hex(v) + " ";
    for (const auto& vs : p.state_values)
      for (double v : vs) s += hex(v) + " ";
    strings(p.equilibrium);
    strings(p.support);
    for (const auto* sets :
         {&p.stage_equilibria, &p.stage_supports, &p.repeated_equilibria, &p.repeated_supports})
      for (const auto& v : *sets) strings(v);
  }
  for (const auto& t : r.thresholds)
    s += t.param + " " + hex(t.value) + " " + (t.exact ? to_string(*t.exact) : "-") + " " + t.state + " " +
         t.before + " " + t.after + " " + t.change + "\n";
  for (const auto* ts : {&r.set_thresholds, &r.repeated_thresholds})
    for (const auto& t : *ts) {
      s += t.param + " " + hex(t.value) + " " + (t.exact ? to_string(*t.exact) : "-") + " " + t.state + " " +
           t.change + "\n";
      strings(t.appeared);
      strings(t.vanished);
    }
  return s;
}

SweepOptions contest_sweep() {
  SweepOptions o;
  o.param = "p";
  o.from = Rational(1, 200);
  o.to = Rational(1, 20);
  o.step = Rational(1, 200);
  return o;
}

TEST(DistributedSweep, SamePointsAndThresholdsOnEveryRankAsOneProcess) {
  const auto make = [](const Rational& p) { return contest_game(p, Rational(99, 100)); };
  const SweepOptions o = contest_sweep();
  const SweepResult one = sweep(make, o);
  ASSERT_EQ(one.points.size(), 10u);
  ASSERT_FALSE(one.thresholds.empty());  // something to locate after the shared grid
  const std::string expected = dump(one);
  for (int K : {2, 3, 4}) {
    auto ranks = on_ranks<std::string>(K, [&] { return dump(sweep(make, o)); });
    for (int r = 0; r < K; ++r) {
      EXPECT_GT(ranks[r].second, 0u) << K << " " << r;
      EXPECT_EQ(ranks[r].first, expected) << K << " " << r;
    }
  }
}

TEST(DistributedSweep, AnErrorAtOnePointIsThrownOnEveryRankAsOneProcessThrowsIt) {
  // The scenario rejects p > 7/200: the 8th point of 10, in the last rank's share, fails; the
  // ranks before it must fail alike (not wait for it), with the same error.
  const auto make = [](const Rational& p) {
    if (p > Rational(7, 200)) throw InputError({"contest.yaml", 3, 5, "p"}, "too large: " + to_string(p));
    return contest_game(p, Rational(99, 100));
  };
  const SweepOptions o = contest_sweep();
  auto attempt = [&]() -> std::string {
    try {
      sweep(make, o);
      return "no error";
    } catch (const InputError& e) {
      return std::string("InputError ") + e.what();
    }
  };
  const std::string one = attempt();
  ASSERT_NE(one.find("too large: 1/25"), std::string::npos) << one;
  for (int K : {2, 3}) {
    auto ranks = on_ranks<std::string>(K, attempt);
    for (int r = 0; r < K; ++r) EXPECT_EQ(ranks[r].first, one) << K << " " << r;
  }
}

TEST(DistributedSweep, ForcedPlayThresholdsOnEveryRankAsOneProcess) {
  const auto make = [](const Rational& p) { return contest_game(p, Rational(99, 100)); };
  const SweepOptions o = contest_sweep();
  auto text = [&] {
    std::string out;
    for (const auto& t : forced_play_thresholds(make, o, "s,s", {"Go", "Go"}))
      out += std::to_string(t.player) + " " + hex(t.value) + " " + (t.exact ? to_string(*t.exact) : "-") +
             " " + t.change + "\n";
    return out;
  };
  const std::string one = text();
  ASSERT_FALSE(one.empty());
  for (int K : {2, 3}) {
    auto ranks = on_ranks<std::string>(K, text);
    for (int r = 0; r < K; ++r) {
      EXPECT_GT(ranks[r].second, 0u);
      EXPECT_EQ(ranks[r].first, one) << K << " " << r;
    }
  }
}

}  // namespace
}  // namespace nashgrid
