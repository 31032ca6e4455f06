// <limit>: a case-declared bound on a field (a scalar's value, a vector's norm), checked by the
// time module after every step.
#include <cstdio>

#include "model_builder.hpp"

namespace seiche::case_reader {
namespace {

std::string number_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

void read_limits(const Element* root, CaseContext& context, Model& model) {
  for (const Element* element : children(root, "limit")) {
    FieldLimit limit;
    limit.field = context.word(element, "field");
    limit.where = context.where(element);
    // An empty name has been reported by the structure check (a missing required attribute).
    bool valid = !limit.field.empty() &&
                 check_field_name(limit.field, element, "field", true, context, model);

    const bool has_min = context.present(element, "min");
    const bool has_max = context.present(element, "max");
    if (!has_min && !has_max) {
      context.error(element,
                    "<limit> needs attribute 'min' or 'max' (or both): the bound it "
                    "checks");
      continue;
    }
    if (has_min) {
      limit.min = context.number(element, "min");
      valid = valid && limit.min.has_value();
    }
    if (has_max) {
      limit.max = context.number(element, "max");
      valid = valid && limit.max.has_value();
    }
    if (limit.min && limit.max && !(*limit.min < *limit.max)) {
      context.error_at_attribute(element, "min",
                                 "attribute 'min' of <limit> is " + number_text(*limit.min) +
                                     ", not below its 'max' " + number_text(*limit.max) +
                                     " (no value would be allowed)");
      valid = false;
    }
    const FieldDecl* declared = model.find_field(limit.field);
    const bool is_vector = limit.field == "x" || (declared && declared->type == FieldType::Vector);
    const bool is_tensor = declared && declared->type == FieldType::Tensor;
    if (valid && (is_vector || is_tensor) && limit.max && *limit.max < 0) {
      context.error_at_attribute(element, "max",
                                 "attribute 'max' of <limit> is " + number_text(*limit.max) +
                                     ", but '" + limit.field + "' is a " +
                                     (is_tensor ? "tensor: the limit bounds its Frobenius norm"
                                                : "vector: the limit bounds its norm") +
                                     ", which is never negative");
      valid = false;
    }
    if (valid) model.limits.push_back(std::move(limit));
  }
}

}  // namespace seiche::case_reader
