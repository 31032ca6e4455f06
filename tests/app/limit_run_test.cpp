// A case's <limit> through the real binary: a run whose solution crosses the bound ends with exit
// code 3, a message naming the step, time, field, value, particle id and position, and the last
// good state on disk (its frame, read back, inside the bound; its checkpoint). The cases are
// shipped ones with a limit added, so where the solution crosses the bound is known exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "errors/seiche_process.hpp"
#include "swe_run.hpp"

namespace {

using seiche::errors_test::Outcome;
using seiche::errors_test::run_seiche;
using seiche::errors_test::scratch_folder;
using seiche::errors_test::write_file;

/// The file `relative` (from the source tree) with each `from` replaced by its `to`.
std::string edited_case(const std::string& relative,
                        const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text =
      seiche::errors_test::read_file(std::string(SEICHE_SOURCE_DIR) + "/" + relative);
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "no '" << from << "' in " << relative;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

/// What the failure message and the note after it say.
struct Failure {
  int step = 0;
  double time = 0;
  std::string field, what;
  double id = -1;
  std::array<double, 2> position{0, 0};
  double good_time = -1;
  int good_step = -1;
};

/// Parses stderr with the pattern of tests/stress/failure_detection_test.cpp (1D: one coordinate).
Failure parse_failure(const std::string& errors, int dimension) {
  const std::string coordinates =
      dimension == 1 ? R"(([-+.0-9eE]+))" : R"(([-+.0-9eE]+), ([-+.0-9eE]+))";
  const std::regex failure(
      R"(error: numerical failure at step (\d+), t = ([-+.0-9eE]+): field '([A-Za-z_][A-Za-z_0-9.]*)' (.*) at particle id (\d+).*position \()" +
      coordinates + R"(\))");
  const std::regex last_good(R"(last good state \(t = ([-+.0-9eE]+), step (\d+)\))");
  Failure parsed;
  std::smatch parts;
  if (!std::regex_search(errors, parts, failure)) {
    ADD_FAILURE() << "no failure message in:\n" << errors;
    return parsed;
  }
  parsed.step = std::stoi(parts[1]);
  parsed.time = std::stod(parts[2]);
  parsed.field = parts[3];
  parsed.what = parts[4];
  parsed.id = std::stod(parts[5]);
  parsed.position[0] = std::stod(parts[6]);
  if (dimension > 1) parsed.position[1] = std::stod(parts[7]);
  if (std::regex_search(errors, parts, last_good)) {
    parsed.good_time = std::stod(parts[1]);
    parsed.good_step = std::stoi(parts[2]);
  } else {
    ADD_FAILURE() << "no last good state in:\n" << errors;
  }
  return parsed;
}

bool checkpoint_exists(const std::string& folder, const std::string& case_name, int step) {
  char name[128];
  std::snprintf(name, sizeof name, "%s_%06d.chk", case_name.c_str(), step);
  return std::filesystem::exists(std::filesystem::path(folder) / "checkpoints" / name);
}

// heat_2d with a field `peak` = max_all(T) (no rate, and read by nothing but the limit) bounded
// below by 0.8. The exact peak is T(0, t) = s0^2 / (s0^2 + 2 kappa t) (s0 = 0.1, kappa = 1), so it
// crosses 0.8 at t* = (s0^2 / 0.8 - s0^2) / (2 kappa) = 0.00125, step 31.25 of dt = 4e-5.
TEST(LimitRun, HeatPeakBelowItsMinStopsWithExitCode3AndTheLastGoodFrame) {
  const std::string folder = scratch_folder("limit_heat");
  write_file(
      folder + "/heat_limit.xml",
      edited_case(
          "xml_cases/heat_2d.xml",
          {{"    <field name=\"T_exact\"",
            "    <field name=\"peak\" doc=\"the highest temperature\"/>\n    <field "
            "name=\"T_exact\""},
           {"    <group name=\"exact\">",
            "    <group name=\"peak\">\n      <equation field=\"peak\">max_all(T)</equation>\n"
            "    </group>\n    <group name=\"exact\">"},
           {"</case>", "  <limit field=\"peak\" min=\"0.8\"/>\n</case>"}}));
  const Outcome outcome = run_seiche(folder, "run heat_limit.xml --quiet --threads 1 -o out");
  ASSERT_EQ(outcome.exit_code, 3) << outcome.err;
  const Failure failure = parse_failure(outcome.err, 2);
  EXPECT_EQ(failure.field, "peak");
  std::smatch value;
  const std::string what = failure.what;
  ASSERT_TRUE(std::regex_match(what, value,
                               std::regex(R"(is below its limit 0\.8 \(peak = ([-+.0-9eE]+)\))")))
      << failure.what;
  EXPECT_LT(std::stod(value[1]), 0.8);

  // The step that failed is the first whose peak is below 0.8: within the SPH error of the exact
  // crossing (max_error in diagnostics.csv is 0.0026 at t = 0.0012, |dT/dt| = 128 there: 0.5
  // steps), so the failing step ends within a step before or two after t*.
  const double dt = 4e-5, crossing = (0.01 / 0.8 - 0.01) / 2.0;
  EXPECT_GT(failure.time, crossing - dt);
  EXPECT_LT(failure.time, crossing + 2 * dt);
  EXPECT_EQ(failure.good_step, failure.step - 1);
  // (A step may be shorter than dt: steps land on the output times, 0.00125 is one.)
  EXPECT_LT(failure.good_time, failure.time);
  EXPECT_LE(failure.time - failure.good_time, dt * (1 + 1e-9));

  // The last good state on disk: the collection's last frame at that time, its peak within the
  // limit (at or above 0.8), and the particle named among its particles, where the message says.
  const auto last = seiche::swe_test::read_frame(folder + "/out", "heat_limit");
  EXPECT_NEAR(last.time, failure.good_time, 1e-12);
  const auto& temperature = last.scalar.at("T");
  EXPECT_GE(*std::max_element(temperature.begin(), temperature.end()), 0.8);
  EXPECT_TRUE(checkpoint_exists(folder + "/out", "heat_limit", failure.good_step));
  const auto& ids = last.scalar.at("id");
  const auto named = std::find(ids.begin(), ids.end(), failure.id);
  ASSERT_NE(named, ids.end()) << "particle id " << failure.id;
  const std::size_t index = static_cast<std::size_t>(named - ids.begin());
  EXPECT_NEAR(last.position[index][0], failure.position[0], 1e-9);
  EXPECT_NEAR(last.position[index][1], failure.position[1], 1e-9);
}

// The oscillator (one particle, dv/dt = -omega^2 x, dx/dt = v, 50 steps a period) with |v|
// bounded by half its amplitude x0 omega: the exact speed crosses it at omega t = pi/6, 4.17 steps
// in. A vector field: the bound is on its norm. The step that fails is found independently by
// iterating symplectic Euler (docs/integrators.md: v += dt a(x), then x += dt v) from frame 0.
TEST(LimitRun, OscillatorSpeedAboveItsMaxStopsAtTheFirstStepAboveIt) {
  const std::string folder = scratch_folder("limit_oscillator");
  write_file(folder + "/oscillator.xml",
             edited_case("tests/time/cases/oscillator.xml",
                         {{"</case>", "  <limit field=\"v\" max=\"0.5*x0*omega\"/>\n</case>"}}));
  const Outcome outcome = run_seiche(folder, "run oscillator.xml --quiet --threads 1 -o out");
  ASSERT_EQ(outcome.exit_code, 3) << outcome.err;
  const Failure failure = parse_failure(outcome.err, 1);
  EXPECT_EQ(failure.field, "v");

  const double omega = 1.3, x0 = 1.0, limit = 0.5 * x0 * omega;
  const double dt = 2 * M_PI / omega / 50;
  const auto initial = seiche::swe_test::read_frame(folder + "/out", "oscillator", 0);
  double x = initial.position.at(0)[0], v = 0.0, good_v = 0.0;
  int expected_step = 0;
  while (std::abs(v) <= limit && expected_step < 50) {
    good_v = v;
    v -= dt * omega * omega * x;
    x += dt * v;
    ++expected_step;
  }
  EXPECT_EQ(failure.step, expected_step);
  EXPECT_NEAR(failure.time, expected_step * dt, 1e-9);
  std::smatch value;
  const std::string what = failure.what;
  ASSERT_TRUE(std::regex_match(
      what, value, std::regex(R"(is above its limit ([-+.0-9eE]+) \(\|v\| = ([-+.0-9eE]+)\))")))
      << failure.what;
  EXPECT_NEAR(std::stod(value[1]), limit, 1e-5 * limit);  // printed with 6 digits
  EXPECT_NEAR(std::stod(value[2]), std::abs(v), 1e-5 * std::abs(v));
  EXPECT_NEAR(failure.position[0], x, 1e-6);

  // The last good state: the frame at the step before, with the speed of that step.
  EXPECT_EQ(failure.good_step, expected_step - 1);
  const auto last = seiche::swe_test::read_frame(folder + "/out", "oscillator");
  EXPECT_NEAR(last.time, (expected_step - 1) * dt, 1e-9);
  EXPECT_NEAR(last.vector.at("v").at(0)[0], good_v, 1e-12);
  EXPECT_TRUE(checkpoint_exists(folder + "/out", "oscillator", expected_step - 1));
}

// The control: the same cases with a bound the solution stays within run to their end, exit 0.
TEST(LimitRun, ABoundTheSolutionKeepsEndsNormally) {
  const std::string folder = scratch_folder("limit_oscillator_kept");
  write_file(folder + "/oscillator.xml",
             edited_case("tests/time/cases/oscillator.xml",
                         {{"</case>",
                           "  <limit field=\"v\" max=\"1.1*x0*omega\"/>\n  <limit field=\"x\" "
                           "max=\"1.1*x0\"/>\n</case>"}}));
  const Outcome outcome = run_seiche(folder, "run oscillator.xml --quiet --threads 1 -o out");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(outcome.err, "");
}

}  // namespace
