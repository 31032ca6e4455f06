// The native backend (generated C++, executor.hpp make_native_backend) against the bytecode: each
// shipped case, run for a while on both, must give the same diagnostics.csv bytes and bitwise the
// same final state of every particle. The cases cover the 1D and 2D models, an ellipse and
// polygon walls with islands, rasters (bed and wind), the clearance, the tracer's kernel at the
// mean radius of the pair (a radius per pair, not per particle), Coriolis and the heat equation.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "model_variant_runs.hpp"

namespace seiche::test {
namespace {

using Sets = std::vector<std::pair<std::string, std::string>>;

FinishedRun run_case(const std::string& case_name, const Sets& sets, time::BackendRequest backend) {
  const std::string label = "native_bitwise_" + case_name + "_" +
                            time::kBackendNames[static_cast<int>(backend)];
  time::RunOptions options;
  options.output_directory = scratch_output_folder(label);
  options.backend = backend;
  FinishedRun finished;
  finished.simulation =
      make_simulation({source_path("xml_cases/" + case_name + ".xml"), {}, sets}, options);
  if (!finished.simulation) return finished;
  const time::RunResult result = finished.simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::Finished) << result.message;
  finished.diagnostics = read_text_file(options.output_directory + "/diagnostics.csv");
  return finished;
}

/// The run.log line that names the backend.
std::string backend_line(const std::string& case_name, time::BackendRequest backend) {
  const std::string log = read_text_file(
      scratch_output_folder("native_bitwise_" + case_name + "_" +
                            time::kBackendNames[static_cast<int>(backend)]) +
      "/run.log");
  const std::size_t at = log.find("backend: ");
  return at == std::string::npos ? std::string() : log.substr(at, log.find('\n', at) - at);
}

void expect_native_equals_bytecode(const std::string& case_name, const Sets& sets,
                                   std::uint64_t min_steps = 100, int min_components = 10) {
  const FinishedRun bytecode = run_case(case_name, sets, time::BackendRequest::Bytecode);
  const FinishedRun native = run_case(case_name, sets, time::BackendRequest::Native);
  EXPECT_NE(backend_line(case_name, time::BackendRequest::Native).find("backend: native"),
            std::string::npos)
      << backend_line(case_name, time::BackendRequest::Native);
  EXPECT_EQ(backend_line(case_name, time::BackendRequest::Bytecode),
            "backend: bytecode (--backend bytecode)");
  expect_same_run(bytecode, native, min_steps, min_components);
}

TEST(NativeBackendBitwise, LakeEllipse) {
  expect_native_equals_bytecode("lake_ellipse", {{"t_end", "3600"}, {"frames", "2"}});
}

TEST(NativeBackendBitwise, LakeIslandPolygonWallsAndBedRaster) {
  expect_native_equals_bytecode("lake_island", {{"t_end", "1800"}, {"frames", "2"}});
}

TEST(NativeBackendBitwise, LakePollutantTracerKernelAtThePairsMeanRadius) {
  expect_native_equals_bytecode("lake_pollutant", {{"t_end", "1800"}, {"frames", "2"}});
}

TEST(NativeBackendBitwise, LakeBalatonCoarseWithClearance) {
  expect_native_equals_bytecode("lake_balaton",
                                {{"dx", "500"}, {"t_end", "7200"}, {"frames", "2"}}, 40);
}

TEST(NativeBackendBitwise, InertialOscillationWithCoriolis) {
  expect_native_equals_bytecode("inertial_oscillation",
                                {{"dx", "400"}, {"t_end", "20000"}, {"frames", "2"}});
}

TEST(NativeBackendBitwise, WindField) {
  expect_native_equals_bytecode("wind_field", {}, 10, 2);
}

TEST(NativeBackendBitwise, DamBreak1dGraded) {
  expect_native_equals_bytecode("dam_break_1d", {{"N", "200"}}, 50);
}

TEST(NativeBackendBitwise, Thacker2d) {
  expect_native_equals_bytecode("thacker_2d", {{"frames", "2"}});
}

TEST(NativeBackendBitwise, Heat2d) {
  expect_native_equals_bytecode("heat_2d", {}, 50, 2);
}

}  // namespace
}  // namespace seiche::test

