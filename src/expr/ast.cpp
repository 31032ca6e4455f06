#include "ast.hpp"

#include <charconv>
#include <sstream>
#include <string_view>

namespace seiche::expr {

const char* type_name(ValueType type) {
  switch (type) {
    case ValueType::Scalar: return "a scalar";
    case ValueType::Vector: return "a vector";
    case ValueType::Tensor: return "a tensor";
    case ValueType::Invalid: return "an invalid value";
  }
  return "?";
}

ValueType value_type(FieldType type) {
  switch (type) {
    case FieldType::Scalar: return ValueType::Scalar;
    case FieldType::Vector: return ValueType::Vector;
    case FieldType::Tensor: return ValueType::Tensor;
  }
  return ValueType::Invalid;
}

std::string to_string(const Node& node) {
  std::ostringstream out;
  switch (node.kind) {
    case Node::Kind::Number: {
      char digits[32];
      const auto end = std::to_chars(digits, digits + sizeof digits, node.number).ptr;  // shortest round trip
      out << std::string_view(digits, end - digits);
      break;
    }
    case Node::Kind::Name: out << node.text; break;
    case Node::Kind::Unary: out << '(' << node.text << to_string(*node.children[0]) << ')'; break;
    case Node::Kind::Binary:
      out << '(' << to_string(*node.children[0]) << ' ' << node.text << ' '
          << to_string(*node.children[1]) << ')';
      break;
    case Node::Kind::Ternary:
      out << '(' << to_string(*node.children[0]) << " ? " << to_string(*node.children[1]) << " : "
          << to_string(*node.children[2]) << ')';
      break;
    case Node::Kind::Component: out << to_string(*node.children[0]) << '.' << node.text; break;
    case Node::Kind::Call: {
      out << node.text << '(';
      bool first = true;
      for (const auto& child : node.children) {
        out << (first ? "" : ", ") << to_string(*child);
        first = false;
      }
      for (const KeywordArgument& keyword : node.keywords) {
        out << (first ? "" : ", ") << keyword.name << '=' << keyword.value;
        first = false;
      }
      out << ')';
      break;
    }
  }
  return out.str();
}

}  // namespace seiche::expr
