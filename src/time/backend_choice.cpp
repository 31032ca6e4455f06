/// \file
/// \brief seiche run --backend (backend_choice.hpp).
#include "seiche/time/backend_choice.hpp"

#include <cstdio>

namespace seiche::time {
namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", seconds);
  return text;
}

/// The compiler's lines joined with "; ", for one line of run.log.
std::string one_line(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at))
    text.replace(at, 1, "; ");
  return text;
}

std::string native_line(const NativeBackendReport& report) {
  const std::string on_bytecode =
      std::to_string(report.bytecode_stages) + " pair and " +
      std::to_string(report.bytecode_pointwise_stages) + " pointwise stages on the bytecode";
  if (report.native_stages == 0)
    return "backend: native, no pair stage to compile (" + on_bytecode + ")";
  std::string line = "backend: native, " + std::to_string(report.native_stages) + " pair and " +
                     std::to_string(report.native_pointwise_stages) + " pointwise stages in " +
                     report.library;
  line += report.from_cache ? " (from the cache)"
                            : " (compiled in " + seconds_text(report.compile_seconds) + ")";
  if (report.hoisted_values > 0)
    line += "; " + std::to_string(report.hoisted_values) +
            (report.hoisted_values == 1 ? " value" : " values") +
            " of the neighbour alone computed once per particle";
  if (report.guarded_summands > 0)
    line += "; " + std::to_string(report.guarded_summands) +
            (report.guarded_summands == 1 ? " summand computed only where its guard holds"
                                          : " summands computed only where their guard holds");
  if (report.bytecode_stages + report.bytecode_pointwise_stages > 0)
    line += "; " + on_bytecode + " (they call a data function)";
  return line;
}

}  // namespace

std::string choose_backend(BackendRequest request, double expected_particle_steps,
                           const plan::Plan& plan, Executor& executor,
                           DiagnosticSink& diagnostics) {
  if (request == BackendRequest::Bytecode) return "backend: bytecode (--backend bytecode)";
  if (request == BackendRequest::Auto && expected_particle_steps < kAutoNativeParticleSteps)
    return "backend: bytecode (auto: a short run, " +
           std::to_string(static_cast<long long>(expected_particle_steps)) +
           " particle-steps expected)";
  NativeBackendReport report;
  std::unique_ptr<Backend> native = make_native_backend(plan, report);
  if (!native) {
    if (request == BackendRequest::Native) {
      diagnostics.error({"command line", 0, 0}, "--backend native: " + report.failure);
      return {};
    }
    return "backend: bytecode (auto: no native backend: " + one_line(report.failure) + ")";
  }
  executor.set_backend(std::move(native));
  return native_line(report);
}

}  // namespace seiche::time