namespace seiche::test {
namespace {

/// A 3D block whose pair sums and pointwise equations call every function of the language, with a
/// radius per pair and the cubic spline: what the shipped cases do not exercise.
const char* const kEveryOpcodeCase = R"(<?xml version="1.0"?>
<case dimension="3">
  <parameters> <parameter name="dx">0.1</parameter> </parameters>
  <domain lower="-0.3, -0.3, -0.3" upper="1.3, 1.3, 1.3"/>
  <sph kernel="cubic_spline" radius="R" volume="V"/>
  <fields>
    <field name="f"/> <field name="g"/> <field name="h"/> <field name="V"/> <field name="R"/>
    <field name="q" type="vector"/> <field name="w"/> <field name="p" type="vector"/>
  </fields>
  <particles name="block" spacing="dx">
    <box lower="0, 0, 0" upper="1, 1, 1"/>
    <initial field="V">dx^3</initial>
    <initial field="R">(2.4 + 0.3*sin(7*x.x))*dx</initial>
    <initial field="f">sin(3*x.x) + x.y^2 - 0.5*x.z</initial>
    <initial field="g">0</initial>
    <initial field="h">0</initial>
    <initial field="q">vec(0, 0, 0)</initial>
    <initial field="w">0</initial>
    <initial field="p">vec(0, 0, 0)</initial>
  </particles>
  <equations>
    <group name="mix">
      <equation field="g">sum(V_j*W(R_i)*(sin(f_j) + cos(f_i)*tanh(f_j) + exp(-abs(f_j))
        + log(1 + abs(f_j)) + atan2(f_j, f_i + 2) + minmod(f_j, f_i) + sign(f_j - f_i)
        + rint(3*f_j) + (f_j > f_i ? 1 : -1) + (f_j &lt; 0 &amp;&amp; f_i > 0) + (f_j >= 0 || f_i &lt;= 0)
        + sqrt(abs(f_j)) + log10(2 + f_j^2) + log2(3 + f_j) + asinh(f_j) + acosh(2 + f_j^2)
        + atanh(0.5*tanh(f_j)) + asin(0.5*sin(f_j)) + acos(0.5*cos(f_j)) + atan(f_j)
        + sinh(0.1*f_j) + cosh(0.1*f_j) + tan(0.1*f_j) + min(f_j, f_i) + max(f_j, f_i)
        + (f_j == f_i) + (f_j != f_i) + abs(f_j - f_i)^1.5 + (f_j &lt;= f_i)))</equation>
      <equation field="q">grad(f) + sum(V_j*(f_j + g_j)*gradW(0.5*(R_i + R_j)))</equation>
      <equation field="h">sin(f) + cos(g)*tanh(f) + exp(-abs(f)) + log(1 + abs(g))
        + atan2(f, g + 2) + minmod(f, g) + sign(f - g) + rint(3*f) + (f > g ? 1 : -1)
        + (f &lt; 0 &amp;&amp; g > 0) + (f >= 0 || g &lt;= 0) + sqrt(abs(f)) + log10(2 + f^2)
        + log2(3 + f) + asinh(f) + acosh(2 + f^2) + atanh(0.5*tanh(f)) + asin(0.5*sin(f))
        + acos(0.5*cos(f)) + atan(f) + sinh(0.1*f) + cosh(0.1*f) + tan(0.1*f) + min(f, g)
        + max(f, g) + (f == g) + (f != g) + abs(f - g)^1.5 + (f &lt;= g) + 1e-3*t</equation>
      <!-- Guarded summands: near pairs only; b another pair value; a condition that is NaN at
           the particle itself (0/0, which selects a); one not worth a guard (a product with
           one field at j); two guards of different conditions that share a root (computed in
           the pair loop for both); a condition that its a reads too, and a b that a reads (both
           computed in the pair loop); a vector behind one condition. -->
      <equation field="w">sum(dot(r_ij, r_ij) &lt; (1.2*dx)^2 ? V_j*sqrt(abs(f_j - f_i))/(norm(r_ij) + 0.1*dx)*W(R_i) : 0)
        + sum(f_j > f_i ? V_j*exp(f_j)*W(R_i)/(f_i + 3) : V_j*f_j*W(R_i))
        + sum((f_j - f_i)/(f_j - f_i) ? V_j*W(R_i)/(2 + cos(f_i - f_j)) : 0)
        + sum(f_j &lt; f_i ? f_j*W(R_i) : 0)
        + sum(f_j > f_i ? sqrt(abs(f_j*f_i))/(1 + f_j^2)*W(R_i) : 0)
        + sum(f_j &lt; 0.5*f_i ? sqrt(abs(f_j*f_i))*f_j/(2 + f_i)*W(R_i) : 0)
        + sum(f_j > 0.3 ? sqrt(abs(f_j - 0.3))/(1 + f_i)*(f_j > 0.3)*W(R_i) : 0)
        + sum(f_j > 0.2*f_i ? sqrt(abs(f_j*f_i + 1))/(3 + f_i)*W(R_i) : sqrt(abs(f_j*f_i + 1))*W(R_i))</equation>
      <equation field="p">sum(g_j &lt; g_i ? V_j*f_j/(1 + f_i^2)*gradW(R_i) : vec(0, 0, 0))</equation>
      <rate field="f">0.01*(g - f) + 0.001*norm(q) + 0.001*h + 0.001*w + 0.001*norm(p)</rate>
    </group>
  </equations>
  <integrator scheme="symplectic_euler" end_time="0.05">
    <time_step>1e-3</time_step>
  </integrator>
  <output frames="1" fields="f, g, h, q, w, p"/>
</case>
)";

FinishedRun run_every_opcode_case(time::BackendRequest backend) {
  const std::string label =
      std::string("native_every_opcode_") + time::kBackendNames[static_cast<int>(backend)];
  const std::string folder = scratch_folder(label);
  std::filesystem::create_directories(folder);
  const std::string path = folder + "/every_opcode.xml";
  std::ofstream(path) << kEveryOpcodeCase;
  time::RunOptions options;
  options.output_directory = scratch_output_folder(label);
  options.backend = backend;
  FinishedRun finished;
  finished.simulation = make_simulation({path, {}, {}}, options);
  if (!finished.simulation) return finished;
  const time::RunResult result = finished.simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::Finished) << result.message;
  finished.diagnostics = read_text_file(options.output_directory + "/diagnostics.csv");
  return finished;
}

