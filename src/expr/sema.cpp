#include "sema.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "operators.hpp"
#include "wall_images.hpp"
#include "tensor_types.hpp"

namespace seiche::expr {

using plan::OpCode;

int Symbols::find_field(const std::string& name) const {
  for (std::size_t k = 0; k < fields.size(); ++k)
    if (fields[k].name == name) return static_cast<int>(k);
  return -1;
}

int Symbols::find_data_function(const std::string& name) const {
  for (std::size_t k = 0; k < data_functions.size(); ++k)
    if (data_functions[k].name == name) return static_cast<int>(k);
  return -1;
}

const std::vector<std::string>& pair_radius_rules() {
  static const std::vector<std::string> rules{"i", "j", "mean", "max"};
  return rules;
}

namespace {

/// muparser 2.3.3's built-in functions (its `sum` is taken by the neighbour sum).
struct PointwiseFunction {
  const char* name;
  int arity;  ///< -1: one or more arguments
  OpCode opcode;
};
constexpr PointwiseFunction kPointwiseFunctions[] = {
    {"sin", 1, OpCode::Sin},     {"cos", 1, OpCode::Cos},     {"tan", 1, OpCode::Tan},
    {"asin", 1, OpCode::Asin},   {"acos", 1, OpCode::Acos},   {"atan", 1, OpCode::Atan},
    {"sinh", 1, OpCode::Sinh},   {"cosh", 1, OpCode::Cosh},   {"tanh", 1, OpCode::Tanh},
    {"asinh", 1, OpCode::Asinh}, {"acosh", 1, OpCode::Acosh}, {"atanh", 1, OpCode::Atanh},
    {"log2", 1, OpCode::Log2},   {"log10", 1, OpCode::Log10}, {"log", 1, OpCode::Log},
    {"ln", 1, OpCode::Log},      {"exp", 1, OpCode::Exp},     {"sqrt", 1, OpCode::Sqrt},
    {"sign", 1, OpCode::Sign},   {"rint", 1, OpCode::Rint},   {"abs", 1, OpCode::Abs},
    {"atan2", 2, OpCode::Atan2}, {"min", -1, OpCode::Minimum}, {"max", -1, OpCode::Maximum},
    {"avg", -1, OpCode::Add},     {"minmod", 2, OpCode::Minmod},
};

struct Reduction {
  const char* name;
  plan::ReductionKind kind;
};
constexpr Reduction kReductions[] = {{"min_all", plan::ReductionKind::Minimum},
                                     {"max_all", plan::ReductionKind::Maximum},
                                     {"sum_all", plan::ReductionKind::Sum},
                                     {"mean_all", plan::ReductionKind::Mean}};

const char* kComponentNames[] = {"x", "y", "z"};

class Checker {
 public:
  Checker(const Symbols& symbols, const SourceText& source, DiagnosticSink& diagnostics)
      : symbols_(symbols), source_(source), diagnostics_(diagnostics) {}

  ValueType check(Node& node, Context context) {
    node.type = check_node(node, context);
    return node.type;
  }

 private:
  ValueType error(std::size_t offset, const std::string& message) {
    diagnostics_.error_at(source_, offset, message);
    return ValueType::Invalid;
  }

  std::vector<std::string> name_candidates(Context context) const {
    std::vector<std::string> names{"x", "id", "t", "dt", "_pi", "_e"};
    for (const auto& [name, value] : symbols_.parameters) names.push_back(name);
    for (const auto& field : symbols_.fields) {
      if (context == Context::PairTerm) {
        names.push_back(field.name + "_i");
        names.push_back(field.name + "_j");
      } else {
        names.push_back(field.name);
      }
    }
    if (context == Context::PairTerm) names.push_back("r_ij");
    if (context == Context::PairTerm)
      for (const std::string& image : wall_image_names()) names.push_back(image);
    return names;
  }

