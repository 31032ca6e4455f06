// A kernel defined here, outside the library, through the registry alone (register_kernel, no
// line in src/): the case format accepts its name and a run with it is bitwise a run with the
// built-in kernel it copies (Wendland C2). Compiled with the kernel files' flags
// (tests/time/CMakeLists.txt) so that its batch loops round as theirs do.
#include <gtest/gtest.h>

#include <numbers>

#include "case_runner.hpp"
#include "seiche/case/schema.hpp"
#include "seiche/particles/kernel_definition.hpp"

namespace seiche::test {
namespace {

/// Wendland C2 again (src/particles/kernel_wendland_c2.cpp gives the formulas and the source).
struct WendlandC2Copy {
  template <int D>
  static constexpr double normalisation() {
    if constexpr (D == 1) return 5.0 / 4.0;
    if constexpr (D == 2) return 7.0 / std::numbers::pi;
    return 21.0 / (2.0 * std::numbers::pi);
  }
  template <int D>
  static double value(double q) {
    const double t = kernel_detail::positive_part(1.0 - 0.5 * q);
    if constexpr (D == 1) return t * t * t * (1.5 * q + 1.0);
    return t * t * t * t * (2.0 * q + 1.0);
  }
  template <int D>
  static double gradient_over_q(double q) {
    const double t = kernel_detail::positive_part(1.0 - 0.5 * q);
    if constexpr (D == 1) return -3.0 * t * t;
    return -5.0 * t * t * t;
  }
};

const KernelId copy_id = register_kernel(kernel_detail::make_entry<WendlandC2Copy>(
    {}, "test_wendland_c2_copy", "Wendland C2, registered by a test"));

std::vector<double> final_temperature(
    const std::string& kernel, const std::string& folder,
    time::BackendRequest backend = time::BackendRequest::Bytecode) {
  time::RunOptions options;
  options.output_directory = scratch_folder(folder);
  options.backend = backend;
  auto simulation = make_simulation({source_path("xml_cases/heat_2d.xml"),
                                     {{"kernel=\"wendland_c2\"", "kernel=\"" + kernel + "\""}},
                                     {{"dx", "0.04"}, {"frames", "1"}}},
                                    options);
  if (!simulation) return {};
  EXPECT_EQ(simulation->run().status, time::RunStatus::Finished);
  const ParticleStore& store = simulation->store();
  const double* temperature = store.component(simulation->field("T"), 0);
  return {temperature, temperature + store.set_end(0)};
}

TEST(RegisteredKernel, IsInTheRegistryAndTheSchemasList) {
  KernelId found;
  ASSERT_TRUE(find_kernel("test_wendland_c2_copy", found));
  EXPECT_EQ(found, copy_id);
  const auto* sph = case_schema::find_element("sph", "case");
  ASSERT_NE(sph, nullptr);
  const auto* kernel = case_schema::find_attribute(*sph, "kernel");
  ASSERT_NE(kernel, nullptr);
  EXPECT_NE(std::find(kernel->allowed.begin(), kernel->allowed.end(), "test_wendland_c2_copy"),
            kernel->allowed.end());
}

TEST(RegisteredKernel, RunsACaseBitwiseLikeTheKernelItCopies) {
  const std::vector<double> built_in = final_temperature("wendland_c2", "kernel_built_in");
  const std::vector<double> copy = final_temperature("test_wendland_c2_copy", "kernel_copy");
  ASSERT_FALSE(built_in.empty());
  ASSERT_EQ(copy.size(), built_in.size());
  for (std::size_t i = 0; i < copy.size(); ++i) ASSERT_EQ(copy[i], built_in[i]) << "particle " << i;
}

// A kernel registered without its shape's text (SEICHE_KERNEL_SHAPE): the native backend calls
// its batch functions instead of inlining it, with the same values.
TEST(RegisteredKernel, TheNativeBackendCallsItsBatchFunctionsBitwiseLikeTheBytecode) {
  const std::vector<double> bytecode = final_temperature("test_wendland_c2_copy", "kernel_copy");
  const std::vector<double> native = final_temperature(
      "test_wendland_c2_copy", "kernel_copy_native", time::BackendRequest::Native);
  ASSERT_FALSE(bytecode.empty());
  ASSERT_EQ(native.size(), bytecode.size());
  for (std::size_t i = 0; i < native.size(); ++i)
    ASSERT_EQ(native[i], bytecode[i]) << "particle " << i;
  const std::string log = read_text_file(
      (std::filesystem::path(SEICHE_BINARY_DIR) / "test_scratch" / "kernel_copy_native" / "run.log")
          .string());
  EXPECT_NE(log.find("backend: native, "), std::string::npos);
}

TEST(RegisteredKernel, ANameRegisteredTwiceIsRefused) {
  EXPECT_THROW(register_kernel(kernel_detail::make_entry<WendlandC2Copy>({}, "wendland_c2", "again")),
               std::logic_error);
}

}  // namespace
}  // namespace seiche::test
