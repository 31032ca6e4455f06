/// \file
/// \brief The struct-of-arrays particle store: fields, sets laid out in declaration order, ghosts
/// at the end, and the permutation that keeps every field attached to its particle id.
#include "seiche/particles/particle_store.hpp"

#include <algorithm>

namespace seiche {

ParticleStore::ParticleStore(int dimension) : dimension_(dimension) {
  add_field("x", FieldType::Vector);
}

FieldId ParticleStore::add_field(const std::string& name, FieldType type) {
  const FieldId existing = find_field(name);
  if (existing >= 0) return fields_[existing].type == type ? existing : -1;
  Field field{name, type, {}};
  field.components.assign(seiche::component_count(type, dimension_), std::vector<double>(size_, 0.0));
  fields_.push_back(std::move(field));
  return static_cast<FieldId>(fields_.size() - 1);
}

FieldId ParticleStore::find_field(const std::string& name) const {
  for (std::size_t f = 0; f < fields_.size(); ++f)
    if (fields_[f].name == name) return static_cast<FieldId>(f);
  return -1;
}

const std::string& ParticleStore::field_name(FieldId field) const {
  return fields_[field].name;
}
FieldType ParticleStore::field_type(FieldId field) const {
  return fields_[field].type;
}
int ParticleStore::component_count(FieldId field) const {
  return static_cast<int>(fields_[field].components.size());
}

int ParticleStore::add_set(const std::string& name) {
  sets_.push_back(Set{name, real_count_, real_count_});
  return static_cast<int>(sets_.size() - 1);
}

int ParticleStore::find_set(const std::string& name) const {
  for (std::size_t s = 0; s < sets_.size(); ++s)
    if (sets_[s].name == name) return static_cast<int>(s);
  return -1;
}

int ParticleStore::set_of(std::size_t index) const {
  for (std::size_t s = 0; s < sets_.size(); ++s)
    if (index < sets_[s].end) return static_cast<int>(s);
  return -1;
}

void ParticleStore::resize_all(std::size_t new_size) {
  for (Field& field : fields_)
    for (std::vector<double>& array : field.components) array.resize(new_size, 0.0);
  ids_.resize(new_size, 0);
  size_ = new_size;
}

std::size_t ParticleStore::append_particles(int set, std::size_t count, const double* positions) {
  resize_all(real_count_);  // drop ghosts
  const std::size_t insert_at = sets_[set].end;
  const std::size_t moved = real_count_ - insert_at;  // particles of later sets
  resize_all(real_count_ + count);
  const auto shift_up = [&](auto& array) {
    std::move_backward(array.begin() + insert_at, array.begin() + insert_at + moved,
                       array.begin() + insert_at + moved + count);
    std::fill(array.begin() + insert_at, array.begin() + insert_at + count, 0);
  };
  for (Field& field : fields_)
    for (std::vector<double>& array : field.components) shift_up(array);
  shift_up(ids_);
  for (std::size_t k = 0; k < count; ++k) {
    ids_[insert_at + k] = next_id_++;
    for (int c = 0; c < dimension_; ++c)
      fields_[position()].components[c][insert_at + k] = positions[k * dimension_ + c];
  }
  sets_[set].end += count;
  for (std::size_t s = set + 1; s < sets_.size(); ++s) {
    sets_[s].begin += count;
    sets_[s].end += count;
  }
  real_count_ += count;
  return insert_at;
}

void ParticleStore::resize_ghosts(std::size_t count) {
  resize_all(real_count_ + count);
}

namespace {
/// Particles from which permute copies each component with every thread (the flagship's 4408
/// particles and 50 components: 0.26 ms a sort on one thread, 1.2 ms on two).
constexpr std::ptrdiff_t kParallelPermute = 65536;
}  // namespace

bool ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  if (order.size() != real_count_) return false;
  // Valid when every entry is distinct and stays within its own set's range. The scratch arrays
  // are members, so that a re-sort every k steps allocates (and first-touches) nothing.
  std::vector<bool>& seen = seen_scratch_;
  seen.assign(real_count_, false);
  for (const Set& set : sets_) {
    for (std::size_t k = set.begin; k < set.end; ++k) {
      const std::uint32_t source = order[k];
      if (source < set.begin || source >= set.end || seen[source]) return false;
      seen[source] = true;
    }
  }
  resize_all(real_count_);  // drop ghosts
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(real_count_);
  scratch_.resize(real_count_);
  for (Field& field : fields_) {
    for (std::vector<double>& array : field.components) {
      const double* source = array.data();
      double* target = scratch_.data();
      // One parallel loop per component: worth waking the other threads for large stores only.
#pragma omp parallel for schedule(static) if (count >= kParallelPermute)
      for (std::ptrdiff_t k = 0; k < count; ++k) target[k] = source[order[k]];
      array.swap(scratch_);  // the old array becomes the scratch of the next one
    }
  }
  id_scratch_.resize(real_count_);
  for (std::size_t k = 0; k < real_count_; ++k) id_scratch_[k] = ids_[order[k]];
  ids_.swap(id_scratch_);
  return true;
}

std::size_t ParticleStore::bytes_per_particle() const {
  std::size_t bytes = sizeof(std::uint64_t);
  for (const Field& field : fields_) bytes += field.components.size() * sizeof(double);
  return bytes;
}

}  // namespace seiche
