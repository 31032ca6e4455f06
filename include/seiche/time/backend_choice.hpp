#pragma once
/// \file
/// \brief Which evaluation backend a run uses (seiche run --backend; docs/cli.md, "Backends").
#include <cstdint>
#include <string>

#include "seiche/core/diagnostics.hpp"
#include "seiche/exec/executor.hpp"

namespace seiche::time {

enum class BackendRequest {
  Auto,      ///< native when the run is long enough to repay the compile, else bytecode
  Bytecode,  ///< the register bytecode (no compiler needed)
  Native,    ///< generated C++; an error when it cannot be built
};

/// The names `--backend` accepts, in the order of the enum.
inline const char* const kBackendNames[] = {"auto", "bytecode", "native"};

/// Auto picks native at this many particle-steps (particles times the steps the run is expected
/// to take) or more: about 20 s of the lake model's pair passes on the bytecode, against a
/// compile of a few seconds the first time a model runs (later runs load it from the cache).
constexpr double kAutoNativeParticleSteps = 2e7;

/// Installs the backend `request` asks for on `executor` (Auto: native when
/// `expected_particle_steps` reaches kAutoNativeParticleSteps). Returns run.log's line about it;
/// with Native and no library, an error in `diagnostics` (Auto falls back to the bytecode and
/// says why in the line).
std::string choose_backend(BackendRequest request, double expected_particle_steps,
                           const plan::Plan& plan, Executor& executor,
                           DiagnosticSink& diagnostics);

}  // namespace seiche::time