  ValueType check_name(Node& node, Context context) {
    const std::string& name = node.text;
    if (auto parameter = symbols_.parameters.find(name); parameter != symbols_.parameters.end()) {
      node.resolution = Resolution::Constant;
      node.number = parameter->second;
      return ValueType::Scalar;
    }
    if (name == "_pi" || name == "_e") {
      node.resolution = Resolution::Constant;
      node.number = name == "_pi" ? std::numbers::pi : std::numbers::e;
      return ValueType::Scalar;
    }
    if (name == "t" || name == "dt") {
      node.resolution = name == "t" ? Resolution::Time : Resolution::TimeStep;
      return ValueType::Scalar;
    }
    const int field = symbols_.find_field(name);
    if (field >= 0 || name == "id") {
      if (context == Context::PairTerm)
        return error(node.offset, "'" + name + "' inside a pair term must say whose value it is: write " +
                                      name + "_i (the particle) or " + name + "_j (the neighbour)");
      if (context == Context::Uniform)
        return error(node.offset, "'" + name + "' is a per-particle value; here it can only appear "
                                  "inside a global reduction such as max_all(" + name + ")");
      node.dependence = kOnI;
      if (name == "id") {
        node.resolution = Resolution::Id;
        return ValueType::Scalar;
      }
      node.resolution = Resolution::Field;
      node.field = field;
      return symbols_.fields[field].type;
    }
    if (const WallImageName* image = find_wall_image_name(name)) {
      if (context != Context::PairTerm)
        return error(node.offset, "'" + name + "' tells what the neighbour j of a pair is as a wall "
                                  "image, which is only meaningful inside a pair term sum(...)");
      node.resolution = image->resolution;
      node.dependence = image->dependence;
      return image->type;
    }
    // Neighbour subscripts: f_i, f_j, r_ij.
    const bool pair_vector = name == "r_ij";
    const bool subscripted = name.size() > 2 && name[name.size() - 2] == '_' &&
                             (name.back() == 'i' || name.back() == 'j');
    const int base = subscripted ? symbols_.find_field(name.substr(0, name.size() - 2)) : -1;
    if (pair_vector || base >= 0) {
      if (context != Context::PairTerm)
        return error(node.offset, "'" + name + "' has a neighbour subscript, which is only meaningful "
                                  "inside a pair term sum(...)");
      if (pair_vector) {
        node.resolution = Resolution::PairVector;
        node.dependence = kOnPair;
        return ValueType::Vector;
      }
      const bool at_j = name.back() == 'j';
      node.resolution = at_j ? Resolution::FieldAtJ : Resolution::Field;
      node.dependence = at_j ? kOnJ : kOnI;
      node.field = base;
      return symbols_.fields[base].type;
    }
    if (name == "id_i" || name == "id_j")
      return error(node.offset, "the particle id is not available inside a pair term");
    if (const int data = symbols_.find_data_function(name); data >= 0)
      return error(node.offset, "'" + name + "' is " + symbols_.data_functions[data].description +
                                    ": call it as " + name + "(" + argument_names(data) + ")");
    std::string message = "unknown name '" + name + "'";
    const std::string suggestion = closest_match(name, name_candidates(context));
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    if (find_neighbour_operator(name) || name == "sum" || name == "W" || name == "gradW")
      message = "'" + name + "' is an operator: call it as " + name + "(...)";
    return error(node.offset, message);
  }

  bool no_keywords(Node& node) {
    if (node.keywords.empty()) return true;
    error(node.keywords[0].offset, "'" + node.text + "' takes no keyword arguments");
    return false;
  }

  bool arity(Node& node, int expected) {
    const int given = static_cast<int>(node.children.size());
    if (expected >= 0 && given != expected) {
      error(node.offset, "'" + node.text + "' takes " + std::to_string(expected) + " argument" +
                             (expected == 1 ? "" : "s") + ", got " + std::to_string(given));
      return false;
    }
    if (expected < 0 && given == 0) {
      error(node.offset, "'" + node.text + "' needs at least one argument");
      return false;
    }
    return true;
  }

