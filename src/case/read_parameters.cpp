// <parameters>: evaluated in order, each may use the ones above it; --set replaces a parameter's
// text by name. Forward and circular references, unknown names and non-finite values are errors.
// With a model (docs/models.md): the case's own <parameter>s come first, then the model's
// <parameter>s; a <set> gives a model parameter or <input> the case's value, and --set wins over
// both. An <input> is an expression, kept as text for the compiler.
#include <functional>
#include <map>
#include <set>

#include "model_builder.hpp"

namespace seiche::case_reader {
namespace {

struct Declared {
  std::string name;
  const Element* element = nullptr;        ///< the <parameter> or <input> that declares it
  const Element* value_element = nullptr;  ///< whose text is the value: the declaration or a <set>
  std::string text;                        ///< the expression used (the --set value when overridden)
  bool of_model = false;
  bool is_input = false;
  ValueOrigin origin = ValueOrigin::Case;
  std::string override_argument;  ///< "--set NAME=VALUE" as typed, for messages
};

/// The declarations of a <parameters> block: parameters in order, then inputs, one name index.
struct Declarations {
  std::vector<Declared> parameters;
  std::vector<Declared> inputs;
  std::map<std::string, std::pair<bool, std::size_t>> index;  ///< name -> (is input, position)

  Declared* find(const std::string& name) {
    const auto found = index.find(name);
    if (found == index.end()) return nullptr;
    return found->second.first ? &inputs[found->second.second] : &parameters[found->second.second];
  }
  /// The names a <set> may name (`of_model_only`: the model's) or --set may name (every one).
  std::vector<std::string> settable_names(bool of_model_only) const {
    std::vector<std::string> names;
    for (const auto* list : {&parameters, &inputs})
      for (const Declared& d : *list)
        if (d.of_model || !of_model_only) names.push_back(d.name);
    return names;
  }
};

void declare(const Element* element, bool is_input, CaseContext& context, Declarations& declared) {
  const std::string name = context.word(element, "name");
  if (name.empty()) return;  // reported by the structure check
  const std::string invalid = ParameterScope::why_name_is_invalid(name);
  if (!invalid.empty()) {
    context.error_at_attribute(element, "name", std::string("bad ") + (is_input ? "input" : "parameter") +
                                                    " name: " + invalid);
    return;
  }
  const bool of_model = !context.written_in(element, context.map());
  if (is_input && !of_model) {
    context.error(element, "<input> declares a model's input and belongs in a model file; a "
                           "case's own value is a <parameter>");
    return;
  }
  if (Declared* first = declared.find(name)) {
    if (first->of_model == of_model) {
      context.error_at_attribute(element, "name", "duplicate parameter '" + name + "' (the first is on line " +
                                                      std::to_string(context.where(first->element).line) + ")");
      return;
    }
    // The case's own parameters come first: `first` is the case's, `element` the model's.
    context.error_at_attribute(first->element, "name",
                               "'" + name + "' is a parameter of the model (" + file_and_line(context.where(element)) +
                                   "); give it this case's value with <set name=\"" + name +
                                   "\">...</set> (a <parameter> declares a new one)");
    return;
  }
  Declared entry{name, element, element, context.content(element).text, of_model, is_input,
                 of_model ? ValueOrigin::ModelDefault : ValueOrigin::Case, ""};
  auto& list = is_input ? declared.inputs : declared.parameters;
  declared.index[name] = {is_input, list.size()};
  list.push_back(std::move(entry));
}

/// <set name="..."> of a case with a model: the value of a model parameter or input.
void apply_sets(const Element* block, bool has_model, CaseContext& context, Declarations& declared) {
  std::map<std::string, const Element*> first_set;
  for (const Element* set : children(block, "set")) {
    const std::string name = context.word(set, "name");
    if (name.empty()) continue;
    if (!has_model) {
      context.error(set, "<set> gives a model's parameter its value, but this case names no model "
                         "(<case model=\"...\">); declare the case's own values with <parameter>");
      continue;
    }
    if (const auto [existing, inserted] = first_set.emplace(name, set); !inserted) {
      context.error_at_attribute(set, "name", "'" + name + "' is set twice (the first <set> is on line " +
                                                  std::to_string(context.where(existing->second).line) + ")");
      continue;
    }
    Declared* target = declared.find(name);
    if (target && !target->of_model) {
      context.error_at_attribute(set, "name", "'" + name + "' is this case's own parameter (line " +
                                                  std::to_string(context.where(target->element).line) +
                                                  "), not the model's: write its value in its <parameter>");
      continue;
    }
    if (target == nullptr) {
      const std::vector<std::string> names = declared.settable_names(true);
      std::string message = "the model has no parameter or input '" + name + "'";
      const std::string suggestion = closest_match(name, names);
      if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      message += names.empty() ? "" : " (the model's: " + join_alternatives(names) + ")";
      message += "; a new parameter of the case is declared with <parameter name=\"" + name + "\">";
      context.error_at_attribute(set, "name", message);
      continue;
    }
    target->value_element = set;
    target->text = context.content(set).text;
    target->origin = ValueOrigin::CaseSet;
  }
}

/// --set NAME=VALUE: a later one for the same name wins.
void apply_overrides(const CaseOverrides& overrides, bool has_model, CaseContext& context,
                     Declarations& declared) {
  for (const auto& [name, value] : overrides.sets) {
    const std::string argument = "--set " + name + "=" + value;
    Declared* target = declared.find(name);
    if (target == nullptr) {
      const std::vector<std::string> names = declared.settable_names(false);
      std::string message = "unknown parameter '" + name + "' in " + argument;
      const std::string suggestion = closest_match(name, names);
      if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      message += names.empty() ? " (the case has no parameters)"
                               : std::string(" (the ") + (has_model ? "case's and its model's" : "case's") +
                                     " parameters: " + join_alternatives(names) + ")";
      context.diagnostics().error({"command line", 0, 0}, message);
      continue;
    }
    target->text = value;
    target->origin = ValueOrigin::CommandLine;
    target->override_argument = argument;
  }
}

/// A model parameter or input without a default that nothing set.
void check_required(const Declarations& declared, const Model& model, CaseContext& context) {
  for (const auto* list : {&declared.parameters, &declared.inputs})
    for (const Declared& d : *list) {
      if (!d.of_model || d.origin != ValueOrigin::ModelDefault || !d.text.empty()) continue;
      const std::string doc = context.word(d.element, "doc");
      context.diagnostics().error(
          model.model_source.used_at,
          "model " + std::string(d.is_input ? "input '" : "parameter '") + d.name + "' (" +
              file_and_line(context.where(d.element)) + (doc.empty() ? "" : ": " + doc) +
              ") has no default; this case must give it a value: <set name=\"" + d.name +
              "\">...</set>");
    }
}

/// The inputs, with the expression the case (or --set, or the default) gives each.
void record_inputs(const Declarations& declared, CaseContext& context, Model& model) {
  for (const Declared& d : declared.inputs) {
    NamedExpression input;
    input.name = d.name;
    input.origin = d.origin;
    input.doc = context.word(d.element, "doc");
    input.where = context.where(d.element);
    if (d.origin == ValueOrigin::CommandLine) {
      input.expression.text = d.text;
      input.expression.start = {"command line", 1,
                                static_cast<int>(d.override_argument.size() - d.text.size()) + 1};
    } else {
      input.expression = context.expression(d.value_element);
    }
    model.inputs.push_back(std::move(input));
  }
}

/// "a uses b, which uses a" when the parameters starting at `from` lead back to `target`.
std::vector<std::string> cycle_through(const std::vector<Declared>& declared, std::size_t from,
                                       const std::string& target) {
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < declared.size(); ++k) index.emplace(declared[k].name, k);
  std::set<std::size_t> visited;
  std::vector<std::string> path;
  std::function<bool(std::size_t)> reaches = [&](std::size_t k) -> bool {
    if (!visited.insert(k).second) return false;
    path.push_back(declared[k].name);
    for (const std::string& name : identifiers_in(declared[k].text)) {
      if (name == target) return true;
      const auto found = index.find(name);
      if (found != index.end() && reaches(found->second)) return true;
    }
    path.pop_back();
    return false;
  };
  if (reaches(from)) return path;
  return {};
}

}  // namespace

