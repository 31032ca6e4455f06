#include "structure_check.hpp"

#include <cctype>
#include <map>

namespace seiche::case_reader {
namespace {

namespace schema = seiche::case_schema;

std::string label(std::string_view name) {
  std::string result(1, '<');  // appended, not chained: GCC 12 warns falsely on "<" + s + ">"
  result.append(name).append(1, '>');
  return result;
}

/// "<a>, <b> or <c>".
std::string join_labels(const std::vector<std::string>& names) {
  std::string joined;
  for (std::size_t k = 0; k < names.size(); ++k)
    joined += (k == 0 ? "" : (k + 1 == names.size() ? " or " : ", ")) + label(names[k]);
  return joined;
}

bool is_identifier(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates,
                         bool as_elements) {
  const std::string suggestion = closest_match(name, candidates);
  if (suggestion.empty()) return "";
  return "; did you mean " + (as_elements ? label(suggestion) : "'" + suggestion + "'") + "?";
}

void check_attributes(const Element* element, const schema::ElementSchema& element_schema,
                      CaseContext& context) {
  std::vector<std::string> allowed;
  for (const auto& attribute : element_schema.attributes) allowed.emplace_back(attribute.name);
  for (const tinyxml2::XMLAttribute* attribute = element->FirstAttribute(); attribute;
       attribute = attribute->Next()) {
    const std::string name = attribute->Name();
    const schema::AttributeSchema* attribute_schema = schema::find_attribute(element_schema, name);
    if (attribute_schema == nullptr) {
      std::string message = "unknown attribute '" + name + "' of " + label(element->Name()) +
                            did_you_mean(name, allowed, false);
      message += allowed.empty() ? " (it takes no attributes)"
                                 : " (allowed: " + join_alternatives(allowed) + ")";
      context.error_at_attribute(element, name.c_str(), message);
      continue;
    }
    const std::string value = context.word(element, name.c_str());
    const std::string where = "attribute '" + name + "' of " + label(element->Name());
    switch (attribute_schema->type) {
      case schema::ValueType::Choice: {
        std::vector<std::string> words(attribute_schema->allowed.begin(),
                                       attribute_schema->allowed.end());
        bool known = false;
        for (const std::string& word : words) known = known || word == value;
        if (!known)
          context.error_at_attribute(element, name.c_str(),
                                     where + " is '" + value + "'" + did_you_mean(value, words, false) +
                                         " (allowed values: " + join_alternatives(words) + ")");
        break;
      }
      case schema::ValueType::Name:
        if (!is_identifier(value))
          context.error_at_attribute(
              element, name.c_str(),
              where + " is '" + value + "', which is not a name (a letter or '_', then letters, "
                      "digits or '_')");
        break;
      case schema::ValueType::Names:
        for (const std::string& word : context.words(element, name.c_str()))
          if (!is_identifier(word))
            context.error_at_attribute(element, name.c_str(),
                                       where + " lists '" + word + "', which is not a name");
        break;
      default: break;
    }
  }
  for (const auto& attribute : element_schema.attributes) {
    if (attribute.required && element->Attribute(std::string(attribute.name).c_str()) == nullptr)
      context.error(element, label(element->Name()) + " needs attribute '" +
                                 std::string(attribute.name) + "' (" + std::string(attribute.doc) +
                                 ")");
  }
}

/// A model's <parameter> or <input> without text has no default: every case must <set> it.
bool may_be_left_to_the_case(const Element* element) {
  const std::string name = element->Name();
  if (name != "parameter" && name != "input") return false;
  const tinyxml2::XMLNode* block = element->Parent();
  const tinyxml2::XMLNode* root = block ? block->Parent() : nullptr;
  return root && root->ToElement() && std::string(root->ToElement()->Name()) == "model";
}

void check_text(const Element* element, const schema::ElementSchema& element_schema,
                CaseContext& context) {
  if (element_schema.content == schema::Content::Empty) {
    for (const tinyxml2::XMLNode* node = element->FirstChild(); node; node = node->NextSibling()) {
      const tinyxml2::XMLText* text = node->ToText();
      if (text == nullptr || text->Value() == nullptr) continue;
      const std::string value = text->Value();
      if (value.find_first_not_of(" \t\r\n") != std::string::npos) {
        context.error(element, label(element->Name()) + " takes no text (found '" +
                                   value.substr(value.find_first_not_of(" \t\r\n"), 20) + "')");
        break;
      }
    }
  } else if (context.content(element).text.empty() && !may_be_left_to_the_case(element)) {
    context.error(element, label(element->Name()) + " needs " +
                               (element_schema.content == schema::Content::Parameter
                                    ? "a value (a parameter expression)"
                                    : "an expression") +
                               " as its text");
  }
}

void check_children(const Element* element, CaseContext& context) {
  const std::string parent_name = element->Name();
  const std::vector<std::string> allowed = schema::child_names(parent_name);
  std::map<std::string, std::vector<const Element*>> seen;
  std::map<std::string, std::vector<const Element*>> groups;
  for (const Element* c = element->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const schema::ElementSchema* child_schema = schema::find_element(c->Name(), parent_name);
    if (child_schema == nullptr) {
      std::string message = "unknown element " + label(c->Name()) + " in " + label(parent_name) +
                            did_you_mean(c->Name(), allowed, true);
      message += allowed.empty() ? " (it takes no elements)"
                                 : " (allowed: " + join_labels(allowed) + ")";
      context.error(c, message);
      continue;
    }
    seen[c->Name()].push_back(c);
    if (!child_schema->one_of.empty()) groups[std::string(child_schema->one_of)].push_back(c);
    check_structure(c, *child_schema, context);
  }
  std::map<std::string, std::vector<std::string>> group_members;  // names, without brackets
  for (const std::string& name : allowed) {
    const schema::ElementSchema* child_schema = schema::find_element(name, parent_name);
    const auto& found = seen[name];
    if (!child_schema->one_of.empty()) {
      group_members[std::string(child_schema->one_of)].push_back(name);
      continue;
    }
    const bool at_most_once = child_schema->occurs == schema::Occurs::Optional ||
                              child_schema->occurs == schema::Occurs::Once;
    const bool at_least_once = child_schema->occurs == schema::Occurs::Once ||
                               child_schema->occurs == schema::Occurs::OneOrMore;
    if (at_least_once && found.empty())
      context.error(element, label(parent_name) + " needs " +
                                 (child_schema->occurs == schema::Occurs::Once ? "a " : "at least one ") +
                                 label(name) + " (" + std::string(child_schema->doc) + ")");
    if (at_most_once && found.size() > 1)
      context.error(found[1], "duplicate " + label(name) + " in " + label(parent_name) +
                                  " (the first is on line " +
                                  std::to_string(context.where(found[0]).line) + ")");
  }
  for (const auto& [group, members] : group_members) {
    const auto& found = groups[group];
    const std::string list = join_labels(members);
    if (found.empty())
      context.error(element, label(parent_name) + " needs one " + group + ": " + list);
    else if (found.size() > 1)
      context.error(found[1], label(parent_name) + " has more than one " + group + " (" +
                                  label(found[0]->Name()) + " on line " +
                                  std::to_string(context.where(found[0]).line) + "); it takes one of " +
                                  list);
  }
}

}  // namespace

void check_structure(const Element* element, const schema::ElementSchema& element_schema,
                     CaseContext& context) {
  check_attributes(element, element_schema, context);
  check_text(element, element_schema, context);
  check_children(element, context);
}

}  // namespace seiche::case_reader