  /// Checks every argument; returns false when one is invalid or not of `wanted` type.
  bool arguments(Node& node, Context context, ValueType wanted) {
    bool ok = true;
    for (auto& child : node.children) {
      const ValueType type = check(*child, context);
      node.dependence |= child->dependence;
      if (type == ValueType::Invalid) {
        ok = false;
      } else if (wanted != ValueType::Invalid && type != wanted) {
        error(child->offset, "'" + node.text + "' expects " + type_name(wanted) + " argument, got " +
                                 type_name(type));
        ok = false;
      }
    }
    return ok;
  }

  /// Resolves a field named by a keyword (radius=, volume=) or by the case's sph defaults.
  int scalar_field(const std::string& name, std::size_t offset, const std::string& role) {
    const int field = symbols_.find_field(name);
    if (field < 0 || symbols_.fields[field].type != ValueType::Scalar) {
      std::string message = role + " field '" + name + "' is not a declared scalar field";
      std::vector<std::string> scalars;
      for (const auto& f : symbols_.fields)
        if (f.type == ValueType::Scalar) scalars.push_back(f.name);
      const std::string suggestion = closest_match(name, scalars);
      if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      error(offset, message);
    }
    return field;
  }

  /// Applies the keyword arguments allowed for `node` (a subset of kernel, radius, pair, volume).
  bool keywords(Node& node, const std::vector<std::string>& allowed) {
    bool ok = true;
    node.kernel = symbols_.kernel;
    node.pair_radius = symbols_.pair_radius;
    std::string radius = symbols_.radius_field, volume = symbols_.volume_field;
    std::size_t radius_offset = node.offset, volume_offset = node.offset;
    for (const KeywordArgument& keyword : node.keywords) {
      bool known = false;
      for (const auto& name : allowed) known = known || name == keyword.name;
      if (!known) {
        error(keyword.offset, "'" + node.text + "' has no keyword '" + keyword.name + "'; allowed: " +
                                  join_alternatives(allowed));
        ok = false;
      } else if (keyword.name == "kernel") {
        if (!find_kernel(keyword.value, node.kernel)) {
          std::vector<std::string> names;
          for (const KernelInfo& info : kernel_registry()) names.push_back(info.name);
          error(keyword.value_offset, "unknown kernel '" + keyword.value + "'; known kernels: " +
                                          join_alternatives(names));
          ok = false;
        }
      } else if (keyword.name == "radius") {
        radius = keyword.value;
        radius_offset = keyword.value_offset;
      } else if (keyword.name == "volume") {
        volume = keyword.value;
        volume_offset = keyword.value_offset;
      } else if (keyword.name == "pair") {
        bool rule = false;
        for (const auto& name : pair_radius_rules()) rule = rule || name == keyword.value;
        if (!rule) {
          error(keyword.value_offset, "unknown pair radius rule '" + keyword.value + "'; allowed: " +
                                          join_alternatives(pair_radius_rules()));
          ok = false;
        }
        node.pair_radius = keyword.value;
      }
    }
    auto wants = [&](const char* name) {
      for (const auto& a : allowed)
        if (a == name) return true;
      return false;
    };
    if (wants("radius")) {
      node.radius_field = scalar_field(radius, radius_offset, "support-radius");
      ok = ok && node.radius_field >= 0;
    }
    if (wants("volume")) {
      node.volume_field = scalar_field(volume, volume_offset, "volume");
      ok = ok && node.volume_field >= 0;
    }
    return ok;
  }

