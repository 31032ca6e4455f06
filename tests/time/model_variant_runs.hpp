#pragma once
/// \file
/// \brief Test helper for comparing two texts of a lake model bitwise: a shipped case run on a
/// model text of the test's own, and the check that two finished runs hold the same particles
/// with the same values in every field they share.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "case_runner.hpp"

namespace seiche::test {

/// A finished run: its diagnostics.csv and the simulation (its final state).
struct FinishedRun {
  std::string diagnostics;
  std::unique_ptr<time::Simulation> simulation;
};

/// Shipped case `case_name` run to its end on the model text `model` (written to
/// <scratch>/<label>_model/model.xml) with the --set values `sets`, into the scratch run `label`.
inline FinishedRun run_on_model(const std::string& case_name, const std::string& model, const std::string& label,
                                const std::vector<std::pair<std::string, std::string>>& sets) {
  const std::string model_folder = scratch_folder(label + "_model");
  std::filesystem::create_directories(model_folder);
  const std::string model_file = model_folder + "/model.xml";
  std::ofstream(model_file) << model;
  std::string text = read_text_file(source_path("xml_cases/" + case_name + ".xml"));
  const std::string reference = "model=\"shallow_water_2d\"";
  const std::size_t at = text.find(reference);
  EXPECT_NE(at, std::string::npos) << case_name;
  if (at != std::string::npos) text.replace(at, reference.size(), "model=\"" + model_file + "\"");
  FinishedRun finished;
  finished.simulation = make_simulation_from_text(label, text, sets);
  if (!finished.simulation) return finished;
  const time::RunResult result = finished.simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::Finished) << result.message;
  finished.diagnostics = read_text_file(scratch_output_folder(label) + "/diagnostics.csv");
  return finished;
}

/// The same steps (more than `min_steps`), the same diagnostics.csv bytes, and bitwise the same
/// ids, positions and values of every field `b`'s model declares (at least `min_components`
/// components), particle by particle in store order.
inline void expect_same_run(const FinishedRun& a, const FinishedRun& b,
                            std::uint64_t min_steps = 100, int min_components = 10) {
  ASSERT_TRUE(a.simulation && b.simulation);
  EXPECT_GT(b.simulation->step(), min_steps);
  EXPECT_EQ(a.simulation->step(), b.simulation->step());
  ASSERT_FALSE(a.diagnostics.empty());
  EXPECT_EQ(a.diagnostics, b.diagnostics);
  const ParticleStore& sa = a.simulation->store();
  const ParticleStore& sb = b.simulation->store();
  ASSERT_EQ(sa.real_count(), sb.real_count());
  const std::size_t bytes = sa.real_count() * sizeof(double);
  EXPECT_EQ(std::memcmp(sa.ids(), sb.ids(), sa.real_count() * sizeof(std::uint64_t)), 0);
  int compared = 0;
  for (const FieldDecl& field : b.simulation->model().fields) {
    const FieldId fa = a.simulation->field(field.name), fb = b.simulation->field(field.name);
    ASSERT_GE(fa, 0) << field.name;
    for (int c = 0; c < sb.component_count(fb); ++c, ++compared)
      EXPECT_EQ(std::memcmp(sa.component(fa, c), sb.component(fb, c), bytes), 0)
          << "field " << field.name << " component " << c;
  }
  for (int c = 0; c < sb.dimension(); ++c)
    EXPECT_EQ(std::memcmp(sa.component(sa.position(), c), sb.component(sb.position(), c), bytes), 0);
  EXPECT_GE(compared, min_components);
}

}  // namespace seiche::test
