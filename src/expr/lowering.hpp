#pragma once
/// \file
/// \brief Phase 4a: lowering checked expressions to fragments of scalar register code.
///
/// Vectors and tensors are scalarised (a vector value is `dimension` registers, a tensor
/// `dimension`^2, row-major; lowering_algebra.cpp); parameters and constants
/// fold (CodeBuilder); every neighbour operator becomes pair-sum fragments over a temporary (or
/// straight into the equation's field when the equation is the operator alone); an operator's
/// argument that is not a plain field is first computed into a temporary by a pointwise
/// fragment, so the pair code reads it with LoadField / LoadFieldJ; i-only subterms of a pair term
/// (e.g. rho_i^2) are hoisted into a pointwise fragment; reductions become Reduction fragments
/// whose slot the consumer reads with LoadScalar.
#include <string>
#include <vector>

#include "ast.hpp"
#include "fragment.hpp"
#include "sema.hpp"

namespace seiche::expr {

class Lowering {
 public:
  Lowering(const Symbols& symbols, plan::Plan& plan) : symbols_(symbols), plan_(plan) {}

  /// `target_field = expression` over the particles of `set`, appended to `out` as fragments in
  /// program order; the last one carries `equation` as its label.
  void assign(const Node& expression, int set, int target_field, const std::string& equation,
              std::vector<Fragment>& out);
  /// A uniform (scalar) expression; returns the scalar slot holding its value.
  int uniform(const Node& expression, int set, const std::string& label, std::vector<Fragment>& out);
  /// Per particle: target = (expression != 0), for region tests.
  void region_test(const Node& expression, int set, int target_field, std::vector<Fragment>& out);

  int add_temporary(const std::string& name, FieldType type);
  int add_slot(const std::string& name);

 private:
  enum class Mode { Pointwise, Pair, Uniform };
  std::vector<Register> lower(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                              std::vector<Fragment>& out);
  std::vector<Register> lower_call(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                                   std::vector<Fragment>& out);
  /// vec, tensor, dot, norm, outer, transpose, det, adjugate, inverse, trace (lowering_algebra.cpp).
  std::vector<Register> lower_algebra(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                                      std::vector<Fragment>& out);
  std::vector<Register> lower_dot(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                                  std::vector<Fragment>& out);
  /// Pair sums of `sum(term)` into `targets` (a field per component; temporaries when empty).
  using Target = std::pair<int, int>;  ///< (field, component)
  std::vector<Target> pair_sum(const Node& node, int set, std::vector<Target> targets,
                               std::vector<Fragment>& out);
  /// The sums of a named operator into `targets` (temporaries when empty): one field per term.
  std::vector<Target> neighbour_sums(const Node& node, int set, std::vector<Target> targets,
                                     std::vector<Fragment>& out);
  /// A pointwise fragment computing `node` (lowered in `mode`) per particle of `set` into a new
  /// temporary named after `name`, described as "`what` NODE -> TEMPORARY"; returns the
  /// temporary's components.
  std::vector<Target> into_temporary(const Node& node, Mode mode, int set, const std::string& name,
                                     const std::string& what, std::vector<Fragment>& out);
  int reduction(const Node& node, int set, std::vector<Fragment>& out);
  std::vector<Register> pair_vector(CodeBuilder& code);
  Register distance(CodeBuilder& code);
  std::vector<Target> components_of(int field) const;
  /// image_j, image_offset_j, own_image_ij in a pair term (wall_images.cpp).
  std::vector<Register> wall_image(const Node& node, CodeBuilder& code);
  /// The Role::WallImage field `name`, added to the plan on first use.
  int image_field(const char* name, FieldType type);

  const Symbols& symbols_;
  plan::Plan& plan_;
  int temporaries_ = 0;
};

}  // namespace seiche::expr