  ValueType check_call(Node& node, Context context) {
    const std::string& name = node.text;
    for (const PointwiseFunction& function : kPointwiseFunctions) {
      if (name != function.name) continue;
      node.resolution = name == std::string("avg") ? Resolution::Average : Resolution::Function;
      node.opcode = function.opcode;
      const bool ok = no_keywords(node) & arity(node, function.arity);
      return ok && arguments(node, context, ValueType::Scalar) ? ValueType::Scalar : ValueType::Invalid;
    }
    for (const Reduction& reduction : kReductions) {
      if (name != reduction.name) continue;
      node.resolution = Resolution::Reduction;
      node.reduction = reduction.kind;
      const bool ok = no_keywords(node) & arity(node, 1);
      // A reduction's argument is evaluated per particle; its result is one number.
      const bool argument_ok = ok && arguments(node, Context::Pointwise, ValueType::Scalar);
      node.dependence = kConstant;
      return argument_ok ? ValueType::Scalar : ValueType::Invalid;
    }
    if (name == "previous") return check_previous(node, context);
    if (const int data = symbols_.find_data_function(name); data >= 0)
      return check_data_call(node, context, data);
    if (const AlgebraFunction* algebra = find_algebra_function(name)) {
      node.resolution = algebra->resolution;
      const bool ok = no_keywords(node) & arity(node, algebra->arity < 0 ? symbols_.dimension : algebra->arity);
      if (!ok || !arguments(node, context, ValueType::Invalid)) return ValueType::Invalid;
      std::vector<ValueType> types;
      for (const auto& child : node.children) types.push_back(child->type);
      return apply(algebra_call_type(*algebra, types), node);
    }
    if (name == "W" || name == "gradW") {
      node.resolution = name == "W" ? Resolution::KernelValue : Resolution::KernelGradient;
      if (context != Context::PairTerm)
        return error(node.offset, "'" + name + "' is the kernel of a pair: it is only allowed inside "
                                  "a pair term sum(...)");
      const bool ok = keywords(node, {"kernel"}) & arity(node, 1);
      const bool argument_ok = ok && arguments(node, context, ValueType::Scalar);
      node.dependence |= kOnPair;
      return argument_ok ? (name == "W" ? ValueType::Scalar : ValueType::Vector) : ValueType::Invalid;
    }
    const NeighbourOperator* neighbour = find_neighbour_operator(name);
    if (name == "sum" || neighbour) {
      if (context == Context::PairTerm)
        return error(node.offset, "neighbour operator '" + name + "' cannot be nested inside a pair term");
      if (context == Context::Uniform)
        return error(node.offset, "neighbour operator '" + name + "' gives a per-particle value; here "
                                  "it can only appear inside a global reduction");
      node.dependence = kOnI;
      if (name == "sum") {
        node.resolution = Resolution::PairSum;
        const bool keywords_ok = keywords(node, {"radius"});
        if (!arity(node, 1)) return ValueType::Invalid;
        const ValueType type = check(*node.children[0], Context::PairTerm);
        return keywords_ok ? type : ValueType::Invalid;
      }
      node.resolution = Resolution::Neighbour;
      node.neighbour_operator = neighbour;
      const bool keywords_ok = keywords(node, {"kernel", "radius", "pair", "volume"});
      if (!arity(node, 1)) return ValueType::Invalid;
      const ValueType type = check(*node.children[0], Context::Pointwise);
      if (type == ValueType::Invalid || !keywords_ok) return ValueType::Invalid;
      const ValueType result = neighbour_result(*neighbour, type);
      if (result == ValueType::Invalid)
        return error(node.children[0]->offset, "'" + name + "' expects " + accepted_arguments(*neighbour) +
                                                   " argument, got " + type_name(type));
      return result;
    }
    std::vector<std::string> names{"sum", "W", "gradW", "previous"};
    for (const auto& f : algebra_functions()) names.push_back(f.name);
    for (const auto& f : kPointwiseFunctions) names.push_back(f.name);
    for (const auto& r : kReductions) names.push_back(r.name);
    for (const NeighbourOperator* op : neighbour_operators()) names.push_back(op->name);
    for (const auto& data : symbols_.data_functions) names.push_back(data.name);
    std::string message = "unknown function '" + name + "'";
    const std::string suggestion = closest_match(name, names);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    return error(node.offset, message);
  }

