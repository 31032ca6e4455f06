#pragma once
/// \file
/// \brief Where a run's start-up time goes: the phases of CaseHarness::load (reading, compiling,
/// filling, the executor, each initial group with its iteration count), then what `seiche run`
/// does before and after its first step (the initial frame, the first step with its time step,
/// the checkpoint), each timed on its own and printed as a table.
///
///     bench_native_cases --startup=lake_ellipse --set=dx=2.47 --startup-out=/tmp/startup
#include <string>

#include "seiche/case/case_reader.hpp"

namespace seiche::bench {

/// Prints the table to stdout; returns 0, or 1 (with the reason on stderr) when the case fails.
int profile_startup(const std::string& case_path, const CaseOverrides& overrides,
                    const std::string& output_directory, int threads);

}  // namespace seiche::bench
