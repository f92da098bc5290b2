// Three robots end to end through the n-player stage solver: the open 3x3 room of issue 11
// (579 states, up to 64 joint actions a state), which kept `analyze` busy for 19+ minutes
// before the solver of nplayer_solver.h, converges and is certified.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "nashgrid/cli/test_command.h"

namespace {

std::string run(const std::string& args, int& code) {
  auto r = nashgrid::test::run_nashgrid(args);
  code = r.code;
  return r.out;
}

TEST(NplayerCommands, ThreeRobotsInAnOpenRoomAnalyzeAndCertify) {
  const std::string file = std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/room3-3x3.yaml";
  int code = -1;
  EXPECT_NE(run("validate " + file, code).find("3 robots, 579 states"), std::string::npos);
  const auto out = run("analyze " + file + " --format json", code);
  ASSERT_EQ(code, 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["converged"].get<bool>());
  const std::string status = j["certificate"]["status"];
  EXPECT_TRUE(status == "exact" || status == "approximate") << j["certificate"].dump();
  EXPECT_LE(j["nash_conv"].get<double>(), 1e-6);
}

}  // namespace
