// How a run picks its backend (backend_choice.hpp): auto compiles only for a long run and falls
// back to the bytecode, saying why in run.log, when the compiler cannot be run; --backend native
// without a compiler is an error before anything is written; the library is compiled once and
// then loaded from the cache; a pair stage that calls a data function stays on the bytecode.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "case_runner.hpp"

namespace seiche::test {
namespace {

/// Sets an environment variable for the life of the object.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() { unsetenv(name_); }

 private:
  const char* name_;
};

/// The run.log line about the backend of a simulation made (not run) from `case_file`.
std::string backend_line_of(const std::string& label, const std::string& case_file,
                            time::BackendRequest backend, std::int64_t max_steps = -1) {
  time::RunOptions options;
  options.output_directory = scratch_output_folder(label);
  std::filesystem::remove_all(options.output_directory);
  options.backend = backend;
  options.max_steps = max_steps;
  const auto simulation = make_simulation({case_file, {}, {}}, options);
  if (!simulation) return "(no simulation)";
  const std::string log = read_text_file(options.output_directory + "/run.log");
  const std::size_t at = log.find("backend: ");
  return at == std::string::npos ? std::string() : log.substr(at, log.find('\n', at) - at);
}

const std::string kFlagship = source_path("xml_cases/lake_ellipse.xml");

TEST(NativeBackendChoice, AutoRunsAShortRunOnTheBytecode) {
  const std::string line =
      backend_line_of("backend_auto_short", kFlagship, time::BackendRequest::Auto, 20);
  EXPECT_EQ(line, "backend: bytecode (auto: a short run, 88160 particle-steps expected)");
}

TEST(NativeBackendChoice, AutoCompilesALongRunThenLoadsItFromTheCache) {
  const std::string folder = scratch_folder("backend_cache_fresh");
  const ScopedEnvironment cache("SEICHE_NATIVE_CACHE", folder);
  const std::string first =
      backend_line_of("backend_auto_long", kFlagship, time::BackendRequest::Auto);
  EXPECT_EQ(first.rfind("backend: native, 5 pair and 10 pointwise stages in " + folder + "/", 0), 0u)
      << first;
  EXPECT_NE(first.find("(compiled in "), std::string::npos) << first;
  // The image terms of the depth and the slopes, tau . offset / (g b) at j, once per particle.
  EXPECT_NE(first.find("; 2 values of the neighbour alone computed once per particle"),
            std::string::npos)
      << first;
  // The repulsion's two components, only on the pairs within its range.
  EXPECT_NE(first.find("; 2 summands computed only where their guard holds"), std::string::npos)
      << first;
  const std::string second =
      backend_line_of("backend_auto_long", kFlagship, time::BackendRequest::Auto);
  EXPECT_NE(second.find("(from the cache)"), std::string::npos) << second;
}

TEST(NativeBackendChoice, AutoWithoutACompilerFallsBackToTheBytecodeAndSaysWhy) {
  const ScopedEnvironment cache("SEICHE_NATIVE_CACHE", scratch_folder("backend_cache_empty"));
  const ScopedEnvironment compiler("SEICHE_NATIVE_CXX", "/nonexistent/c++");
  const std::string line =
      backend_line_of("backend_auto_no_compiler", kFlagship, time::BackendRequest::Auto);
  EXPECT_EQ(line.rfind("backend: bytecode (auto: no native backend: the compiler failed", 0), 0u)
      << line;
  EXPECT_NE(line.find(".failed.cpp:; cannot run the compiler '/nonexistent/c++')"), std::string::npos)
      << line;
}

TEST(NativeBackendChoice, NativeWithoutACompilerIsAnErrorAndWritesNothing) {
  const ScopedEnvironment cache("SEICHE_NATIVE_CACHE", scratch_folder("backend_cache_empty2"));
  const ScopedEnvironment compiler("SEICHE_NATIVE_CXX", "/nonexistent/c++");
  time::RunOptions options;
  options.output_directory = scratch_output_folder("backend_native_no_compiler");
  std::filesystem::remove_all(options.output_directory);
  options.backend = time::BackendRequest::Native;
  std::string text = read_text_file(kFlagship);
  DiagnosticSink diagnostics;
  CaseOverrides overrides;
  std::optional<Model> model = read_case_text(text, kFlagship, overrides, diagnostics);
  ASSERT_TRUE(model);
  std::optional<plan::Plan> plan = expr::compile_model(*model, diagnostics);
  ASSERT_TRUE(plan);
  const auto simulation =
      time::Simulation::create(std::move(*model), std::move(*plan), options, diagnostics);
  EXPECT_EQ(simulation, nullptr);
  EXPECT_NE(diagnostics.format_all().find("--backend native: the compiler failed"),
            std::string::npos)
      << diagnostics.format_all();
  EXPECT_NE(diagnostics.format_all().find("cannot run the compiler '/nonexistent/c++'"),
            std::string::npos)
      << diagnostics.format_all();
  EXPECT_FALSE(std::filesystem::exists(options.output_directory));
}

TEST(NativeBackendChoice, APairSumThatSamplesARasterStaysOnTheBytecode) {
  const std::string folder = scratch_folder("backend_raster_in_a_sum");
  std::filesystem::create_directories(folder);
  const std::string path = folder + "/raster_sum.xml";
  std::ofstream(path) << R"(<?xml version="1.0"?>
<case dimension="2" crs="EPSG:3857">
  <parameters> <parameter name="dx">1000</parameter> </parameters>
  <raster name="wind_u" file=")" << source_path("xml_cases/data/wind_field_lonlat.nc")
                      << R"(" variable="u10" time_metadata="NETCDF_DIM_time" time_unit="3600"/>
  <domain lower="1637000, 6268000" upper="1660000, 6292000"/>
  <sph kernel="wendland_c2" radius="R" volume="V"/>
  <fields> <field name="u"/> <field name="n"/> <field name="V"/> <field name="R"/> </fields>
  <particles name="air" spacing="dx">
    <box lower="1638000, 6270000" upper="1659000, 6290000"/>
    <initial field="V">dx^2</initial>
    <initial field="R">2.4*dx</initial>
  </particles>
  <equations>
    <group name="smooth">
      <equation field="u">sum(V_j*wind_u(x_j, t)*W(R_i))</equation>
      <equation field="n">sum(V_j*W(R_i))</equation>
    </group>
  </equations>
  <integrator scheme="symplectic_euler" end_time="3600"> <time_step>900</time_step> </integrator>
  <output frames="1" fields="u, n"/>
</case>
)";
  const std::string line =
      backend_line_of("backend_raster_in_a_sum", path, time::BackendRequest::Native);
  // Both sums are one pass (output-only fields), which the raster keeps on the bytecode.
  EXPECT_EQ(line, "backend: native, no pair stage to compile (1 pair and 1 pointwise stages on "
                  "the bytecode)");
}

}  // namespace
}  // namespace seiche::test
