#pragma once
/// \file
/// \brief Struct-of-arrays particle storage: named scalar, vector and tensor fields, in 1, 2 or 3
/// dimensions, for several particle sets, plus temporary ghost (mirror / periodic) particles.
///
/// Layout. Particles of set 0 come first, then set 1, ...: each set is a contiguous range
/// [set_begin(s), set_end(s)). After the real particles come the ghosts [real_count(), size()):
/// images of real particles made by the boundary module, seen only as neighbours (j), never
/// advanced, never written to output. A vector field of the case dimension d is stored as d
/// separate component arrays, a tensor field as d * d (row-major: component a d + b is T[a][b]),
/// so every array is a plain `double*`, and the compiler scalarises.
/// Every particle has a stable 64-bit id that survives reordering.
#include <cstdint>
#include <string>
#include <vector>

#include "seiche/core/model.hpp"

namespace seiche {

using FieldId = int;  ///< index into the store's field table; stable for the store's lifetime

class ParticleStore {
 public:
  explicit ParticleStore(int dimension);

  int dimension() const { return dimension_; }

  // --- fields -----------------------------------------------------------------------------
  /// Adds a field (all components zero for existing particles). Position `x` exists from the start.
  /// Adding a name that exists returns the existing field if the type matches, else -1.
  FieldId add_field(const std::string& name, FieldType type);
  /// -1 when there is no field of that name.
  FieldId find_field(const std::string& name) const;
  const std::string& field_name(FieldId field) const;
  FieldType field_type(FieldId field) const;
  /// 1 for a scalar, dimension() for a vector, dimension()^2 for a tensor (row-major).
  int component_count(FieldId field) const;
  int field_count() const { return static_cast<int>(fields_.size()); }
  FieldId position() const { return 0; }

  double* component(FieldId field, int c) { return fields_[field].components[c].data(); }
  const double* component(FieldId field, int c) const {
    return fields_[field].components[c].data();
  }
  /// The component arrays of a field, for swapping in results computed into fresh arrays.
  std::vector<double>& component_array(FieldId field, int c) {
    return fields_[field].components[c];
  }

  // --- particles and sets -------------------------------------------------------------------
  /// Declares a set; returns its index. Sets are laid out in declaration order.
  int add_set(const std::string& name);
  int set_count() const { return static_cast<int>(sets_.size()); }
  int find_set(const std::string& name) const;
  const std::string& set_name(int set) const { return sets_[set].name; }
  std::size_t set_begin(int set) const { return sets_[set].begin; }
  std::size_t set_end(int set) const { return sets_[set].end; }

  /// Appends `count` particles at the end of set `set`, positions given as count * dimension()
  /// doubles (interleaved x0 y0 x1 y1 ...); other fields zero. Particles of later sets move up to
  /// make room; ghosts are dropped. Returns the index of the first new particle. Ids continue from
  /// the largest id so far.
  std::size_t append_particles(int set, std::size_t count, const double* positions);
  /// The set that particle `index` (real) belongs to.
  int set_of(std::size_t index) const;

  std::size_t real_count() const { return real_count_; }  ///< particles of all sets
  std::size_t size() const { return size_; }              ///< real particles plus ghosts
  std::size_t ghost_count() const { return size_ - real_count_; }
  const std::uint64_t* ids() const { return ids_.data(); }
  /// Writable ids: the boundary module gives each ghost the id of its source particle.
  std::uint64_t* mutable_ids() { return ids_.data(); }

  // --- ghosts -------------------------------------------------------------------------------
  /// Resizes the ghost range to `count` (contents unspecified until written by the boundary
  /// module).
  void resize_ghosts(std::size_t count);

  // --- reordering ---------------------------------------------------------------------------
  /// Applies a permutation of the real particles: new index k holds old particle order[k].
  /// `order` must keep every set within its own range. Ghosts are dropped (rebuild them after).
  /// Returns false (and changes nothing) when `order` is not such a permutation.
  bool permute(const std::vector<std::uint32_t>& order);

  /// Bytes per particle, summed over all fields (for the memory check before allocating).
  std::size_t bytes_per_particle() const;

 private:
  struct Field {
    std::string name;
    FieldType type;
    std::vector<std::vector<double>> components;
  };
  struct Set {
    std::string name;
    std::size_t begin = 0, end = 0;
  };
  void resize_all(std::size_t new_size);
  std::vector<double> scratch_;  ///< reused by permute
  std::vector<std::uint64_t> id_scratch_;  ///< reused by permute
  std::vector<bool> seen_scratch_;         ///< reused by permute's validity check

  int dimension_;
  std::vector<Field> fields_;
  std::vector<Set> sets_;
  std::vector<std::uint64_t> ids_;
  std::size_t real_count_ = 0;
  std::size_t size_ = 0;
  std::uint64_t next_id_ = 0;
};

}  // namespace seiche
