#pragma once
/// \file
/// \brief previous(f) in an iterated group (docs/expressions.md): the value field f had when
/// the current iteration of the group began. The compiler keeps the copy itself: a temporary
/// field per f and group, written by a pointwise fragment placed before the group's first
/// equation, so that every previous(f) of the group's equations and <until> reads the copy.
/// The scheduler keeps the copy before every equation that writes f (it reads f, they write it).
#include <string>
#include <utility>
#include <vector>

#include "ast.hpp"
#include "fragment.hpp"
#include "lowering.hpp"

namespace seiche::expr {

class PreviousValues {
 public:
  PreviousValues(Lowering& lowering, const plan::Plan& plan) : lowering_(lowering), plan_(plan) {}

  /// Rewrites every previous(f) in `root` (checked by sema) into a read of f's copy, which is
  /// added as a temporary on first use.
  void bind(Node& root);
  /// Appends the copies `copy = f` to `out` (call before lowering the group's equations).
  void copy_fragments(int set, const std::string& group, std::vector<Fragment>& out) const;

 private:
  int copy_of(int field);

  Lowering& lowering_;
  const plan::Plan& plan_;
  std::vector<std::pair<int, int>> copies_;  ///< (field, its copy), in order of first use
};

}  // namespace seiche::expr
