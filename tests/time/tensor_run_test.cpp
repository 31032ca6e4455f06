// Tensor fields through a whole run (tests/time/cases/tensor_fields.xml): the run finishes with
// finite tensors, probes and diagnostics name their components; a singular inverse stored in a
// field stops the run as a numerical failure (exit code 3) when the field is advanced in time or
// has a limit, and costs nothing in the branch of ?: that is not taken. The limit of a tensor
// field bounds its Frobenius norm. The per-component lake model with its correction matrix as one
// tensor field is bitwise that model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "case_runner.hpp"
#include "seiche/time/failure_check.hpp"

namespace seiche::test {
namespace {

std::string tensor_case() { return source_path("tests/time/cases/tensor_fields.xml"); }

time::RunResult run_tensor_case(const std::string& folder,
                                const std::vector<std::pair<std::string, std::string>>& edits,
                                std::unique_ptr<time::Simulation>* kept = nullptr) {
  time::RunOptions options;
  options.output_directory = scratch_folder(folder);
  auto simulation = make_simulation({tensor_case(), edits, {}}, options);
  if (!simulation) {
    time::RunResult none;  // make_simulation has reported why
    none.message = "no simulation";
    return none;
  }
  const time::RunResult result = simulation->run();
  if (kept) *kept = std::move(simulation);
  return result;
}

bool all_finite(const ParticleStore& store, const std::string& name) {
  const FieldId field = store.find_field(name);
  for (int c = 0; c < store.component_count(field); ++c)
    for (std::size_t i = 0; i < store.real_count(); ++i)
      if (!std::isfinite(store.component(field, c)[i])) return false;
  return true;
}

TEST(TensorRun, FinishesWithFiniteTensorsAndNamesTheirComponents) {
  std::unique_ptr<time::Simulation> simulation;
  const time::RunResult result = run_tensor_case("tensor_run", {}, &simulation);
  ASSERT_EQ(result.status, time::RunStatus::Finished) << result.message;
  const ParticleStore& store = simulation->store();
  ASSERT_EQ(store.component_count(store.find_field("K")), 4);
  for (const char* name : {"G", "M", "K"}) EXPECT_TRUE(all_finite(store, name)) << name;
  // K started at I and grew: its trace moved off 2.
  const FieldId k = store.find_field("K");
  EXPECT_GT(std::abs(store.component(k, 0)[0] + store.component(k, 3)[0] - 2.0), 1e-3);
  const std::string probe = read_text_file(simulation->output().directory() + "/probe_centre.csv");
  EXPECT_NE(probe.find("K.xx,K.xy,K.yx,K.yy,M.xx,M.xy,M.yx,M.yy"), std::string::npos) << probe.substr(0, 200);
  const std::string diagnostics = read_text_file(simulation->output().directory() + "/diagnostics.csv");
  EXPECT_NE(diagnostics.find("trace_K,det_M"), std::string::npos);
  EXPECT_EQ(diagnostics.find("nan"), std::string::npos);
}

TEST(TensorRun, SingularInverseInAFieldAdvancedInTimeStopsTheRun) {
  const time::RunResult result = run_tensor_case("tensor_singular_rate", {{"t &lt; -1 ?", "t &gt; -1 ?"}});
  ASSERT_EQ(result.status, time::RunStatus::NumericalFailure);
  EXPECT_NE(result.message.find("field 'K' is not finite"), std::string::npos) << result.message;
}

TEST(TensorRun, SingularInverseInAFieldWithALimitStopsTheRun) {
  const time::RunResult result =
      run_tensor_case("tensor_singular_limit", {{"-sum(V_j*outer(gradW(R_i), r_ij))", "inverse(tensor(v, 0*v))"},
                                                {"0.1*dot(M, transpose(G))", "0.1*G"}});
  ASSERT_EQ(result.status, time::RunStatus::NumericalFailure);
  EXPECT_NE(result.message.find("field 'M' is not finite"), std::string::npos) << result.message;
}

/// The per-component lake model (bench/native/shallow_water_2d_components.xml) with M = sum_j A_j gradW_ij (x) (x_j - x_i) one tensor field instead of four
/// scalars and its solve M^-1 ge written with the adjugate.
const std::vector<std::pair<std::string, std::string>> kLakeWithTensorM = {
    {R"xml(    <field name="Mxx" doc="kernel-gradient correction matrix M = sum_j A_j gradW_ij (x) (x_j - x_i), xx"/>
    <field name="Mxy" doc="M, xy"/>
    <field name="Myx" doc="M, yx"/>
    <field name="Myy" doc="M, yy"/>)xml",
     R"xml(    <field name="M" type="tensor" doc="M = sum_j A_j gradW_ij (x) (x_j - x_i)"/>)xml"},
    {R"xml(      <equation field="Mxx">-sum(A_j*gradW(R_i).x*r_ij.x)</equation>
      <equation field="Mxy">-sum(A_j*gradW(R_i).x*r_ij.y)</equation>
      <equation field="Myx">-sum(A_j*gradW(R_i).y*r_ij.x)</equation>
      <equation field="Myy">-sum(A_j*gradW(R_i).y*r_ij.y)</equation>)xml",
     R"xml(      <equation field="M">-sum(outer(A_j*gradW(R_i), r_ij))</equation>)xml"},
    {"-g*vec(Myy*ge.x - Mxy*ge.y, Mxx*ge.y - Myx*ge.x)/(Mxx*Myy - Mxy*Myx)", "-g*dot(adjugate(M), ge)/det(M)"},
};

