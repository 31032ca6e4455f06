#include "seiche/app/wait_policy.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace seiche::app {
namespace {

enum class Source { NotChosen, User, Seiche, ReexecFailed };
Source source = Source::NotChosen;
std::string failure;  ///< why the re-execution failed

bool is_set(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

}  // namespace

void choose_wait_policy(char** argv) {
  if (is_set(kWaitPolicyMarker)) {  // the re-executed process: never re-execute again
    unsetenv(kWaitPolicyMarker);
    source = is_set("OMP_WAIT_POLICY") ? Source::Seiche : Source::NotChosen;
    return;
  }
  if (is_set("OMP_WAIT_POLICY")) {
    source = Source::User;
    return;
  }
  setenv("OMP_WAIT_POLICY", "passive", 1);
  setenv(kWaitPolicyMarker, "1", 1);
  execv("/proc/self/exe", argv);
  // Still here: run with OpenMP's default, and say so in run.log.
  failure = std::strerror(errno);
  unsetenv("OMP_WAIT_POLICY");
  unsetenv(kWaitPolicyMarker);
  source = Source::ReexecFailed;
}

std::string wait_policy_note() {
  const char* value = std::getenv("OMP_WAIT_POLICY");
  const std::string policy = value != nullptr && *value != '\0' ? value : "";
  switch (source) {
    case Source::User: return "OpenMP wait policy: " + policy + " (OMP_WAIT_POLICY set by the user)";
    case Source::Seiche:
      return "OpenMP wait policy: " + policy +
             " (set by seiche, which re-executed itself: OMP_WAIT_POLICY was not set)";
    case Source::ReexecFailed:
      return "OpenMP wait policy: OpenMP's default (OMP_WAIT_POLICY was not set, and re-executing "
             "/proc/self/exe with it set to passive failed: " + failure + ")";
    case Source::NotChosen: break;
  }
  return "OpenMP wait policy: " + (policy.empty() ? std::string("OpenMP's default") : policy) +
         " (as the environment gave it; seiche did not choose)";
}

}  // namespace seiche::app
