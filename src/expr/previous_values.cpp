/// \file
/// \brief previous(f): binding to the copy fields and the copies themselves
/// (previous_values.hpp).
#include "previous_values.hpp"

namespace seiche::expr {

namespace {

/// A checked Name node that reads `field` (named `text`) at the particle.
void make_field_read(Node& node, int field, ValueType type, const std::string& text) {
  node.kind = Node::Kind::Name;
  node.text = text;
  node.children.clear();
  node.keywords.clear();
  node.height = 1;
  node.type = type;
  node.dependence = kOnI;
  node.resolution = Resolution::Field;
  node.field = field;
}

}  // namespace

int PreviousValues::copy_of(int field) {
  for (const auto& [original, copy] : copies_)
    if (original == field) return copy;
  const int copy = lowering_.add_temporary("previous_" + plan_.fields[field].name, plan_.fields[field].type);
  copies_.emplace_back(field, copy);
  return copy;
}

void PreviousValues::bind(Node& root) {
  for (auto& child : root.children) bind(*child);
  if (root.kind != Node::Kind::Call || root.resolution != Resolution::Previous) return;
  const int field = root.field;
  const std::string text = "previous(" + plan_.fields[field].name + ")";
  const int copy = copy_of(field);
  make_field_read(root, copy, root.type, text);
}

void PreviousValues::copy_fragments(int set, const std::string& group, std::vector<Fragment>& out) const {
  for (const auto& [field, copy] : copies_) {
    const std::string name = plan_.fields[field].name;
    Node read;
    make_field_read(read, field, value_type(plan_.fields[field].type), name);
    lowering_.assign(read, set, copy, "previous(" + name + ") of group '" + group + "' (its copy)", out);
  }
}

}  // namespace seiche::expr
