#include "seiche/time/run_profile.hpp"

#include <cstdarg>
#include <cstdio>

namespace seiche::time {
namespace {

constexpr int kNameWidth = 38;

std::string printed(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string printed(const char* format, ...) {
  char text[256];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(text, sizeof text, format, arguments);
  va_end(arguments);
  return text;
}

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::Integrator: return "integrator updates";
    case Phase::TimeStepControl: return "time-step control";
    case Phase::Checks: return "state checks, last good state";
    case Phase::Sorting: return "particle sorting";
    case Phase::Output: return "output (frames, checkpoints)";
  }
  return "phase";
}

double share(double seconds, double wall) { return wall > 0.0 ? 100.0 * seconds / wall : 0.0; }

std::string row(const std::string& name, std::uint64_t calls, double seconds, double wall) {
  return printed("  %-*s %10llu %11.4f %7.1f %%\n", kNameWidth, name.c_str(),
                 static_cast<unsigned long long>(calls), seconds, share(seconds, wall));
}

std::string total_row(const std::string& name, double seconds, double wall) {
  return printed("  %-*s %10s %11.4f %7.1f %%\n", kNameWidth, name.c_str(), "", seconds,
                 share(seconds, wall));
}

std::string header(const char* title, const char* extra = "") {
  return printed("%-*s %10s %11s %9s%s\n", kNameWidth + 2, title, "calls", "wall (s)", "share",
                 extra);
}

std::string phase_rows(const RunProfile& profile) {
  const double wall = profile.wall_seconds;
  std::string text = header("phase");
  double covered = 0.0;
  for (const exec::GroupTally& group : profile.work.groups) {
    text += row("group '" + group.name + "'", group.runs, group.seconds, wall);
    covered += group.seconds;
  }
  for (int k = 0; k < kPhases; ++k) {
    const Phase phase = static_cast<Phase>(k);
    const double seconds =
        phase == Phase::Integrator ? profile.integrator_own_seconds() : profile[phase].seconds;
    text += row(phase_name(phase), profile[phase].calls, seconds, wall);
    covered += seconds;
  }
  text += total_row("not timed", wall - covered, wall);
  return text + total_row("run wall", wall, wall);
}

std::string work_rows(const RunProfile& profile) {
  const double wall = profile.wall_seconds;
  std::string text = header("work (wherever it runs)", "   per call (us)");
  double covered = 0.0;
  for (int k = 0; k < exec::kWorkKinds; ++k) {
    const exec::Tally& tally = profile.work.work[k];
    const double per_call = tally.calls > 0 ? 1e6 * tally.seconds / tally.calls : 0.0;
    std::string line = row(exec::work_name(static_cast<exec::Work>(k)), tally.calls,
                           tally.seconds, wall);
    line.pop_back();  // the newline, for the last column
    text += line + printed(" %15.1f\n", per_call);
    covered += tally.seconds;
  }
  text += total_row("outside the stages", wall - covered, wall);
  return text + total_row("run wall", wall, wall);
}

std::string iteration_rows(const RunProfile& profile) {
  std::string text = printed("%-*s %10s %11s %9s %6s %7s\n", kNameWidth + 2, "iterated group",
                             "runs", "iterations", "per run", "max", "capped");
  bool any = false;
  for (const exec::GroupTally& group : profile.work.groups) {
    if (group.max_iterations <= 1) continue;
    any = true;
    const double mean = group.runs > 0 ? static_cast<double>(group.iterations) / group.runs : 0.0;
    text += printed("  %-*s %10llu %11llu %9.2f %6d %7llu\n", kNameWidth, group.name.c_str(),
                    static_cast<unsigned long long>(group.runs),
                    static_cast<unsigned long long>(group.iterations), mean,
                    group.most_iterations, static_cast<unsigned long long>(group.capped));
  }
  return any ? text : "no iterated group\n";
}

}  // namespace

double RunProfile::integrator_own_seconds() const {
  double groups = 0.0;
  for (const exec::GroupTally& group : work.groups) groups += group.seconds;
  const double own = (*this)[Phase::Integrator].seconds - groups;
  return own > 0.0 ? own : 0.0;
}

std::string profile_summary(const RunProfile& profile) {
  std::string text = printed("run: %llu steps in %.3f s wall (%.1f steps/s)",
                             static_cast<unsigned long long>(profile.steps),
                             profile.wall_seconds, profile.steps_per_second());
  if constexpr (!exec::kProfilingCompiled) return text + "; profile hooks compiled out";
  if (profile.work.rows > 0)
    text += printed(", %.1f pairs per particle", profile.work.pairs_per_particle());
  for (const exec::GroupTally& group : profile.work.groups) {
    if (group.max_iterations <= 1 || group.runs == 0) continue;
    text += printed("; group '%s': %.2f iterations per run (%llu in %llu runs, max %d, %llu capped)",
                    group.name.c_str(), static_cast<double>(group.iterations) / group.runs,
                    static_cast<unsigned long long>(group.iterations),
                    static_cast<unsigned long long>(group.runs), group.most_iterations,
                    static_cast<unsigned long long>(group.capped));
  }
  return text + (profile.timed ? "" : "; seiche run --profile shows where the time goes");
}

std::string profile_table(const RunProfile& profile) {
  std::string text = printed(
      "profile: %llu steps in %.4f s wall, %.1f steps/s; %zu particles, %d threads, %.1f pairs "
      "per particle\n\n",
      static_cast<unsigned long long>(profile.steps), profile.wall_seconds,
      profile.steps_per_second(), profile.particles, profile.threads,
      profile.work.pairs_per_particle());
  return text + phase_rows(profile) + "\n" + work_rows(profile) + "\n" + iteration_rows(profile);
}

}  // namespace seiche::time
