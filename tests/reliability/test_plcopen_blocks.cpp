// Property test of the PLCopen group blocks of plc/ (plcopen_blocks.hpp): seeded random
// Execute / abort / reset sequences against an oracle of the PLCopen rules.
#include <gtest/gtest.h>

#include "campaign.hpp"
#include "harness.hpp"
#include "plcopen_blocks.hpp"

namespace deltaplc::reliability {
namespace {

// The configuration PRG_Motion installs at its first cycle (G_Config), read from a running PLC.
plc::ST_GroupConfig thesis_config() {
  Harness h;
  h.run(2 * kMs);
  return plc::G_Config;
}

TEST(PlcopenBlocks, RandomExecuteAbortResetSequencesFollowTheStateDiagram) {
  const plc::ST_GroupConfig config = thesis_config();
  ASSERT_GT(config.StopTimeMax, 0.0) << "G_Config not installed";
  BlockPropertyResult total;
  for (std::uint32_t seed = 1; seed <= 500; ++seed) {
    const BlockPropertyResult r = run_block_properties(seed, 4000, config);
    EXPECT_EQ(r.violations, 0u) << r.first_violation;
    total.edges += r.edges;
    total.accepted += r.accepted;
    total.refused += r.refused;
    total.done += r.done;
    total.failed += r.failed;
    total.aborted += r.aborted;
    if (r.violations) break;  // one seed's report is enough
  }
  // The walk reaches every outcome often (otherwise it would prove little).
  EXPECT_GT(total.accepted, 10'000u);
  EXPECT_GT(total.refused, 10'000u);
  EXPECT_GT(total.done, 1'000u);
  EXPECT_GT(total.failed, 1'000u);
  EXPECT_GT(total.aborted, 1'000u);
}

// The oracle is not vacuous: outputs that break a rule are caught (a result not held for the call
// after Execute falls; Busy together with Error), with the seed and step to replay it.
TEST(PlcopenBlocks, TheOracleCatchesPlantedDefects) {
  const plc::ST_GroupConfig config = thesis_config();
  const BlockPropertyResult dropped = run_block_properties(3, 3000, config, Defect::DropHeldResult);
  EXPECT_GT(dropped.violations, 0u);
  EXPECT_NE(dropped.first_violation.find("FB_GroupHome"), std::string::npos) << dropped.first_violation;
  const BlockPropertyResult both = run_block_properties(3, 3000, config, Defect::BusyWithError);
  EXPECT_GT(both.violations, 0u);
  EXPECT_NE(both.first_violation.find("seed 3 step"), std::string::npos) << both.first_violation;
  EXPECT_EQ(run_block_properties(3, 3000, config).violations, 0u);  // the real blocks pass the same walk
}

// The campaign's checker is not vacuous either: with every safe-state bound shrunk to zero the
// same short fault run must report the faults as late (and pass with the real bounds).
TEST(Campaign, ASafeStateLaterThanItsBoundIsReported) {
  CampaignOptions o;
  o.faults = true;
  o.duration_ns = 45 * kS;
  o.seed = 3;
  const CampaignResult real = run_campaign(o);
  bool bounded = false;  // at least one fault with a safe-state bound (e-stop, drive fault ...) in the run
  for (const FaultRecord& f : real.faults) bounded = bounded || f.needs_safe_state;
  ASSERT_TRUE(bounded) << "seed gives no bounded fault in 45 s: " << to_string(real.faults.front().kind);
  EXPECT_TRUE(real.ok()) << real.problems.front();
  o.bound_scale = 0.0;
  const CampaignResult strict = run_campaign(o);
  ASSERT_FALSE(strict.ok());
  bool late = false;
  for (const std::string& p : strict.problems) late = late || p.find("> bound") != std::string::npos;
  EXPECT_TRUE(late) << strict.problems.front();
}

}  // namespace
}  // namespace deltaplc::reliability
