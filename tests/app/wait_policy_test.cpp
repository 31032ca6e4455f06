// The OpenMP wait policy (wait_policy.hpp): without OMP_WAIT_POLICY, seiche re-executes itself
// once with it set to passive, and libgomp (OMP_DISPLAY_ENV=verbose prints what it read when it
// loads: passive means a spin count of 0) runs with it; a user's setting is kept and seiche does
// not re-execute; the marker of a re-executed process stops any further re-execution. run.log
// says which policy is in effect and why.
#include <gtest/gtest.h>

#include <vector>

#include "seiche_command.hpp"

namespace seiche::app_test {
namespace {

const std::string kOscillator =
    std::string("'") + SEICHE_SOURCE_DIR + "/tests/time/cases/oscillator.xml'";

/// The GOMP_SPINCOUNT values libgomp displayed, one per process that loaded it.
std::vector<std::string> spin_counts(const std::string& err) {
  std::vector<std::string> counts;
  const std::string key = "GOMP_SPINCOUNT = '";
  for (std::size_t at = err.find(key); at != std::string::npos; at = err.find(key, at + 1)) {
    const std::size_t begin = at + key.size();
    counts.push_back(err.substr(begin, err.find('\'', begin) - begin));
  }
  return counts;
}

TEST(WaitPolicy, UnsetBecomesPassiveByOneReexecution) {
  const std::string where = scratch("wait_unset");
  const Outcome run = run_seiche(where, "env -u OMP_WAIT_POLICY OMP_DISPLAY_ENV=verbose",
                                 "run " + kOscillator + " -o out --max-steps 1 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::string> counts = spin_counts(run.err);
  ASSERT_EQ(counts.size(), 2u) << "libgomp should load twice (one re-execution):\n" << run.err;
  EXPECT_NE(counts[0], "0") << run.err;  // the first process: OpenMP's default spinning
  EXPECT_EQ(counts[1], "0") << run.err;  // the re-executed one: passive
  const std::string log = slurp(where + "/out/run.log");
  EXPECT_NE(log.find("OpenMP wait policy: passive (set by seiche"), std::string::npos) << log;
}

TEST(WaitPolicy, TheUsersSettingIsKept) {
  for (const std::string policy : {"active", "passive"}) {
    const std::string where = scratch("wait_" + policy);
    const Outcome run =
        run_seiche(where, "env OMP_WAIT_POLICY=" + policy + " OMP_DISPLAY_ENV=verbose",
                   "run " + kOscillator + " -o out --max-steps 1 --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::vector<std::string> counts = spin_counts(run.err);
    ASSERT_EQ(counts.size(), 1u) << "no re-execution expected:\n" << run.err;
    if (policy == "passive") EXPECT_EQ(counts[0], "0") << run.err;
    else EXPECT_NE(counts[0], "0") << run.err;
    const std::string log = slurp(where + "/out/run.log");
    EXPECT_NE(log.find("OpenMP wait policy: " + policy + " (OMP_WAIT_POLICY set by the user)"),
              std::string::npos)
        << log;
  }
}

TEST(WaitPolicy, AReexecutedProcessNeverReexecutesAgain) {
  const std::string where = scratch("wait_marker");
  const Outcome run = run_seiche(
      where, "env -u OMP_WAIT_POLICY SEICHE_SET_OMP_WAIT_POLICY=1 OMP_DISPLAY_ENV=verbose",
      "run " + kOscillator + " -o out --max-steps 1 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(spin_counts(run.err).size(), 1u) << run.err;
  const std::string log = slurp(where + "/out/run.log");
  EXPECT_NE(log.find("OpenMP wait policy: OpenMP's default"), std::string::npos) << log;
}

}  // namespace
}  // namespace seiche::app_test