  /// "x" for a function of a position, "t" for one of a scalar: how a call is written.
  std::string argument_names(int data) const {
    std::string names;
    for (const DataFunction::Argument& argument : symbols_.data_functions[data].arguments)
      names += std::string(names.empty() ? "" : ", ") + (argument.components > 1 ? "x" : "t");
    return names;
  }

  /// A call of a data function: its arguments, each a scalar or a vector of the size it needs,
  /// in any context (a position at j in a pair term: depth_map(x_j)).
  ValueType check_data_call(Node& node, Context context, int data) {
    const auto& symbol = symbols_.data_functions[data];
    node.resolution = Resolution::DataFunction;
    node.data_function = data;
    if (!(no_keywords(node) & arity(node, static_cast<int>(symbol.arguments.size()))))
      return ValueType::Invalid;
    if (!arguments(node, context, ValueType::Invalid)) return ValueType::Invalid;
    for (std::size_t k = 0; k < symbol.arguments.size(); ++k) {
      const DataFunction::Argument& wanted = symbol.arguments[k];
      const Node& given = *node.children[k];
      const bool fits = wanted.components == 1
                            ? given.type == ValueType::Scalar
                            : given.type == ValueType::Vector && wanted.components == symbols_.dimension;
      if (!fits)
        return error(given.offset, "'" + node.text + "' (" + symbol.description + ") expects " +
                                       wanted.what + ", got " + type_name(given.type));
    }
    return ValueType::Scalar;
  }

  /// previous(f): the value of field f when the current iteration of the group began.
  ValueType check_previous(Node& node, Context context) {
    if (!symbols_.in_iterated_group)
      return error(node.offset, "'previous' is the value a field had when the current iteration of "
                                "its group began: it is only available in the equations and the "
                                "<until> of an iterated group");
    if (context == Context::PairTerm)
      return error(node.offset, "'previous' cannot be used inside a pair term; compute it into a "
                                "field first");
    if (context == Context::Uniform)
      return error(node.offset, "'previous(...)' is a per-particle value; here it can only appear "
                                "inside a global reduction such as max_all(abs(R - previous(R)))");
    if (!(no_keywords(node) & arity(node, 1))) return ValueType::Invalid;
    const Node& argument = *node.children[0];
    const int field = argument.kind == Node::Kind::Name ? symbols_.find_field(argument.text) : -1;
    if (field < 0) {
      std::string message = "'previous' takes the name of a field";
      if (argument.kind == Node::Kind::Name && symbols_.parameters.count(argument.text)) {
        message = "'" + argument.text + "' is a parameter, not a field; " + message;
      } else if (argument.kind == Node::Kind::Name) {
        std::vector<std::string> names;
        for (const auto& f : symbols_.fields) names.push_back(f.name);
        message = "'" + argument.text + "' is not a field; " + message;
        const std::string suggestion = closest_match(argument.text, names);
        if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      }
      return error(argument.kind == Node::Kind::Name ? argument.offset : node.offset, message);
    }
    node.resolution = Resolution::Previous;
    node.field = field;
    node.dependence = kOnI;
    return symbols_.fields[field].type;
  }

  /// The result of a type rule, or its error reported at the call or the argument concerned.
  ValueType apply(const TypeRule& rule, const Node& node) {
    if (rule.type != ValueType::Invalid) return rule.type;
    return error(rule.argument < 0 ? node.offset : node.children[rule.argument]->offset, rule.message);
  }

