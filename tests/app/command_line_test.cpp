// Parsing of the `seiche` command line (include/seiche/app/command_line.hpp).
#include "seiche/app/command_line.hpp"

#include <gtest/gtest.h>

namespace seiche::app {
namespace {

CommandLine parse_ok(const std::vector<std::string>& arguments) {
  const ParsedCommandLine parsed = parse_command_line(arguments);
  EXPECT_TRUE(parsed.command_line.has_value()) << parsed.error;
  return parsed.command_line.value_or(CommandLine{});
}

std::string parse_error(const std::vector<std::string>& arguments) {
  const ParsedCommandLine parsed = parse_command_line(arguments);
  EXPECT_FALSE(parsed.command_line.has_value());
  return parsed.error;
}

TEST(CommandLine, RunWithEveryOption) {
  const CommandLine line =
      parse_ok({"run", "lake.xml", "-o", "results", "--set", "dx=10", "--set=wx=-5", "--threads",
                "2", "--end-time", "3600", "--max-steps=50", "--restart", "c.chk", "--quiet",
                "--backend", "bytecode"});
  EXPECT_EQ(line.command, Command::Run);
  EXPECT_EQ(line.case_file, "lake.xml");
  EXPECT_EQ(line.output_directory, "results");
  ASSERT_EQ(line.sets.size(), 2u);
  EXPECT_EQ(line.sets[0], std::make_pair(std::string("dx"), std::string("10")));
  EXPECT_EQ(line.sets[1], std::make_pair(std::string("wx"), std::string("-5")));
  EXPECT_EQ(line.threads, 2);
  EXPECT_EQ(line.end_time, 3600.0);
  EXPECT_EQ(line.max_steps, 50);
  EXPECT_EQ(line.restart, "c.chk");
  EXPECT_TRUE(line.quiet);
  EXPECT_EQ(line.backend, time::BackendRequest::Bytecode);
  EXPECT_EQ(parse_ok({"run", "lake.xml", "--backend=native"}).backend, time::BackendRequest::Native);
}

TEST(CommandLine, OptionsMayComeBeforeTheCaseFile) {
  const CommandLine line = parse_ok({"run", "--quiet", "case.xml"});
  EXPECT_EQ(line.case_file, "case.xml");
  EXPECT_TRUE(line.quiet);
  EXPECT_EQ(line.threads, 0);  // all cores
  EXPECT_FALSE(line.end_time.has_value());
  EXPECT_FALSE(line.max_steps.has_value());
  EXPECT_EQ(line.backend, time::BackendRequest::Auto);
}

TEST(CommandLine, CheckVersionAndHelp) {
  EXPECT_EQ(parse_ok({"check", "a.xml", "--set", "dx=2"}).command, Command::Check);
  EXPECT_EQ(parse_ok({"--version"}).command, Command::Version);
  EXPECT_EQ(parse_ok({"--help"}).command, Command::Help);
  EXPECT_EQ(parse_ok({"run", "--help"}).command, Command::Help);
}

TEST(CommandLine, DefaultOutputFolderIsOutSlashCaseStem) {
  EXPECT_EQ(default_output_directory("xml_cases/lake_ellipse.xml"), "out/lake_ellipse");
  EXPECT_EQ(default_output_directory("heat_2d.xml"), "out/heat_2d");
}

struct BadArguments {
  std::vector<std::string> arguments;
  std::string message_fragment;
};

TEST(CommandLine, BadArgumentsGiveAClearMessage) {
  const std::vector<BadArguments> table = {
      {{}, "no command"},
      {{"runn", "a.xml"}, "did you mean 'run'"},
      {{"run"}, "needs a case file"},
      {{"run", "a.xml", "b.xml"}, "more than one case file"},
      {{"run", "a.xml", "--thread", "2"}, "did you mean '--threads'"},
      {{"run", "a.xml", "--threads", "0"}, "a whole number of threads from 1 to 4096"},
      {{"run", "a.xml", "--threads", "65536"}, "'--threads 65536': expected a whole number of threads from 1 to 4096"},
      {{"run", "a.xml", "--threads", "two"}, "whole number"},
      {{"run", "a.xml", "--end-time", "-1"}, "positive time"},
      {{"run", "a.xml", "--end-time", "1s"}, "positive time"},
      {{"run", "a.xml", "--max-steps", "-3"}, "0 or more"},
      {{"run", "a.xml", "--checkpoint-every", "-1"},
       "'--checkpoint-every -1': expected a whole number of frames, 0 (only when the run stops) or more"},
      {{"run", "a.xml", "--keep-checkpoints", "two"},
       "'--keep-checkpoints two': expected a whole number of checkpoints, 0 (keep all) or more"},
      {{"run", "a.xml", "--checkpoint-evry", "2"}, "did you mean '--checkpoint-every'"},
      {{"run", "a.xml", "--set", "dx"}, "NAME=VALUE"},
      {{"run", "a.xml", "--set", "=3"}, "NAME=VALUE"},
      {{"run", "a.xml", "--set"}, "needs a value"},
      {{"run", "a.xml", "--quiet=yes"}, "takes no value"},
      {{"run", "a.xml", "--backend", "fast"},
       "'--backend fast': unknown backend (allowed: 'auto', 'bytecode' or 'native')"},
      {{"run", "a.xml", "--backend", "nativ"}, "did you mean 'native'"},
      {{"run", "a.xml", "--backend"}, "needs a value"},
      {{"check", "a.xml", "--threads", "2"}, "unknown option '--threads' for 'seiche check'"},
      {{"--version", "extra"}, "no further arguments"},
  };
  for (const BadArguments& row : table) {
    const std::string error = parse_error(row.arguments);
    EXPECT_NE(error.find(row.message_fragment), std::string::npos)
        << "error '" << error << "' lacks '" << row.message_fragment << "'";
  }
}

}  // namespace
}  // namespace seiche::app
