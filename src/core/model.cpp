#include "seiche/core/model.hpp"

namespace seiche {

const Parameter* Model::find_parameter(const std::string& name) const {
  for (const Parameter& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

const NamedExpression* Model::find_input(const std::string& name) const {
  for (const NamedExpression& input : inputs)
    if (input.name == name) return &input;
  return nullptr;
}

const FieldDecl* Model::find_field(const std::string& name) const {
  for (const FieldDecl& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace seiche
