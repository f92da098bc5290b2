#include "nashgrid/learning/learner.h"

#include "nashgrid/core/error.h"
#include "nashgrid/learning/ce_q.h"
#include "nashgrid/learning/foe_q.h"
#include "nashgrid/learning/friend_q.h"
#include "nashgrid/learning/nash_q.h"
#include "nashgrid/learning/own_action_learner.h"
#include "nashgrid/learning/wolf_phc.h"

namespace nashgrid {

namespace {
struct Named {
  Algorithm algorithm;
  const char* name;
};
constexpr Named kNames[] = {
    {Algorithm::kNashQ, "nashq"},          {Algorithm::kIndependentQ, "iql"},
    {Algorithm::kFriendQ, "friend"},       {Algorithm::kFoeQ, "foe"},
    {Algorithm::kCeqUtilitarian, "ceq-u"}, {Algorithm::kCeqEgalitarian, "ceq-e"},
    {Algorithm::kCeqRepublican, "ceq-r"},  {Algorithm::kCeqLibertarian, "ceq-l"},
    {Algorithm::kWolfPhc, "wolf"},
};
}  // namespace

Algorithm parse_algorithm(const std::string& name) {
  for (const auto& n : kNames)
    if (name == n.name) return n.algorithm;
  throw InputError({"", 0, 0, "--algo"},
                   "unknown algorithm '" + name +
                       "' (expected nashq, iql, friend, foe, ceq-u, ceq-e, ceq-r, ceq-l or wolf)");
}

std::string algorithm_name(Algorithm a) {
  for (const auto& n : kNames)
    if (a == n.algorithm) return n.name;
  return "?";
}

std::unique_ptr<Learner> make_learner(const StochasticGame& game, const LearnerOptions& options) {
  switch (options.algorithm) {
    case Algorithm::kNashQ:
      return std::make_unique<NashQLearner>(game, options);
    case Algorithm::kIndependentQ:
      return std::make_unique<IndependentQLearner>(game, options);
    case Algorithm::kFriendQ:
      return std::make_unique<FriendQLearner>(game, options);
    case Algorithm::kFoeQ:
      return std::make_unique<FoeQLearner>(game, options);
    case Algorithm::kCeqUtilitarian:
      return std::make_unique<CeQLearner>(game, options, CeObjective::kUtilitarian);
    case Algorithm::kCeqEgalitarian:
      return std::make_unique<CeQLearner>(game, options, CeObjective::kEgalitarian);
    case Algorithm::kCeqRepublican:
      return std::make_unique<CeQLearner>(game, options, CeObjective::kRepublican);
    case Algorithm::kCeqLibertarian:
      return std::make_unique<CeQLearner>(game, options, CeObjective::kLibertarian);
    case Algorithm::kWolfPhc:
      return std::make_unique<WolfPhcLearner>(game, options);
  }
  throw ModelError("make_learner: unknown algorithm");
}

}  // namespace nashgrid
