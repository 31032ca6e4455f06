#pragma once
/// \file
/// \brief Test helper: read a case (file text, optional text replacements, --set overrides),
/// compile it and build a Simulation writing into a fresh scratch folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "seiche/case/case_reader.hpp"
#include "seiche/expr/compiler.hpp"
#include "seiche/time/simulation.hpp"

namespace seiche::test {

inline std::string read_text_file(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// A folder under the build tree, emptied for each use.
inline std::string scratch_folder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(SEICHE_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder.parent_path());
  return folder.string();
}

struct CaseSpec {
  std::string file;  ///< path of the case file
  std::vector<std::pair<std::string, std::string>> replacements;  ///< text edits before reading
  std::vector<std::pair<std::string, std::string>> sets;          ///< --set NAME=VALUE
};

/// Reads and compiles the case; fails the test (and returns nullptr) on any diagnostic error.
inline std::unique_ptr<time::Simulation> make_simulation(const CaseSpec& spec,
                                                         time::RunOptions options) {
  std::string text = read_text_file(spec.file);
  for (const auto& [from, to] : spec.replacements) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "replacement '" << from << "' not found in " << spec.file;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  DiagnosticSink diagnostics;
  CaseOverrides overrides{spec.sets};
  std::optional<Model> model = read_case_text(text, spec.file, overrides, diagnostics);
  std::optional<plan::Plan> plan;
  if (model) plan = expr::compile_model(*model, diagnostics);
  EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.format_all();
  if (!model || !plan) return nullptr;
  options.case_hash = case_hash(text, overrides);
  auto simulation = time::Simulation::create(std::move(*model), std::move(*plan), options, diagnostics);
  EXPECT_TRUE(simulation != nullptr) << diagnostics.format_all();
  return simulation;
}

/// The output folder of make_simulation_from_text(name, ...).
inline std::string scratch_output_folder(const std::string& name) {
  return (std::filesystem::path(SEICHE_BINARY_DIR) / "test_scratch" / name / "out").string();
}

/// Writes `text` as <scratch>/<name>/<name>.xml (the folder emptied first) and makes its
/// simulation, writing into scratch_output_folder(name).
inline std::unique_ptr<time::Simulation> make_simulation_from_text(
    const std::string& name, const std::string& text,
    const std::vector<std::pair<std::string, std::string>>& sets = {}) {
  const std::string folder = scratch_folder(name);
  std::filesystem::create_directories(folder);
  const std::string path = folder + "/" + name + ".xml";
  std::ofstream(path) << text;
  time::RunOptions options;
  options.output_directory = scratch_output_folder(name);
  return make_simulation({path, {}, sets}, options);
}

inline std::string source_path(const std::string& relative) {
  return std::string(SEICHE_SOURCE_DIR) + "/" + relative;
}

}  // namespace seiche::test
