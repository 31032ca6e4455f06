// What `seiche check` prints before the plan: the model a case uses, and each parameter's and
// input's value with where it came from (model default, the case, --set).
#include <cstdio>
#include <sstream>

#include "seiche/case/case_reader.hpp"

namespace seiche {
namespace {

std::string origin_text(ValueOrigin origin, const std::string& name, const SourceText& expression) {
  switch (origin) {
    case ValueOrigin::Case: return "case parameter, " + file_and_line(expression.start);
    case ValueOrigin::ModelDefault: return "model default, " + file_and_line(expression.start);
    case ValueOrigin::CaseSet: return "set by the case, " + file_and_line(expression.start);
    case ValueOrigin::CommandLine: return "--set " + name + "=" + expression.text;
  }
  return "";
}

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

/// One line of an expression's text (inputs may span lines).
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return text;
}

}  // namespace

std::string describe_case_values(const Model& model) {
  std::ostringstream out;
  out << "case " << model.file << "\n";
  if (!model.model_source.name.empty())
    out << "model " << model.model_source.name << ": " << model.model_source.file
        << (model.model_source.doc.empty() ? "" : " (" + model.model_source.doc + ")") << "\n";
  std::size_t width = 0;
  for (const Parameter& p : model.parameters) width = std::max(width, p.name.size());
  for (const NamedExpression& input : model.inputs) width = std::max(width, input.name.size());
  if (!model.parameters.empty()) out << "parameters (value; where it comes from):\n";
  for (const Parameter& p : model.parameters) {
    char value[32];
    std::snprintf(value, sizeof value, "%.10g", p.value);
    out << "  " << padded(p.name, width) << " = " << padded(value, 16) << "  "
        << origin_text(p.origin, p.name, p.expression) << "\n";
  }
  if (!model.inputs.empty()) out << "inputs (expression; where it comes from):\n";
  for (const NamedExpression& input : model.inputs)
    out << "  " << padded(input.name, width) << " = " << one_line(input.expression.text) << "  ("
        << origin_text(input.origin, input.name, input.expression) << ")\n";
  return out.str();
}

}  // namespace seiche
