#include "parameter_scope.hpp"

#include <muParser.h>

#include <cctype>
#include <cmath>

#include "seiche/core/diagnostics.hpp"
#include "seiche/core/reserved_names.hpp"

namespace seiche::case_reader {
namespace {

bool is_identifier(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

/// muparser's message without its "at position N" tail (the caret shows the position).
std::string without_position(std::string message) {
  const std::size_t at = message.find(" at position");
  if (at != std::string::npos) message.erase(at);
  const std::size_t found = message.find(" found");
  if (found != std::string::npos) message.erase(found);
  while (!message.empty() && (message.back() == '.' || message.back() == ' ')) message.pop_back();
  if (!message.empty()) message[0] = static_cast<char>(std::tolower(message[0]));
  return message;
}

}  // namespace

void ParameterScope::define(const std::string& name, double value) {
  for (auto& [existing, existing_value] : values_) {
    if (existing == name) {
      existing_value = value;
      return;
    }
  }
  values_.emplace_back(name, value);
}

bool ParameterScope::has(const std::string& name) const {
  for (const auto& entry : values_)
    if (entry.first == name) return true;
  return false;
}

std::vector<std::string> ParameterScope::names() const {
  std::vector<std::string> names;
  for (const auto& entry : values_) names.push_back(entry.first);
  return names;
}

void ParameterScope::define_failed(const std::string& name) {
  define(name, 1.0);  // a placeholder, so that later expressions still parse
  failed_.push_back(name);
}

std::vector<std::string> identifiers_in(const std::string& text) {
  std::vector<std::string> names;
  std::size_t k = 0;
  while (k < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if (std::isdigit(c) || (c == '.' && k + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[k + 1])))) {
      while (k < text.size() && (std::isdigit(static_cast<unsigned char>(text[k])) || text[k] == '.')) ++k;
      if (k < text.size() && (text[k] == 'e' || text[k] == 'E')) {
        ++k;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
      }
    } else if (std::isalpha(c) || c == '_') {
      const std::size_t begin = k;
      while (k < text.size() && (std::isalnum(static_cast<unsigned char>(text[k])) || text[k] == '_')) ++k;
      names.push_back(text.substr(begin, k - begin));
    } else {
      ++k;
    }
  }
  return names;
}

Evaluation ParameterScope::evaluate(const std::string& text) const {
  Evaluation result;
  for (const std::string& name : identifiers_in(text)) {
    for (const std::string& failed : failed_) {
      if (name == failed) {
        result.failure = EvaluationFailure{0, "uses failed parameter '" + name + "'", "", true};
        return result;
      }
    }
  }
  bool blank = true;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  if (blank) {
    result.failure = EvaluationFailure{0, "empty expression", ""};
    return result;
  }
  mu::Parser parser;
  try {
    for (const auto& [name, value] : values_) parser.DefineConst(name, value);
    parser.SetExpr(text);
    result.value = parser.Eval();
    if (parser.GetNumResults() > 1) {
      result.failure = EvaluationFailure{
          0, "one value expected, but the expression has " + std::to_string(parser.GetNumResults()) +
                 " (',' separates values only inside a function call)",
          ""};
      return result;
    }
  } catch (const mu::Parser::exception_type& error) {
    EvaluationFailure failure;
    const int position = error.GetPos();
    failure.offset = position < 0 ? 0 : std::min<std::size_t>(position, text.size());
    const std::string token = error.GetToken();
    if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN && is_identifier(token)) {
      failure.unknown_name = token;
      failure.message = "unknown name '" + token + "'";
      const std::string suggestion = closest_match(token, names());
      if (!suggestion.empty()) failure.message += "; did you mean '" + suggestion + "'?";
    } else if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN && !token.empty() &&
               (std::isdigit(static_cast<unsigned char>(token[0])) || token[0] == '.')) {
      failure.message = "malformed or out-of-range number '" + token + "'";
    } else {
      failure.message = "malformed expression: " + without_position(error.GetMsg());
    }
    result.failure = failure;
    return result;
  }
  if (!std::isfinite(result.value)) {
    result.failure = EvaluationFailure{
        0, std::string("the value is not finite (") + (std::isnan(result.value) ? "nan" : "inf") +
               "; a division by zero, an overflow or a function outside its domain)",
        ""};
  }
  return result;
}

std::string ParameterScope::why_name_is_invalid(const std::string& name) {
  if (!is_identifier(name))
    return "'" + name + "' is not a name (a letter or '_', then letters, digits or '_')";
  if (const std::string reason = reserved_name_reason(name); !reason.empty()) return reason;
  mu::Parser parser;
  if (parser.GetFunDef().count(name) > 0 || parser.GetConst().count(name) > 0)
    return "'" + name + "' is a built-in function or constant of the expression language";
  return "";
}

}  // namespace seiche::case_reader
