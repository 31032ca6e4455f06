/// \file
/// \brief The wall-image terms (wall_images.hpp): their names, and their lowering to loads at j
/// of the Role::WallImage fields (one per quantity, added to the plan when first used, so that a
/// case without these terms compiles to the same plan as before they existed).
#include "wall_images.hpp"

#include "lowering.hpp"

namespace seiche::expr {

namespace {

constexpr WallImageName kWallImageNames[] = {
    {"image_j", Resolution::ImageFlag, ValueType::Scalar, kOnJ},
    {"image_offset_j", Resolution::ImageOffset, ValueType::Vector, kOnJ},
    {"own_image_ij", Resolution::OwnImage, ValueType::Scalar, kOnPair},
};

}  // namespace

const WallImageName* find_wall_image_name(const std::string& name) {
  for (const WallImageName& term : kWallImageNames)
    if (name == term.name) return &term;
  return nullptr;
}

std::vector<std::string> wall_image_names() {
  std::vector<std::string> names;
  for (const WallImageName& term : kWallImageNames) names.push_back(term.name);
  return names;
}

int Lowering::image_field(const char* name, FieldType type) {
  if (const int existing = plan_.find_field(name); existing >= 0) return existing;
  plan::PlanField field;
  field.name = name;
  field.type = type;
  field.role = plan::PlanField::Role::WallImage;
  plan_.fields.push_back(field);
  return static_cast<int>(plan_.fields.size()) - 1;
}

std::vector<Register> Lowering::wall_image(const Node& node, CodeBuilder& code) {
  const int reflected = image_field(plan::kImageReflectedField, FieldType::Scalar);
  switch (node.resolution) {
    case Resolution::ImageFlag: return {code.load_field_at_j(reflected, 0)};
    case Resolution::ImageOffset: {
      const int offset = image_field(plan::kImageOffsetField, FieldType::Vector);
      std::vector<Register> components;
      for (int c = 0; c < symbols_.dimension; ++c) components.push_back(code.load_field_at_j(offset, c));
      return components;
    }
    default: {  // own_image_ij: j is a reflected ghost whose source has i's id
      const int source_id = image_field(plan::kImageSourceIdField, FieldType::Scalar);
      const Register same_source = code.op(plan::OpCode::Equal, code.load_id(), code.load_field_at_j(source_id, 0));
      return {code.op(plan::OpCode::And, code.load_field_at_j(reflected, 0), same_source)};
    }
  }
}

}  // namespace seiche::expr
