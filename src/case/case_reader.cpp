// The reader's entry points: parse the XML, check its structure against the schema, build the
// Model part by part, then check what needs the whole Model (empty particle sets, memory).
#include "seiche/case/case_reader.hpp"

#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "model_builder.hpp"
#include "seiche/case/lattice.hpp"
#include "structure_check.hpp"

namespace seiche {
namespace {

using case_reader::CaseContext;
using case_reader::Element;

std::string shape_label(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::Box: return "<box>";
    case Shape::Kind::Ellipse: return "<ellipse>";
    case Shape::Kind::Polygon: return "<polygon>";
    case Shape::Kind::Region: return "<region>";
  }
  return "shape";
}

/// Errors for particle sets without a single lattice point (only sets whose values are all valid).
void check_sets_not_empty(const Model& model, DiagnosticSink& diagnostics) {
  for (const ParticleSet& set : model.particle_sets) {
    if (!(set.spacing > 0)) continue;
    if (lattice_point_count(set, model.dimension, model.domain_lower, model.domain_upper) == 0) {
      std::ostringstream message;
      message << "particle set '" << set.name << "' is empty: no point of its " << set.lattice
              << " lattice (spacing " << set.spacing << ") lies inside its "
              << shape_label(set.shape.kind);
      diagnostics.error(set.where, message.str());
    }
  }
}

/// tinyxml2's error in words, with the detail it gives (e.g. the element's name).
std::string xml_error_message(const tinyxml2::XMLDocument& document) {
  std::string what;
  switch (document.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the file is empty"; break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      what = "an element that is not closed, or closed by another name's end tag";
      break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      what = "a malformed attribute (a missing quote, or a value without quotes?)";
      break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "a malformed tag"; break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "malformed text"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "an unterminated <![CDATA[ section"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "an unterminated comment"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "a malformed declaration"; break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: what = "an unknown construct"; break;
    default: what = document.ErrorName(); break;
  }
  // ErrorStr() ends with ": DETAIL" after "Line number=N" when tinyxml2 knows more.
  const std::string full = document.ErrorStr() ? document.ErrorStr() : "";
  const std::size_t line_part = full.find("Line number=");
  const std::size_t detail = line_part == std::string::npos ? line_part : full.find(": ", line_part);
  if (detail != std::string::npos) what += " (" + full.substr(detail + 2) + ")";
  return "malformed XML: " + what;
}

}  // namespace

std::optional<std::pair<std::string, std::string>> split_override(const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) return std::nullopt;
  std::string name = assignment.substr(0, equals);
  const std::size_t first = name.find_first_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  name = name.substr(first, name.find_last_not_of(" \t") - first + 1);
  return std::make_pair(name, assignment.substr(equals + 1));
}

std::optional<Model> read_case_text(const std::string& text, const std::string& file_name,
                                    const CaseOverrides& overrides, DiagnosticSink& diagnostics) {
  const int errors_before = diagnostics.error_count();
  tinyxml2::XMLDocument document;
  if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    diagnostics.error({file_name, document.ErrorLineNum(), 0}, xml_error_message(document));
    return std::nullopt;
  }
  const Element* root = document.RootElement();
  if (root == nullptr || std::string(root->Name()) != "case") {
    diagnostics.error({file_name, root ? root->GetLineNum() : 1, 0},
                      std::string("the root element must be <case>, not <") +
                          (root ? root->Name() : "") + ">");
    return std::nullopt;
  }

  const case_reader::XmlSourceMap map(file_name, text);
  CaseContext context(map, document, diagnostics);
  check_structure(root, case_schema::elements().front(), context);

  Model model;
  model.file = file_name;
  model.name = std::filesystem::path(file_name).stem().string();
  const std::string dimension = context.word(root, "dimension");
  if (dimension == "1" || dimension == "2" || dimension == "3") {
    model.dimension = std::stoi(dimension);
  } else {
    return std::nullopt;  // the structure check has said why; nothing below makes sense without it
  }
  context.dimension = model.dimension;

  case_reader::read_parameters(root, overrides, context, model);
  case_reader::read_declarations(root, context, model);
  case_reader::read_particle_sets(root, context, model);
  case_reader::read_boundaries(root, context, model);
  case_reader::read_groups(root, context, model);
  case_reader::read_integrator_and_output(root, context, model);
  case_reader::read_limits(root, context, model);
  if (diagnostics.error_count() > errors_before) return std::nullopt;

  check_sets_not_empty(model, diagnostics);
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  if (!check_particle_memory(model, available_memory_bytes(), diagnostics)) return std::nullopt;
  return model;
}

std::optional<Model> read_case(const std::string& path, const CaseOverrides& overrides,
                               DiagnosticSink& diagnostics) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    std::error_code error;
    const bool exists = std::filesystem::exists(path, error);
    diagnostics.error({path, 0, 0}, exists ? "cannot read the case file" : "no such case file");
    return std::nullopt;
  }
  std::ostringstream text;
  text << file.rdbuf();
  return read_case_text(text.str(), path, overrides, diagnostics);
}

}  // namespace seiche
