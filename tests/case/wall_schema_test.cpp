// The schema's wall shapes and the wall registry (particles/wall_shapes.hpp) are one list.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "seiche/case/schema.hpp"
#include "seiche/particles/wall_shapes.hpp"

namespace seiche {
namespace {

TEST(WallSchema, EveryRegisteredShapeIsAllowedInsideWall) {
  ASSERT_FALSE(wall_shapes().empty());
  for (const WallShapeEntry& entry : wall_shapes()) {
    const auto* element = case_schema::find_element(entry.element, "wall");
    ASSERT_NE(element, nullptr) << entry.element;
    EXPECT_EQ(element->one_of, "shape") << entry.element;
    EXPECT_EQ(find_wall_shape(entry.kind), &entry);
  }
}

TEST(WallSchema, EveryShapeInsideWallIsRegistered) {
  const std::vector<std::string> children = case_schema::child_names("wall");
  ASSERT_FALSE(children.empty());
  for (const std::string& name : children) {
    const auto& entries = wall_shapes();
    EXPECT_TRUE(std::any_of(entries.begin(), entries.end(),
                            [&](const WallShapeEntry& entry) { return entry.element == name; }))
        << "<" << name << "> is allowed in <wall> but is not in the wall registry";
  }
  EXPECT_EQ(children.size(), wall_shapes().size());
}

TEST(WallSchema, TheWallDescriptionNamesEveryRegisteredShape) {
  const auto* wall = case_schema::find_element("wall", "boundaries");
  ASSERT_NE(wall, nullptr);
  for (const WallShapeEntry& entry : wall_shapes())
    EXPECT_NE(wall->doc.find(entry.summary), std::string_view::npos) << entry.element;
}

}  // namespace
}  // namespace seiche
