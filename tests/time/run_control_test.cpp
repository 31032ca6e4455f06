// The driver's schedule and stops on the oscillator case: steps land exactly on output times
// and on the end time, --end-time and --max-steps stop where they should, frames and
// checkpoints are written where product.md says.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "case_runner.hpp"
#include "seiche/io/atomic_file.hpp"
#include "seiche/io/checkpoint.hpp"
#include "seiche/io/pvd_collection.hpp"

namespace seiche::test {
namespace {

std::string oscillator_case() { return source_path("tests/time/cases/oscillator.xml"); }
/// The case's period, as its parameters compute it.
double period_of(const time::Simulation& simulation) {
  return simulation.model().find_parameter("period")->value;
}

/// Times of the frames in the run's collection.
std::vector<double> frame_times(const time::Simulation& simulation) {
  std::vector<double> times;
  for (const auto& [t, file] : io::read_pvd(simulation.output().collection_path())) {
    times.push_back(t);
    EXPECT_TRUE(std::filesystem::exists(simulation.output().directory() + "/" + file)) << file;
  }
  return times;
}

/// Records the time after every step.
class StepTimes final : public time::RunObserver {
 public:
  void on_step(const time::Simulation& simulation) override { times.push_back(simulation.time()); }
  std::vector<double> times;
};

TEST(RunSchedule, StepsLandExactlyOnEveryOutputTimeAndOnTheEndTime) {
  // 50 steps per period and 3 frames: output times fall between regular steps.
  time::RunOptions options;
  options.output_directory = scratch_folder("landing");
  auto simulation = make_simulation({oscillator_case(), {}, {{"frames", "3"}}}, options);
  ASSERT_TRUE(simulation);
  StepTimes steps;
  const time::RunResult result = simulation->run(&steps);
  EXPECT_EQ(result.status, time::RunStatus::Finished);
  const time::OutputSchedule& schedule = simulation->schedule();
  const std::vector<double> frames = frame_times(*simulation);
  ASSERT_EQ(frames.size(), 4u);
  for (int k = 0; k <= 3; ++k) {
    EXPECT_EQ(frames[k], schedule.output_time(k));  // bitwise: the step landed there
    if (k > 0) {
      EXPECT_NE(std::find(steps.times.begin(), steps.times.end(), frames[k]), steps.times.end());
    }
  }
  EXPECT_EQ(result.time, schedule.end_time());
  EXPECT_EQ(schedule.end_time(), period_of(*simulation));
  // No step longer than the requested one, and none a sliver.
  const double requested = simulation->model().find_parameter("step")->value;
  for (std::size_t k = 0; k < steps.times.size(); ++k) {
    const double dt = steps.times[k] - (k ? steps.times[k - 1] : 0.0);
    EXPECT_LE(dt, requested * (1 + 1e-12));
    EXPECT_GE(dt, requested / 2 * (1 - 1e-12));
  }
  EXPECT_TRUE(std::filesystem::exists(options.output_directory + "/checkpoints/oscillator_" +
                                      std::string(6 - std::to_string(result.step).size(), '0') +
                                      std::to_string(result.step) + ".chk"));
}

TEST(RunSchedule, EndTimeOptionStopsThereWithoutMovingEarlierOutputTimes) {
  time::RunOptions options;
  options.output_directory = scratch_folder("end_time");
  auto probe = make_simulation({oscillator_case(), {}, {{"frames", "4"}}}, options);
  ASSERT_TRUE(probe);
  const double period = period_of(*probe);
  probe.reset();
  options.stop_time = 0.4 * period;
  auto simulation = make_simulation({oscillator_case(), {}, {{"frames", "4"}}}, options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::StoppedAtEndTime);
  EXPECT_EQ(result.time, 0.4 * period);
  const std::vector<double> frames = frame_times(*simulation);
  ASSERT_EQ(frames.size(), 3u);  // t = 0, T/4, and the stop time
  EXPECT_EQ(frames[0], 0.0);
  EXPECT_EQ(frames[1], simulation->schedule().output_time(1));
  EXPECT_EQ(frames[2], 0.4 * period);
  EXPECT_EQ(simulation->schedule().output_time(1), period * 1 / 4);
}

TEST(RunSchedule, MaxStepsStopsAfterThatManyStepsWithAFrameAndACheckpoint) {
  time::RunOptions options;
  options.output_directory = scratch_folder("max_steps");
  options.max_steps = 7;
  auto simulation = make_simulation({oscillator_case(), {}, {}}, options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::StoppedAtMaxSteps);
  EXPECT_EQ(result.step, 7u);
  EXPECT_DOUBLE_EQ(result.time, 7 * simulation->model().find_parameter("step")->value);
  const std::vector<double> frames = frame_times(*simulation);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames.back(), result.time);  // the last frame is at the time the run stopped
  const io::Checkpoint checkpoint =
      io::read_checkpoint(options.output_directory + "/checkpoints/oscillator_000007.chk");
  EXPECT_EQ(checkpoint.step, 7u);
  EXPECT_EQ(checkpoint.time, result.time);
  EXPECT_EQ(checkpoint.output_index, 2);
}

TEST(RunOutputFiles, EverySetHasItsOwnCollectionAndOnlyTheFirstIsAdvanced) {
  time::RunOptions options;
  options.output_directory = scratch_folder("two_sets");
  auto simulation = make_simulation(
      {oscillator_case(),
       {{"  <equations>", "  <particles name=\"anchor\" spacing=\"0.5\">\n"
                          "    <box lower=\"-3\" upper=\"-2\"/>\n  </particles>\n  <equations>"}},
       {}},
      options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  ASSERT_EQ(result.status, time::RunStatus::Finished);
  const auto first = io::read_pvd(options.output_directory + "/oscillator.pvd");
  const auto second = io::read_pvd(options.output_directory + "/oscillator_anchor.pvd");
  ASSERT_EQ(first.size(), 5u);
  ASSERT_EQ(second.size(), first.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(second[k].first, first[k].first);
    EXPECT_EQ(second[k].second, io::numbered_file_name("oscillator_anchor", k, ".vtp"));
    EXPECT_TRUE(std::filesystem::exists(options.output_directory + "/" + second[k].second));
  }
  // The anchor's two particles (x = -2.75, -2.25) did not move: groups run over the first set.
  const ParticleStore& store = simulation->store();
  ASSERT_EQ(store.set_end(1) - store.set_begin(1), 2u);
  EXPECT_EQ(store.component(store.position(), 0)[store.set_begin(1)], -2.75);
  EXPECT_EQ(store.component(store.position(), 0)[store.set_begin(1) + 1], -2.25);
}

TEST(RunWarnings, GroupHittingItsIterationCapIsCountedNotAFailure) {
  time::RunOptions options;
  options.output_directory = scratch_folder("capped");
  // A group whose test never holds: every step it runs 3 times and hits its cap.
  auto simulation = make_simulation(
      {oscillator_case(),
       {{"<field name=\"v\" type=\"vector\" doc=\"velocity, m/s\"/>",
         "<field name=\"v\" type=\"vector\"/><field name=\"w\"/>"},
        {"<group name=\"move\">",
         "<group name=\"never\" max_iterations=\"3\"><equation field=\"w\">w + 1</equation>"
         "<until>0 > max_all(w)</until></group>\n    <group name=\"move\">"}},
       {{"frames", "1"}}},
      options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  ASSERT_EQ(result.status, time::RunStatus::Finished);
  EXPECT_EQ(simulation->capped_iterations(), result.step);
  // w counts the iterations: 3 per step.
  EXPECT_EQ(simulation->store().component(simulation->field("w"), 0)[0], 3.0 * result.step);
  const std::string table = read_text_file(options.output_directory + "/diagnostics.csv");
  EXPECT_NE(table.find("capped_iterations"), std::string::npos);
  // The capped_iterations column of the last row (columns split at commas).
  const auto fields = [](const std::string& line) {
    std::vector<std::string> parts(1);
    for (char c : line) {
      if (c == ',') parts.emplace_back();
      else if (c != '\n') parts.back() += c;
    }
    return parts;
  };
  const std::vector<std::string> header = fields(table.substr(0, table.find('\n')));
  const std::vector<std::string> last_row = fields(table.substr(table.rfind('\n', table.size() - 2) + 1));
  const auto column = std::find(header.begin(), header.end(), "capped_iterations") - header.begin();
  ASSERT_LT(static_cast<std::size_t>(column), last_row.size());
  EXPECT_EQ(last_row[column], std::to_string(result.step));
  EXPECT_EQ(header.back(), "confined_particles");
  EXPECT_EQ(last_row.back(), "0");  // no wall: nothing confined
  EXPECT_NE(read_text_file(options.output_directory + "/run.log").find("hit its iteration cap"),
            std::string::npos);
}

TEST(RunFailure, NonFiniteStateStopsWithStepFieldParticleAndTheLastGoodState) {
  time::RunOptions options;
  options.output_directory = scratch_folder("failure_nonfinite");
  // dv/dt = 1e200 v^2 + 1e200: v overflows to infinity within a few steps.
  auto simulation = make_simulation(
      {oscillator_case(), {{"-omega^2 * x", "1e200 * (v * v.x + x * 0 + vec(1))"}}, {}}, options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  ASSERT_EQ(result.status, time::RunStatus::NumericalFailure);
  EXPECT_NE(result.message.find("step " + std::to_string(result.step + 1)), std::string::npos)
      << result.message;
  EXPECT_NE(result.message.find("particle id 0"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("position ("), std::string::npos) << result.message;
  EXPECT_TRUE(result.message.find("'v' is not finite") != std::string::npos ||
              result.message.find("left the domain") != std::string::npos)
      << result.message;
  // The last good state: finite, at the time before the failing step, as a frame and checkpoint.
  const io::Checkpoint checkpoint = io::read_checkpoint(result.last_checkpoint);
  EXPECT_EQ(checkpoint.step, result.step);
  for (const std::vector<double>& values : checkpoint.data)
    for (double value : values) EXPECT_TRUE(std::isfinite(value));
  EXPECT_EQ(frame_times(*simulation).back(), result.time);
}

TEST(RunFailure, CollapsedTimeStepStopsTheRun) {
  time::RunOptions options;
  options.output_directory = scratch_folder("failure_collapse");
  auto simulation = make_simulation(
      {oscillator_case(), {{"<time_step>step</time_step>", "<time_step>step * (0.5 > t ? 1 : 1e-13)</time_step>"}}, {}},
      options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  ASSERT_EQ(result.status, time::RunStatus::NumericalFailure);
  EXPECT_NE(result.message.find("time step collapsed"), std::string::npos) << result.message;
  EXPECT_GE(result.time, 0.5);
  EXPECT_EQ(frame_times(*simulation).back(), result.time);
}

TEST(RunFailure, NonFiniteInitialValueStopsAtTimeZeroAndWritesNoFrameOrCheckpoint) {
  time::RunOptions options;
  options.output_directory = scratch_folder("failure_initial_nan");
  // A field with an initial value and no rate: at x0 = -1, sqrt(x.x) is not a number.
  auto simulation = make_simulation(
      {oscillator_case(),
       {{"<field name=\"v\"", "<field name=\"h\"/>\n    <field name=\"v\""},
        {"  </particles>", "    <initial field=\"h\">sqrt(x.x)</initial>\n  </particles>"}},
       {{"x0", "-1"}}},
      options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  ASSERT_EQ(result.status, time::RunStatus::NumericalFailure);
  EXPECT_EQ(result.message,
            "numerical failure in the initial state (t = 0, after the initial values and the "
            "<initialise> groups): field 'h' is not finite at particle id 0, position (-1)");
  EXPECT_EQ(result.step, 0u);
  EXPECT_EQ(result.last_checkpoint, "");
  EXPECT_EQ(simulation->output().frames_written(), 0);
  EXPECT_FALSE(std::filesystem::exists(simulation->output().collection_path()));
  EXPECT_FALSE(std::filesystem::exists(options.output_directory + "/checkpoints"));
}

/// A 1D case of 4 particles and one step of 0.1 whose only group is `group`; h starts at 5.
std::string one_group_case(const std::string& group) {
  return R"(<case dimension="1">
  <parameters> <parameter name="dx">0.25</parameter> </parameters>
  <domain lower="-1" upper="1"/>
  <fields> <field name="h"/> <field name="g"/> <field name="R"/> <field name="V"/> </fields>
  <particles name="water" spacing="dx">
    <box lower="-0.5" upper="0.5"/>
    <initial field="h">5</initial> <initial field="R">0.5</initial> <initial field="V">dx</initial>
  </particles>
  <equations> <group name="a">)" + group + R"(</group> </equations>
  <integrator end_time="0.1"><time_step>0.1</time_step></integrator>
  <output frames="1"/>
</case>
)";
}

/// The values of field `name` after running `simulation` to its end.
std::vector<double> values_at_end(time::Simulation& simulation, const std::string& name) {
  EXPECT_EQ(simulation.run().status, time::RunStatus::Finished);
  const double* values = simulation.store().component(simulation.field(name), 0);
  return {values, values + simulation.store().real_count()};
}

TEST(GroupSemantics, EquationsForOneFieldApplyInOrderEachSeeingTheOneBefore) {
  // Pointwise and pair equations mixed: g = 1, h = g + 1 = 2, g = 10 h = 20, h = g + sum(0) = 20.
  auto simulation = make_simulation_from_text(
      "equations_in_order",
      one_group_case("<equation field=\"g\">1</equation> <equation field=\"h\">g + 1</equation>"
                     "<equation field=\"g\">h*10</equation>"
                     "<equation field=\"h\">g + sum(0*h_j*W(R_i))</equation>"));
  ASSERT_TRUE(simulation);
  for (double h : values_at_end(*simulation, "h")) EXPECT_EQ(h, 20.0);
}

TEST(GroupSemantics, AnEquationBeforeTheRateOfItsFieldIsWhatTheRateAdvances) {
  // h = 1, then d(h)/dt = h over one step of 0.1 (symplectic Euler): h = 1 + 0.1 * 1.
  auto simulation = make_simulation_from_text(
      "equation_then_rate", one_group_case("<equation field=\"h\">1</equation> <rate field=\"h\">h</rate>"));
  ASSERT_TRUE(simulation);
  for (double h : values_at_end(*simulation, "h")) EXPECT_EQ(h, 1.0 + 0.1 * 1.0);
}

/// The failure message of the oscillator run whose <time_step> is `time_step` from t = 0.5 on.
std::string failure_with_time_step(const std::string& name, const std::string& time_step) {
  time::RunOptions options;
  options.output_directory = scratch_folder(name);
  auto simulation = make_simulation(
      {oscillator_case(), {{"<time_step>step</time_step>", "<time_step>0.5 > t ? step : " + time_step + "</time_step>"}}, {}},
      options);
  if (!simulation) return "no simulation";
  const time::RunResult result = simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::NumericalFailure);
  EXPECT_GE(result.time, 0.5);
  return result.message;
}

TEST(RunFailure, TimeStepThatIsNotANumberIsSaidSo) {
  const std::string message = failure_with_time_step("failure_nan_step", "sqrt(-1)");
  EXPECT_NE(message.find("the time step (the value of <time_step>) is nan: not a number"), std::string::npos)
      << message;
  EXPECT_EQ(message.find("below 1e-12"), std::string::npos) << message;
}

TEST(RunFailure, InfiniteTimeStepIsSaidSo) {
  const std::string message = failure_with_time_step("failure_inf_step", "1/(t - t)");
  EXPECT_NE(message.find("the time step (the value of <time_step>) is infinite"), std::string::npos)
      << message;
}

TEST(RunFailure, NegativeTimeStepIsSaidSo) {
  const std::string message = failure_with_time_step("failure_negative_step", "-step");
  EXPECT_NE(message.find("the time step (the value of <time_step>) is negative: -0.09"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace seiche::test
