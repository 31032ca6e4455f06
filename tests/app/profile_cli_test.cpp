// `seiche run --profile` through the binary on thacker_2d (a 2D case whose depth group is
// iterated, which the lake model's is not): the table's rows exist, the phases
// and the kinds of work each add up to at most the run's wall time (to the printed rounding),
// the iterations of the depth group match run.log's summary line, and without --profile only
// that line is written. No wall-clock figure is asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "seiche_command.hpp"

namespace seiche::app_test {
namespace {

const std::string kCase = std::string("'") + SEICHE_SOURCE_DIR + "/xml_cases/thacker_2d.xml'";
constexpr int kSteps = 20;
/// The table prints seconds to 4 decimals: each row is within this of its value.
constexpr double kRounding = 0.5e-4;

/// One section of the table: row name -> the numbers after it.
using Section = std::map<std::string, std::vector<double>>;

std::string trimmed(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(' '), end = text.find_last_not_of(' ');
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

/// The rows under the header line that starts with `title`, up to the next blank line.
Section section(const std::string& table, const std::string& title) {
  Section rows;
  std::istringstream lines(table);
  std::string line;
  bool inside = false;
  while (std::getline(lines, line)) {
    if (!inside) {
      inside = line.rfind(title, 0) == 0;
      continue;
    }
    if (trimmed(line).empty()) break;
    std::istringstream numbers(line.substr(40));
    std::vector<double> values;
    for (std::string word; numbers >> word;)
      if (word != "%") values.push_back(std::stod(word));
    rows[trimmed(line.substr(0, 40))] = values;
  }
  return rows;
}

/// The wall seconds of a row: the column before the share (the last but one number; the
/// per-call column of the work rows follows the share).
double seconds_of(const std::vector<double>& values, bool per_call_column) {
  return values.at(values.size() - (per_call_column ? 3 : 2));
}

/// The sum of the rows' wall times, less the rows named in `excluded`, checked against the wall.
void expect_within_wall(const Section& rows, const std::vector<std::string>& excluded,
                        bool per_call_column) {
  ASSERT_TRUE(rows.count("run wall")) << "no run wall row";
  const double wall = seconds_of(rows.at("run wall"), false);
  double sum = 0.0;
  int summed = 0;
  for (const auto& [name, values] : rows) {
    if (name == "run wall" || std::find(excluded.begin(), excluded.end(), name) != excluded.end())
      continue;
    sum += seconds_of(values, per_call_column);
    ++summed;
  }
  EXPECT_GT(wall, 0.0);
  EXPECT_LE(sum, wall + (summed + 1) * kRounding) << summed << " rows";
}

TEST(ProfileCli, TableRowsExistAndAddUpToAtMostTheWallTime) {
  const std::string where = scratch("profile_thacker");
  const Outcome run = run_seiche(where, "", "run " + kCase + " --threads 2 -o out "
                                 "--max-steps " + std::to_string(kSteps) + " --profile");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Section phases = section(run.out, "phase");
  for (const std::string name :
       {"group 'depth'", "group 'momentum'", "integrator updates", "time-step control",
        "state checks, last good state", "particle sorting", "output (frames, checkpoints)",
        "not timed"})
    EXPECT_TRUE(phases.count(name)) << name << " missing in\n" << run.out;
  expect_within_wall(phases, {"not timed"}, false);
  const Section work = section(run.out, "work (wherever it runs)");
  for (const std::string name : {"pair passes", "pointwise stages", "reductions",
                                 "neighbour builds", "neighbour refinements", "ghost updates",
                                 "particle sorting", "outside the stages"})
    EXPECT_TRUE(work.count(name)) << name << " missing in\n" << run.out;
  expect_within_wall(work, {"outside the stages"}, true);
  EXPECT_EQ(phases.at("time-step control").at(0), kSteps);
  EXPECT_NE(run.out.find("profile: " + std::to_string(kSteps) + " steps"), std::string::npos);

  // The depth group's iterations: the table's against run.log's summary line.
  const Section iterated = section(run.out, "iterated group");
  ASSERT_TRUE(iterated.count("depth")) << run.out;
  const std::vector<double>& depth = iterated.at("depth");  // runs, iterations, per run, max, capped
  EXPECT_EQ(depth.at(0), kSteps);
  const std::string log = slurp(where + "/out/run.log");
  const std::size_t summary = log.find("run: " + std::to_string(kSteps) + " steps in ");
  ASSERT_NE(summary, std::string::npos) << log;
  const std::size_t at = log.find("group 'depth': ", summary);
  ASSERT_NE(at, std::string::npos) << log;
  std::ostringstream counts;
  counts << "(" << static_cast<long long>(depth.at(1)) << " in " << kSteps << " runs, max "
         << static_cast<int>(depth.at(3)) << ", " << static_cast<long long>(depth.at(4))
         << " capped)";
  EXPECT_EQ(log.substr(log.find('(', at), counts.str().size()), counts.str()) << log;
  EXPECT_NE(log.find("pair passes"), std::string::npos) << "run.log has the table too";
}

TEST(ProfileCli, WithoutProfileOnlyTheSummaryLine) {
  const std::string where = scratch("profile_off");
  const Outcome run = run_seiche(where, "", "run " + kCase + " -o out --max-steps 5");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out.find("pair passes"), std::string::npos) << run.out;
  const std::string log = slurp(where + "/out/run.log");
  EXPECT_NE(log.find("run: 5 steps in "), std::string::npos) << log;
  EXPECT_NE(log.find("seiche run --profile shows where the time goes"), std::string::npos) << log;
  EXPECT_EQ(log.find("pair passes"), std::string::npos) << log;
}

TEST(ProfileCli, ProfileTakesNoValue) {
  const std::string where = scratch("profile_value");
  const Outcome run = run_seiche(where, "", "run " + kCase + " --profile=yes");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("seiche: error: '--profile' takes no value"), std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace seiche::app_test