/// The lake_ellipse case on the per-component lake model with `edits` applied to the model,
/// both written to scratch files; returns the case's path.
std::string lake_ellipse_on_component_model(const std::vector<std::pair<std::string, std::string>>& edits,
                                            const std::string& label) {
  std::string model = read_text_file(source_path("bench/native/shallow_water_2d_components.xml"));
  for (const auto& [from, to] : edits) {
    const std::size_t at = model.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) model.replace(at, from.size(), to);
  }
  const std::string folder = scratch_folder("lake_tensor_cases_" + label);
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/shallow_water_2d_components.xml") << model;
  std::ofstream(folder + "/lake_ellipse.xml")
      << read_text_file(source_path("bench/native/lake_ellipse_components.xml"));
  return folder + "/lake_ellipse.xml";
}

TEST(TensorRun, LakeEllipseWithATensorCorrectionMatrixIsBitwiseTheComponentModel) {
  std::unique_ptr<time::Simulation> runs[2];
  for (int k = 0; k < 2; ++k) {
    time::RunOptions options;
    options.output_directory = scratch_folder(k == 0 ? "lake_scalars" : "lake_tensor");
    options.max_steps = 12;
    const std::string label = k == 0 ? "scalars" : "tensor";
    runs[k] = make_simulation({lake_ellipse_on_component_model(k == 0 ? decltype(kLakeWithTensorM){} : kLakeWithTensorM, label),
                               {}, {{"frames", "1"}}},
                              options);
    ASSERT_TRUE(runs[k]);
    ASSERT_EQ(runs[k]->run().status, time::RunStatus::StoppedAtMaxSteps);
  }
  const ParticleStore &scalars = runs[0]->store(), &tensor = runs[1]->store();
  ASSERT_EQ(tensor.component_count(tensor.find_field("M")), 4);
  ASSERT_EQ(scalars.real_count(), tensor.real_count());
  for (const char* name : {"x", "v", "b"}) {
    const FieldId a = scalars.find_field(name), b = tensor.find_field(name);
    for (int c = 0; c < scalars.component_count(a); ++c)
      EXPECT_EQ(std::memcmp(scalars.component(a, c), tensor.component(b, c), scalars.real_count() * sizeof(double)), 0)
          << name << " component " << c;
  }
  const double* speed = scalars.component(scalars.find_field("v"), 0);
  EXPECT_GT(std::abs(speed[0]) + std::abs(speed[100]), 0.0);  // the wind has started to move the lake
}

TEST(TensorLimit, BoundsTheFrobeniusNorm) {
  ParticleStore store(2);
  store.add_set("water");
  const double positions[] = {0, 0, 1, 0, 2, 0};
  store.append_particles(0, 3, positions);
  const FieldId m = store.add_field("M", FieldType::Tensor);
  // Particle k: M = k [[1, 2], [2, 4]], |M|_F = 5 k.
  for (std::size_t k = 0; k < 3; ++k)
    for (int c = 0; c < 4; ++c) store.component(m, c)[k] = static_cast<double>(k) * (c == 0 ? 1 : c == 3 ? 4 : 2);
  const double infinity = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(time::find_limit_violation(store, {{m, -infinity, 10.0}}));  // 10 itself is inside
  const auto above = time::find_limit_violation(store, {{m, -infinity, 9.9}});
  ASSERT_TRUE(above);
  EXPECT_EQ(above->particle_id, store.ids()[2]);
  EXPECT_EQ(above->what, "is above its limit 9.9 (|M| = 10)");
  const auto below = time::find_limit_violation(store, {{m, 4.0, infinity}});
  ASSERT_TRUE(below);
  EXPECT_EQ(below->particle_id, store.ids()[0]);
  // A component of 3 alone: a limit that only the 3rd and 4th components can break.
  store.component(m, 3)[1] = 40;
  const auto off_diagonal = time::find_limit_violation(store, {{m, -infinity, 30.0}});
  ASSERT_TRUE(off_diagonal);
  EXPECT_EQ(off_diagonal->particle_id, store.ids()[1]);
}

}  // namespace
}  // namespace seiche::test
