#include "seiche/exec/data_failure.hpp"

namespace seiche::exec {

void DataFailureLog::record(const Entry& entry) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!first_ || entry.particle < first_->particle) first_ = entry;
}

std::optional<DataFailureLog::Entry> DataFailureLog::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<Entry> entry = first_;
  first_.reset();
  return entry;
}

}  // namespace seiche::exec
