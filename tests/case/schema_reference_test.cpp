// The schema drives the docs: docs/case-format.md's reference section must be exactly what the
// schema generates (regenerate with `seiche_case_reference --update docs/case-format.md`).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "case_test_support.hpp"
#include "seiche/case/schema.hpp"
#include "seiche/particles/kernel.hpp"
#include "seiche/time/integrator.hpp"

namespace seiche::case_test {
namespace {

namespace schema = seiche::case_schema;

/// The allowed words of attribute `attribute` of <element> (inside `parent`).
std::vector<std::string> choices(const char* element, const char* parent, const char* attribute) {
  const schema::ElementSchema* found = schema::find_element(element, parent);
  EXPECT_NE(found, nullptr) << element;
  if (found == nullptr) return {};
  const schema::AttributeSchema* choice = schema::find_attribute(*found, attribute);
  EXPECT_NE(choice, nullptr) << element << " " << attribute;
  if (choice == nullptr) return {};
  return {choice->allowed.begin(), choice->allowed.end()};
}

TEST(CaseSchemaRegistries, TheChoiceListsAreTheRegistries) {
  std::vector<std::string> kernels, integrators;
  for (const KernelInfo& info : kernel_registry()) kernels.push_back(info.name);
  for (const time::IntegratorInfo& info : time::integrator_registry())
    integrators.push_back(info.name);
  EXPECT_EQ(choices("sph", "case", "kernel"), kernels);
  EXPECT_EQ(choices("sph", "model", "kernel"), kernels);
  EXPECT_EQ(choices("integrator", "case", "scheme"), integrators);
  // A registry holds each name once, and none empty.
  for (const auto* list : {&kernels, &integrators}) {
    std::vector<std::string> sorted = *list;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    for (const std::string& name : sorted) EXPECT_FALSE(name.empty());
  }
}

TEST(CaseSchemaReference, DocumentationTableIsUpToDate) {
  std::ifstream in(std::string(SEICHE_SOURCE_DIR) + "/docs/case-format.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::size_t begin = doc.find(schema::reference_begin_marker());
  const std::size_t end = doc.find(schema::reference_end_marker());
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string section =
      doc.substr(begin, end + schema::reference_end_marker().size() + 1 - begin);
  EXPECT_EQ(section, schema::schema_reference_markdown())
      << "run: seiche_case_reference --update docs/case-format.md";
}

TEST(CaseSchemaReference, EveryElementAndAttributeIsDocumented) {
  const std::string reference = schema::schema_reference_markdown();
  for (const schema::ElementSchema& element : schema::elements()) {
    EXPECT_FALSE(element.doc.empty()) << element.name;
    EXPECT_NE(reference.find("| `<" + std::string(element.name) + ">` |"), std::string::npos);
    for (const schema::AttributeSchema& attribute : element.attributes) {
      EXPECT_FALSE(attribute.doc.empty()) << element.name << "." << attribute.name;
      // An optional choice has an allowed default, or none (absent: the reader decides, e.g.
      // <case dimension> comes from the model).
      if (attribute.type == schema::ValueType::Choice && !attribute.required && !attribute.default_value.empty()) {
        bool allowed = false;
        for (std::string_view word : attribute.allowed) allowed = allowed || word == attribute.default_value;
        EXPECT_TRUE(allowed) << element.name << "." << attribute.name << " default not allowed";
      }
    }
  }
}

TEST(CaseSchemaReference, EveryParentIsAnElementOfTheSchema) {
  for (const schema::ElementSchema& element : schema::elements())
    for (std::string_view parent : element.parents) {
      bool known = false;
      for (const schema::ElementSchema& other : schema::elements()) known = known || other.name == parent;
      EXPECT_TRUE(known) << "<" << element.name << "> inside unknown <" << parent << ">";
    }
}

}  // namespace
}  // namespace seiche::case_test