TEST(NativeBackendBitwise, EveryFunctionOfTheLanguageIn3dWithARadiusPerPair) {
  const FinishedRun bytecode = run_every_opcode_case(time::BackendRequest::Bytecode);
  const FinishedRun native = run_every_opcode_case(time::BackendRequest::Native);
  expect_same_run(bytecode, native, 40, 11);
  // The functions of f_j alone are computed once per particle (the hoist), not once per pair.
  const std::string log = read_text_file(
      scratch_output_folder(std::string("native_every_opcode_") +
                            time::kBackendNames[static_cast<int>(time::BackendRequest::Native)]) +
      "/run.log");
  EXPECT_NE(log.find("of the neighbour alone computed once per particle"), std::string::npos);
  // The select of each of w's eight sums is computed only where its condition holds (the
  // fifth shares its condition with the second; the fifth and the sixth share a root, which the
  // pair loop computes for both), but for the fourth's, which has too little work of its own.
  // (p's select is taken apart with its gradient: a select times gradW is not a stored select.)
  EXPECT_NE(log.find("; 7 summands computed only where their guard holds"), std::string::npos)
      << log.substr(log.find("backend: "), 400);
  // The fields moved: the comparison is not of two untouched starts.
  ASSERT_TRUE(native.simulation);
  const FieldId g = native.simulation->field("g");
  EXPECT_NE(native.simulation->store().component(g, 0)[0], 0.0);
}

}  // namespace
}  // namespace seiche::test
