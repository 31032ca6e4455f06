#include "seiche/core/model.hpp"

namespace seiche {

int component_count(FieldType type, int dimension) {
  switch (type) {
    case FieldType::Scalar: return 1;
    case FieldType::Vector: return dimension;
    case FieldType::Tensor: return dimension * dimension;
  }
  return 1;
}

std::string component_name(FieldType type, int dimension, int component) {
  static const char axes[] = "xyz";
  switch (type) {
    case FieldType::Scalar: return "";
    case FieldType::Vector: return std::string(1, axes[component]);
    case FieldType::Tensor:
      return std::string{axes[component / dimension], axes[component % dimension]};
  }
  return "";
}

const char* field_type_name(FieldType type) {
  switch (type) {
    case FieldType::Scalar: return "scalar";
    case FieldType::Vector: return "vector";
    case FieldType::Tensor: return "tensor";
  }
  return "?";
}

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

const DataFunctionDecl* Model::find_data_function(const std::string& name) const {
  for (const DataFunctionDecl& function : data_functions)
    if (function.name == name) return &function;
  return nullptr;
}

}  // namespace seiche
