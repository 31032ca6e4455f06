/// \file
/// \brief Smoke test of bench_native_cases (bench/bench_native_cases.cpp): in its `--tiny` mode
/// (heat_2d and lake_ellipse with a few hundred particles, one iteration per benchmark) it must
/// exit with 0 and report all 10 benchmarks (2 cases x 2 thread counts x compiled/native, and the
/// lake's list rebuild on 2 thread counts) without an error, i.e. its compiled and hand-written
/// steps agree to 1e-12 of each field's scale. With
/// --perturb-native (the native result moved by 1e-9 of its scale at one particle) the same run
/// must report the disagreement: exit 1 and every benchmark marked as an error. No time is
/// asserted.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct BenchmarkRun {
  int exit_status = -1;
  std::string json;  ///< the --benchmark_out file
  std::string log;   ///< stdout and stderr
};

BenchmarkRun run_tiny(const std::string& name, const std::string& extra) {
  const fs::path out = fs::path(SEICHE_BINARY_DIR) / "test_scratch" / "bench" / name;
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string command =
      std::string(SEICHE_NATIVE_CASES_BINARY) +
      " --tiny --benchmark_min_time=0 --benchmark_out=" + (out / "runs.json").string() +
      " --benchmark_out_format=json " + extra + " > " + (out / "log.txt").string() + " 2>&1";
  BenchmarkRun run;
  const int status = std::system(command.c_str());
  run.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto read = [](const fs::path& path) {
    std::ifstream file(path);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
  };
  run.json = read(out / "runs.json");
  run.log = read(out / "log.txt");
  return run;
}

int count(const std::string& text, const std::string& needle) {
  int found = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size()))
    ++found;
  return found;
}

TEST(NativeCasesBenchmark, TinyRunAgreesAndReportsEveryBenchmark) {
  const BenchmarkRun run = run_tiny("native_cases", "");
  EXPECT_EQ(run.exit_status, 0) << run.log;
  EXPECT_EQ(count(run.json, "\"run_name\""), 10) << run.json;
  EXPECT_EQ(count(run.json, "\"error_occurred\": true"), 0) << run.log;
  for (const char* name :
       {"heat_2d/dx=0.06/Compiled", "heat_2d/dx=0.06/Native", "lake_ellipse/dx=80/Compiled",
        "lake_ellipse/dx=80/Native", "lake_ellipse/dx=80/Lists"})
    EXPECT_EQ(count(run.json, std::string("\"run_name\": \"") + name), 2) << name;
  EXPECT_NE(run.log.find("compiled / native"), std::string::npos) << run.log;
}

TEST(NativeCasesBenchmark, PerturbedNativeResultIsReportedAsDisagreement) {
  const BenchmarkRun run = run_tiny("native_cases_perturbed", "--perturb-native");
  EXPECT_EQ(run.exit_status, 1) << run.log;
  EXPECT_EQ(count(run.json, "\"error_occurred\": true"), 10) << run.json;
  EXPECT_NE(run.log.find("compiled and native differ in T"), std::string::npos) << run.log;
  EXPECT_NE(run.log.find("compiled and native differ in x.x"), std::string::npos) << run.log;
}

}  // namespace
