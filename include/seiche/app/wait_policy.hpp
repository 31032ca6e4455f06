#pragma once
/// \file
/// \brief OpenMP's wait policy (docs/cli.md, "Sharing the cores"). libgomp reads
/// OMP_WAIT_POLICY once, when it is loaded, before `main`; its default spins at every barrier,
/// which makes Seiche's threads fight any other work on the cores. So `main` first calls
/// `choose_wait_policy`: when the user did not set OMP_WAIT_POLICY, it sets it to `passive` and
/// re-executes the binary (/proc/self/exe, the same arguments) so that libgomp reads it; a
/// user's setting is kept. The re-executed process carries a marker variable, so it never
/// re-executes again.
#include <string>

namespace seiche::app {

/// The variable the re-executed process finds set (and removes from its environment).
inline constexpr const char* kWaitPolicyMarker = "SEICHE_SET_OMP_WAIT_POLICY";

/// Returns when the policy is settled: set by the user, set by a re-execution of this
/// process, or left to OpenMP because re-executing failed. Otherwise does not return.
void choose_wait_policy(char** argv);

/// Which policy is in effect and why, for run.log: "OpenMP wait policy: passive (set by seiche:
/// OMP_WAIT_POLICY was not set)".
std::string wait_policy_note();

}  // namespace seiche::app