  /// `.x` of a vector (a scalar), `.x` of a tensor (its row x, a vector), `.xy` of a tensor
  /// (T[x][y], a scalar).
  ValueType check_component(Node& node, ValueType base) {
    const std::string& text = node.text;
    int axes[2] = {-1, -1};
    for (std::size_t k = 0; k < text.size() && k < 2; ++k)
      for (int a = 0; a < 3; ++a)
        if (text[k] == kComponentNames[a][0]) axes[k] = a;
    const bool pair = text.size() == 2;
    if (text.size() > 2 || axes[0] < 0 || (pair && axes[1] < 0))
      return error(node.offset + 1, "unknown component '" + text + "'; components are x, y and z" +
                                        (text.size() == 1 ? "" : " (and pairs such as xy of a tensor)"));
    if (base == ValueType::Scalar || (pair && base == ValueType::Vector))
      return error(node.offset, "'." + text + "' takes a component of " + (pair ? "a tensor" : "a vector") +
                                    ", but this is " + type_name(base));
    if (std::max(axes[0], axes[1]) >= symbols_.dimension)
      return error(node.offset + 1, "component '" + text + "' does not exist in " +
                                        std::to_string(symbols_.dimension) + "D");
    node.component = pair ? axes[0] * symbols_.dimension + axes[1] : axes[0];
    return base == ValueType::Tensor && !pair ? ValueType::Vector : ValueType::Scalar;
  }

  ValueType check_node(Node& node, Context context) {
    switch (node.kind) {
      case Node::Kind::Number:
        node.resolution = Resolution::Constant;
        return ValueType::Scalar;
      case Node::Kind::Name: return check_name(node, context);
      case Node::Kind::Call: return check_call(node, context);
      case Node::Kind::Component: {
        const ValueType base = check(*node.children[0], context);
        node.dependence = node.children[0]->dependence;
        if (base == ValueType::Invalid) return base;
        return check_component(node, base);
      }
      case Node::Kind::Unary: {
        const ValueType type = check(*node.children[0], context);
        node.dependence = node.children[0]->dependence;
        node.opcode = OpCode::Negate;
        return type;
      }
      case Node::Kind::Ternary: {
        const ValueType condition = check(*node.children[0], context);
        const ValueType then_type = check(*node.children[1], context);
        const ValueType else_type = check(*node.children[2], context);
        for (auto& child : node.children) node.dependence |= child->dependence;
        if (condition == ValueType::Vector || condition == ValueType::Tensor)
          return error(node.children[0]->offset,
                       std::string("the condition of '?:' must be a scalar, got ") + type_name(condition));
        if (condition == ValueType::Invalid || then_type == ValueType::Invalid ||
            else_type == ValueType::Invalid)
          return ValueType::Invalid;
        if (then_type != else_type)
          return error(node.offset, std::string("the branches of '?:' differ: ") + type_name(then_type) +
                                        " and " + type_name(else_type));
        return then_type;
      }
      case Node::Kind::Binary: return check_binary(node, context);
    }
    return ValueType::Invalid;
  }

  ValueType check_binary(Node& node, Context context) {
    const ValueType left = check(*node.children[0], context);
    const ValueType right = check(*node.children[1], context);
    node.dependence = node.children[0]->dependence | node.children[1]->dependence;
    const std::string& op = node.text;
    static const std::map<std::string, OpCode> opcodes{
        {"+", OpCode::Add},        {"-", OpCode::Subtract},      {"*", OpCode::Multiply},
        {"/", OpCode::Divide},     {"^", OpCode::Power},         {"<", OpCode::Less},
        {"<=", OpCode::LessEqual}, {">", OpCode::Greater},       {">=", OpCode::GreaterEqual},
        {"==", OpCode::Equal},     {"!=", OpCode::NotEqual},     {"&&", OpCode::And},
        {"||", OpCode::Or}};
    node.opcode = opcodes.at(op);
    if (left == ValueType::Invalid || right == ValueType::Invalid) return ValueType::Invalid;
    return apply(binary_operator_type(op, left, right), node);
  }

  const Symbols& symbols_;
  const SourceText& source_;
  DiagnosticSink& diagnostics_;
};

}  // namespace

ValueType check_expression(Node& root, Context context, const Symbols& symbols,
                           const SourceText& source, DiagnosticSink& diagnostics) {
  Checker checker(symbols, source, diagnostics);
  const int errors_before = diagnostics.error_count();
  const ValueType type = checker.check(root, context);
  return diagnostics.error_count() > errors_before ? ValueType::Invalid : type;
}

}  // namespace seiche::expr
