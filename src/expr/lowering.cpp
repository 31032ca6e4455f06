#include "lowering.hpp"

#include "operators.hpp"

namespace seiche::expr {

using plan::OpCode;
using plan::Stage;

int Lowering::add_temporary(const std::string& name, FieldType type) {
  plan::PlanField field;
  field.name = "tmp" + std::to_string(temporaries_++) + "_" + name;
  field.type = type;
  field.role = plan::PlanField::Role::Temporary;
  plan_.fields.push_back(field);
  return static_cast<int>(plan_.fields.size()) - 1;
}

int Lowering::add_slot(const std::string& name) {
  plan_.scalars.push_back(name);
  return static_cast<int>(plan_.scalars.size()) - 1;
}

std::vector<Lowering::Target> Lowering::components_of(int field) const {
  std::vector<Target> targets;
  const int count = component_count(plan_.fields[field].type, symbols_.dimension);
  for (int c = 0; c < count; ++c) targets.emplace_back(field, c);
  return targets;
}

std::vector<Register> Lowering::pair_vector(CodeBuilder& code) {
  std::vector<Register> r;
  for (int c = 0; c < symbols_.dimension; ++c)
    r.push_back(code.subtract(code.load_field(0, c), code.load_field_at_j(0, c)));
  return r;
}

Register Lowering::distance(CodeBuilder& code) {
  const std::vector<Register> r = pair_vector(code);
  Register squared = code.multiply(r[0], r[0]);
  for (int c = 1; c < symbols_.dimension; ++c) squared = code.add(squared, code.multiply(r[c], r[c]));
  return code.op(OpCode::Sqrt, squared);
}

namespace {
bool is_trivial(const Node& node) {
  if (node.kind == Node::Kind::Name || node.kind == Node::Kind::Number) return true;
  return node.kind == Node::Kind::Component && node.children[0]->kind == Node::Kind::Name;
}
FieldType field_type(ValueType type) {
  if (type == ValueType::Tensor) return FieldType::Tensor;
  return type == ValueType::Vector ? FieldType::Vector : FieldType::Scalar;
}
}  // namespace

std::vector<Register> Lowering::lower(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                                      std::vector<Fragment>& out) {
  const int d = symbols_.dimension;
  // Hoisting: a non-trivial subterm of a pair term that reads only particle i is computed once
  // per particle by a pointwise fragment, not once per pair.
  if (mode == Mode::Pair && hoist && node.dependence == kOnI && !is_trivial(node)) {
    const auto targets = into_temporary(node, Mode::Pair, set, "hoisted", "hoisted i-only term", out);
    std::vector<Register> loads;
    for (const auto& [field, component] : targets) loads.push_back(code.load_field(field, component));
    return loads;
  }
  switch (node.kind) {
    case Node::Kind::Number: return {code.constant(node.number)};
    case Node::Kind::Name:
      switch (node.resolution) {
        case Resolution::Constant: return {code.constant(node.number)};
        case Resolution::Time: return {code.load_scalar(plan::kTimeSlot)};
        case Resolution::TimeStep: return {code.load_scalar(plan::kTimeStepSlot)};
        case Resolution::Id: return {code.load_id()};
        case Resolution::PairVector: return pair_vector(code);
        case Resolution::ImageFlag:
        case Resolution::ImageOffset:
        case Resolution::OwnImage: return wall_image(node, code);
        case Resolution::Field:
        case Resolution::FieldAtJ: {
          std::vector<Register> loads;
          for (const auto& [field, component] : components_of(node.field))
            loads.push_back(node.resolution == Resolution::Field ? code.load_field(field, component)
                                                                 : code.load_field_at_j(field, component));
          return loads;
        }
        default: return {code.constant(0.0)};
      }
    case Node::Kind::Component: {
      const std::vector<Register> base = lower(*node.children[0], code, mode, hoist, set, out);
      if (node.type == ValueType::Vector)  // row `component` of a tensor
        return {base.begin() + node.component * d, base.begin() + (node.component + 1) * d};
      return {base[node.component]};
    }
    case Node::Kind::Unary: {
      std::vector<Register> value = lower(*node.children[0], code, mode, hoist, set, out);
      if (node.text == "-")
        for (Register& r : value) r = code.negate(r);
      return value;
    }
    case Node::Kind::Ternary: {
      const Register condition = lower(*node.children[0], code, mode, hoist, set, out)[0];
      // A condition known when the case is compiled (of parameters only, e.g. a model's switch)
      // selects its branch here: the other is not computed at all.
      if (double known = 0; code.is_constant(condition, &known))
        return lower(*node.children[known != 0 ? 1 : 2], code, mode, hoist, set, out);
      const std::vector<Register> then_value = lower(*node.children[1], code, mode, hoist, set, out);
      const std::vector<Register> else_value = lower(*node.children[2], code, mode, hoist, set, out);
      std::vector<Register> value;
      for (std::size_t c = 0; c < then_value.size(); ++c)
        value.push_back(code.op(OpCode::Select, condition, then_value[c], else_value[c]));
      return value;
    }
    case Node::Kind::Binary: {
      const std::vector<Register> left = lower(*node.children[0], code, mode, hoist, set, out);
      const std::vector<Register> right = lower(*node.children[1], code, mode, hoist, set, out);
      std::vector<Register> value;
      if (left.size() == right.size()) {
        for (std::size_t c = 0; c < left.size(); ++c) value.push_back(code.op(node.opcode, left[c], right[c]));
      } else if (left.size() == 1) {  // scalar * vector
        for (Register r : right) value.push_back(code.op(node.opcode, left[0], r));
      } else {  // vector or tensor * scalar, ... / scalar
        for (Register l : left) value.push_back(code.op(node.opcode, l, right[0]));
      }
      return value;
    }
    case Node::Kind::Call: return lower_call(node, code, mode, hoist, set, out);
  }
  return {code.constant(0.0)};
}

std::vector<Register> Lowering::lower_call(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                                           std::vector<Fragment>& out) {
  auto argument = [&](std::size_t k) { return lower(*node.children[k], code, mode, hoist, set, out); };
  switch (node.resolution) {
    case Resolution::Function: {
      if (node.children.size() == 1 && plan::operand_count(node.opcode) == 1)
        return {code.op(node.opcode, argument(0)[0])};
      // atan2, and variadic min / max as a chain with the running value first (as muparser).
      Register running = argument(0)[0];
      if (node.children.size() == 1) return {running};
      for (std::size_t k = 1; k < node.children.size(); ++k) running = code.op(node.opcode, running, argument(k)[0]);
      return {running};
    }
    case Resolution::Average: {
      Register total = argument(0)[0];
      for (std::size_t k = 1; k < node.children.size(); ++k) total = code.add(total, argument(k)[0]);
      return {code.divide(total, code.constant(static_cast<double>(node.children.size())))};
    }
    case Resolution::MakeVector:
    case Resolution::MakeTensor:
    case Resolution::Dot:
    case Resolution::Norm:
    case Resolution::Outer:
    case Resolution::Transpose:
    case Resolution::Determinant:
    case Resolution::Adjugate:
    case Resolution::Inverse:
    case Resolution::Trace: return lower_algebra(node, code, mode, hoist, set, out);
    case Resolution::KernelValue:
    case Resolution::KernelGradient: {
      const Register radius = argument(0)[0];
      const Register r = distance(code);
      if (node.resolution == Resolution::KernelValue)
        return {code.kernel(OpCode::KernelValue, node.kernel, r, radius)};
      const Register factor = code.kernel(OpCode::KernelGradientFactor, node.kernel, r, radius);
      std::vector<Register> gradient;
      for (Register component : pair_vector(code)) gradient.push_back(code.multiply(factor, component));
      return gradient;
    }
    case Resolution::Reduction: return {code.load_scalar(reduction(node, set, out))};
    case Resolution::DataFunction: {
      std::vector<Register> components;
      for (std::size_t k = 0; k < node.children.size(); ++k)
        for (Register r : argument(k)) components.push_back(r);
      return {code.data_call(node.data_function, components)};
    }
    case Resolution::PairSum: {
      std::vector<Register> loads;
      for (const auto& [field, component] : pair_sum(node, set, {}, out))
        loads.push_back(code.load_field(field, component));
      return loads;
    }
    case Resolution::Neighbour: {
      std::vector<Register> sums;
      for (const auto& [field, component] : neighbour_sums(node, set, {}, out))
        sums.push_back(code.load_field(field, component));
      if (node.neighbour_operator->finish) return node.neighbour_operator->finish(code, symbols_.dimension, sums);
      return sums;
    }
    default: break;
  }
  (void)mode;
  (void)hoist;
  return {code.constant(0.0)};
}

std::vector<Lowering::Target> Lowering::pair_sum(const Node& node, int set, std::vector<Target> targets,
                                                 std::vector<Fragment>& out) {
  Fragment fragment;
  fragment.kind = Stage::Kind::Pair;
  fragment.set = set;
  fragment.radius_field = node.radius_field;
  const std::vector<Register> term = lower(*node.children[0], fragment.code, Mode::Pair, true, set, out);
  if (targets.empty()) targets = components_of(add_temporary("sum", field_type(node.type)));
  for (std::size_t c = 0; c < term.size(); ++c)
    fragment.stores.push_back({term[c], targets[c].first, targets[c].second});
  fragment.description = to_string(node) + " -> " + plan_.fields[targets[0].first].name;
  out.push_back(std::move(fragment));
  return targets;
}

std::vector<Lowering::Target> Lowering::neighbour_sums(const Node& node, int set, std::vector<Target> targets,
                                                       std::vector<Fragment>& out) {
  const NeighbourOperator& op = *node.neighbour_operator;
  const Node& operand = *node.children[0];
  // The operand is read at i and at j straight from its field when it is a field or one component
  // of a vector or tensor field: a wall image then gives its own value (images map vector and
  // tensor fields as a whole). Anything else comes from a temporary computed per particle before the pass, which an
  // image copies from its source unreflected.
  std::vector<Target> operand_components;
  const bool field_operand = operand.kind == Node::Kind::Name && operand.resolution == Resolution::Field;
  const bool component_operand = operand.kind == Node::Kind::Component && operand.type == ValueType::Scalar &&
                                 operand.children[0]->kind == Node::Kind::Name &&
                                 operand.children[0]->resolution == Resolution::Field;
  if (field_operand) operand_components = components_of(operand.field);
  if (component_operand) operand_components = {{operand.children[0]->field, operand.component}};
  if (operand_components.empty())
    operand_components = into_temporary(operand, Mode::Pointwise, set, std::string(op.name) + "_operand",
                                        "operand of " + std::string(op.name) + ":", out);
  Fragment fragment;
  fragment.kind = Stage::Kind::Pair;
  fragment.set = set;
  fragment.radius_field = node.radius_field;
  CodeBuilder& code = fragment.code;
  PairOperands pair{code, symbols_.dimension, {}, {}, 0, {}, 0, {}};
  for (const auto& [field, component] : operand_components) {
    pair.at_i.push_back(code.load_field(field, component));
    pair.at_j.push_back(code.load_field_at_j(field, component));
  }
  pair.volume_j = code.load_field_at_j(node.volume_field, 0);
  pair.r_ij = pair_vector(code);
  const Register radius_i = code.load_field(node.radius_field, 0);
  Register radius = radius_i;
  if (node.pair_radius == "j") radius = code.load_field_at_j(node.radius_field, 0);
  if (node.pair_radius == "mean")
    radius = code.multiply(code.constant(0.5), code.add(radius_i, code.load_field_at_j(node.radius_field, 0)));
  if (node.pair_radius == "max")
    radius = code.op(OpCode::Maximum, radius_i, code.load_field_at_j(node.radius_field, 0));
  pair.gradient_factor = code.kernel(OpCode::KernelGradientFactor, node.kernel, distance(code), radius);
  for (Register component : pair.r_ij) pair.kernel_gradient.push_back(code.multiply(pair.gradient_factor, component));
  const std::vector<Register> terms = op.pair_terms(pair);
  if (targets.empty())
    for (std::size_t k = 0; k < terms.size(); ++k) targets.emplace_back(add_temporary(op.name, FieldType::Scalar), 0);
  for (std::size_t k = 0; k < terms.size(); ++k) fragment.stores.push_back({terms[k], targets[k].first, targets[k].second});
  fragment.description = to_string(node) + " = " + op.formula + " (kernel " + kernel_name(node.kernel) +
                         ", radius " + plan_.fields[node.radius_field].name + ", pair " + node.pair_radius + ")";
  out.push_back(std::move(fragment));
  return targets;
}

std::vector<Lowering::Target> Lowering::into_temporary(const Node& node, Mode mode, int set,
                                                       const std::string& name, const std::string& what,
                                                       std::vector<Fragment>& out) {
  const int temporary = add_temporary(name, field_type(node.type));
  Fragment fragment;
  fragment.kind = Stage::Kind::Pointwise;
  fragment.set = set;
  const std::vector<Register> value = lower(node, fragment.code, mode, false, set, out);
  const auto targets = components_of(temporary);
  for (std::size_t c = 0; c < targets.size(); ++c)
    fragment.stores.push_back({value[c], targets[c].first, targets[c].second});
  fragment.description = what + " " + to_string(node) + " -> " + plan_.fields[temporary].name;
  out.push_back(std::move(fragment));
  return targets;
}

int Lowering::reduction(const Node& node, int set, std::vector<Fragment>& out) {
  Fragment fragment;
  fragment.kind = Stage::Kind::Reduction;
  fragment.set = set;
  fragment.reduction = node.reduction;
  fragment.result_register = lower(*node.children[0], fragment.code, Mode::Pointwise, false, set, out)[0];
  fragment.result_slot = add_slot(to_string(node));
  fragment.description = to_string(node) + " -> scalar " + std::to_string(fragment.result_slot);
  out.push_back(std::move(fragment));
  return out.back().result_slot;
}

void Lowering::assign(const Node& expression, int set, int target_field, const std::string& equation,
                      std::vector<Fragment>& out) {
  // An equation that is one neighbour operator alone stores its sums straight into its field.
  const bool direct_sum = expression.kind == Node::Kind::Call && expression.resolution == Resolution::PairSum;
  const bool direct_operator = expression.kind == Node::Kind::Call && expression.resolution == Resolution::Neighbour &&
                               expression.neighbour_operator->finish == nullptr;
  if (direct_sum || direct_operator) {
    if (direct_sum)
      pair_sum(expression, set, components_of(target_field), out);
    else
      neighbour_sums(expression, set, components_of(target_field), out);
    out.back().equation = equation;
    out.back().description = plan_.fields[target_field].name + " = " + out.back().description;
    return;
  }
  Fragment fragment;
  fragment.kind = Stage::Kind::Pointwise;
  fragment.set = set;
  const std::vector<Register> value = lower(expression, fragment.code, Mode::Pointwise, false, set, out);
  const auto targets = components_of(target_field);
  for (std::size_t c = 0; c < targets.size(); ++c)
    fragment.stores.push_back({value[c], targets[c].first, targets[c].second});
  fragment.equation = equation;
  fragment.description = plan_.fields[target_field].name + " = " + to_string(expression);
  out.push_back(std::move(fragment));
}

int Lowering::uniform(const Node& expression, int set, const std::string& label, std::vector<Fragment>& out) {
  if (expression.kind == Node::Kind::Call && expression.resolution == Resolution::Reduction) {
    const int slot = reduction(expression, set, out);
    out.back().always_live = true;
    return slot;
  }
  Fragment fragment;
  fragment.kind = Stage::Kind::Scalar;
  fragment.set = set;
  fragment.result_register = lower(expression, fragment.code, Mode::Uniform, false, set, out)[0];
  fragment.result_slot = add_slot(label);
  fragment.description = label + " = " + to_string(expression);
  fragment.always_live = true;
  out.push_back(std::move(fragment));
  return out.back().result_slot;
}

void Lowering::region_test(const Node& expression, int set, int target_field, std::vector<Fragment>& out) {
  Fragment fragment;
  fragment.kind = Stage::Kind::Pointwise;
  fragment.set = set;
  const Register value = lower(expression, fragment.code, Mode::Pointwise, false, set, out)[0];
  fragment.stores.push_back({fragment.code.op(OpCode::NotEqual, value, fragment.code.constant(0.0)), target_field, 0});
  fragment.description = "region test " + to_string(expression);
  fragment.always_live = true;
  out.push_back(std::move(fragment));
}

}  // namespace seiche::expr
