#pragma once
/// \file
/// \brief How a data function (a raster) that has no value at a particle stops the run. The
/// function returns NaN for that lane; the stage loop records the first such particle in a
/// DataFailureLog (thread-safe: the lowest particle index wins, so the report does not depend
/// on the thread count); after the stage, Executor::run throws DataFunctionFailure with the
/// function's reason. The run turns it into a numerical failure (exit code 3), or, in the
/// initial state, into an invalid case (exit code 2).
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "seiche/core/diagnostics.hpp"

namespace seiche::exec {

class DataFailureLog {
 public:
  /// No particle: a call in a scalar stage (of t alone, say).
  static constexpr std::size_t kNoParticle = std::numeric_limits<std::size_t>::max();
  struct Entry {
    int function = -1;  ///< index into Plan::data_functions
    std::size_t particle = kNoParticle;  ///< store index
    std::array<double, 3> point{0, 0, 0};  ///< the function's argument components
  };
  /// Keeps the entry of the lowest particle index.
  void record(const Entry& entry);
  /// The entry kept, if any, and forgets it.
  std::optional<Entry> take();

 private:
  std::mutex mutex_;
  std::optional<Entry> first_;
};

/// Thrown after a stage in which a data function had no value at a finite point.
class DataFunctionFailure : public std::runtime_error {
 public:
  DataFunctionFailure(const std::string& message, SourceLocation declared_at)
      : std::runtime_error(message), declared_at(std::move(declared_at)) {}
  SourceLocation declared_at;  ///< the <raster> (or other declaration) of the function
};

}  // namespace seiche::exec
