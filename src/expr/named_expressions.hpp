#pragma once
/// \file
/// \brief Named expressions (a model's <input>s, a group's <let>s): a name that stands for an expression. Before
/// the semantic check, every use of the name in a tree is replaced by a copy of the named
/// expression's tree, so a named expression means exactly what its text would mean written in
/// parentheses at the place of use, and compiles to the same code. Inside a pair term,
/// `name_i` and `name_j` evaluate it at the particle or at the neighbour: every field (and `x`)
/// in the copy takes that subscript. Positions in a copy are those of the use, so an error the
/// expression has only at that place points at the name.
#include <map>
#include <string>

#include "ast.hpp"
#include "sema.hpp"

namespace seiche::expr {

class NamedExpressions {
 public:
  /// Adds `name` for `tree` (whose own uses of earlier names are already replaced); a null
  /// tree marks a name whose expression had errors (uses are then skipped silently).
  void add(const std::string& name, NodePointer tree);
  bool has(const std::string& name) const { return trees_.count(name) > 0; }
  /// Forgets `name` (a group's <let> at the end of its group).
  void remove(const std::string& name) { trees_.erase(name); }

  /// Replaces every use of a name in `root`. Returns false when a use names an expression that
  /// had errors (already reported), so the caller drops the tree without reporting more.
  bool substitute(NodePointer& root, const Symbols& symbols) const;

 private:
  /// The copy of `tree` for a use at `offset`; `subscript` is 0, 'i' or 'j'.
  NodePointer instantiate(const Node& tree, std::size_t offset, char subscript,
                          const Symbols& symbols) const;
  /// Returns the height of the (possibly replaced) subtree; clears `ok` on a use of a bad name.
  int walk(NodePointer& node, const Symbols& symbols, bool& ok) const;
  std::map<std::string, NodePointer> trees_;
};

}  // namespace seiche::expr