void read_parameters(const Element* root, const CaseOverrides& overrides, CaseContext& context,
                     Model& model) {
  const bool has_model = !model.model_source.name.empty();
  Declarations declarations;
  const Element* block = child(root, "parameters");
  if (block)
    for (const Element* element = block->FirstChildElement(); element; element = element->NextSiblingElement()) {
      const std::string kind = element->Name();
      if (kind == "parameter" || kind == "input") declare(element, kind == "input", context, declarations);
    }
  if (block) apply_sets(block, has_model, context, declarations);
  apply_overrides(overrides, has_model, context, declarations);
  check_required(declarations, model, context);
  record_inputs(declarations, context, model);

  std::vector<Declared>& declared = declarations.parameters;
  std::map<std::string, std::size_t> first_index;
  for (std::size_t k = 0; k < declared.size(); ++k) first_index.emplace(declared[k].name, k);
  for (std::size_t k = 0; k < declared.size(); ++k) {
    Declared& parameter = declared[k];
    if (parameter.text.empty() && parameter.origin == ValueOrigin::ModelDefault) {
      context.parameters().define_failed(parameter.name);  // required and not set: reported
      continue;
    }
    const bool overridden = parameter.origin == ValueOrigin::CommandLine;
    const MappedText case_text = context.content(parameter.value_element);
    const Evaluation evaluation = context.parameters().evaluate(parameter.text);
    if (!evaluation.failure) {
      context.parameters().define(parameter.name, evaluation.value);
      Parameter result;
      result.name = parameter.name;
      result.value = evaluation.value;
      result.overridden = overridden;
      result.origin = parameter.origin;
      result.of_model = parameter.of_model;
      result.doc = context.word(parameter.element, "doc");
      if (overridden) {
        result.expression.text = parameter.text;
        result.expression.start = {"command line", 0, 0};
      } else {
        result.expression = context.source_text(case_text);
      }
      model.parameters.push_back(std::move(result));
      continue;
    }
    context.parameters().define_failed(parameter.name);
    if (evaluation.failure->follows_earlier_error) continue;

    std::string message = evaluation.failure->message;
    const std::string& unknown = evaluation.failure->unknown_name;
    if (unknown == parameter.name) {
      message = "parameter '" + parameter.name + "' uses itself";
    } else if (const auto later = first_index.find(unknown); !unknown.empty() && later != first_index.end()) {
      const std::vector<std::string> cycle = cycle_through(declared, later->second, parameter.name);
      const SourceLocation later_place = context.where(declared[later->second].element);
      const std::string line = later_place.file == context.map().file()
                                   ? "line " + std::to_string(later_place.line)
                                   : file_and_line(later_place);
      if (!cycle.empty()) {
        message = "circular parameter references: '" + parameter.name + "'";
        for (const std::string& step : cycle) message += " uses '" + step + "', which";
        message += " uses '" + parameter.name + "'";
      } else if (!parameter.of_model && declared[later->second].of_model) {
        message = "parameter '" + parameter.name + "' uses the model's parameter '" + unknown + "' (" + line +
                  "); the case's own parameters are evaluated before the model's and may use only "
                  "the case's parameters above them";
      } else {
        message = "parameter '" + parameter.name + "' uses '" + unknown +
                  "', which is defined later (" + line +
                  "); a parameter may use only the parameters above it";
      }
    } else if (const Declared* input = declarations.find(unknown); !unknown.empty() && input && input->is_input) {
      message = "parameter '" + parameter.name + "' uses the input '" + unknown +
                "', an expression of the particles; a parameter is a number";
    } else {
      message = "parameter '" + parameter.name + "': " + message;
    }
    if (overridden) {
      // Point into the command-line argument: "--set NAME=VALUE", the caret under VALUE's offset.
      const std::size_t prefix = parameter.override_argument.size() - parameter.text.size();
      const int column = static_cast<int>(prefix + evaluation.failure->offset) + 1;
      context.diagnostics().error({"command line", 1, column}, message + " (from " +
                                                                    parameter.override_argument + ")",
                                  parameter.override_argument);
    } else {
      std::size_t offset = evaluation.failure->offset;
      if (!unknown.empty()) {
        // muparser points at the name; keep that. Otherwise skip to the first non-blank character.
      } else if (offset == 0) {
        while (offset < case_text.text.size() && std::isspace(static_cast<unsigned char>(case_text.text[offset]))) ++offset;
      }
      context.error_in(case_text, offset, message, parameter.value_element);
    }
  }
}

}  // namespace seiche::case_reader
