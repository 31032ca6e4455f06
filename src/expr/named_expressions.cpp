#include "named_expressions.hpp"

#include <algorithm>

namespace seiche::expr {

void NamedExpressions::add(const std::string& name, NodePointer tree) { trees_[name] = std::move(tree); }

NodePointer NamedExpressions::instantiate(const Node& tree, std::size_t offset, char subscript,
                                          const Symbols& symbols) const {
  auto copy = std::make_unique<Node>();
  copy->kind = tree.kind;
  copy->offset = offset;
  copy->text = tree.text;
  copy->number = tree.number;
  copy->height = tree.height;
  copy->keywords = tree.keywords;
  for (KeywordArgument& keyword : copy->keywords) keyword.offset = keyword.value_offset = offset;
  const bool per_particle_name =
      tree.kind == Node::Kind::Name && (tree.text == "id" || symbols.find_field(tree.text) >= 0);
  if (subscript != 0 && per_particle_name) copy->text += std::string("_") + subscript;
  for (const NodePointer& child : tree.children)
    copy->children.push_back(instantiate(*child, offset, subscript, symbols));
  return copy;
}

int NamedExpressions::walk(NodePointer& node, const Symbols& symbols, bool& ok) const {
  if (node->kind == Node::Kind::Name) {
    std::string name = node->text;
    char subscript = 0;
    if (!trees_.count(name) && name.size() > 2 && name[name.size() - 2] == '_' &&
        (name.back() == 'i' || name.back() == 'j')) {
      subscript = name.back();
      name.resize(name.size() - 2);
    }
    const auto found = trees_.find(name);
    if (found == trees_.end()) return node->height;
    if (!found->second) {
      ok = false;
      return node->height;
    }
    node = instantiate(*found->second, node->offset, subscript, symbols);
    return node->height;
  }
  int height = 0;
  for (NodePointer& child : node->children) height = std::max(height, walk(child, symbols, ok));
  node->height = height + 1;
  return node->height;
}

bool NamedExpressions::substitute(NodePointer& root, const Symbols& symbols) const {
  if (trees_.empty()) return true;
  bool ok = true;
  walk(root, symbols, ok);
  if (root->height > kMaxExpressionHeight) ok = false;
  return ok;
}

}  // namespace seiche::expr
