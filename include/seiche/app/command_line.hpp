#pragma once
/// \file
/// \brief The `seiche` command line (product.md, docs/cli.md), parsed into a value; a bad
/// argument is an error message, never an exit from inside the parser.
///
///   seiche run CASE.xml [-o DIR] [--set NAME=VALUE]... [--threads N] [--end-time T]
///              [--max-steps N] [--restart CHECKPOINT] [--quiet] [--profile]
///              [--backend auto|bytecode|native]
///   seiche check CASE.xml [--set NAME=VALUE]...
///   seiche --version | --help
/// Options take their value as the next argument or after '=' (`--threads=2`).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seiche/time/backend_choice.hpp"

namespace seiche::app {

enum class Command { Run, Check, Version, Help };

struct CommandLine {
  Command command = Command::Help;
  std::string case_file;
  std::string output_directory;  ///< empty: out/<case-stem>/
  std::vector<std::pair<std::string, std::string>> sets;  ///< --set NAME=VALUE, in order
  int threads = 0;               ///< 0: all cores
  std::optional<double> end_time;
  std::optional<std::int64_t> max_steps;
  std::string restart;
  std::optional<int> checkpoint_every;  ///< --checkpoint-every N (frames); unset: the case's
  std::optional<int> keep_checkpoints;  ///< --keep-checkpoints N; unset: 2
  bool quiet = false;
  bool profile = false;  ///< --profile: print the run's profile table at the end
  time::BackendRequest backend = time::BackendRequest::Auto;  ///< --backend
};

struct ParsedCommandLine {
  std::optional<CommandLine> command_line;
  std::string error;  ///< when command_line is empty: what is wrong, and what was allowed
};

/// \brief Parses the arguments after the program name.
ParsedCommandLine parse_command_line(const std::vector<std::string>& arguments);

/// \brief The --help text.
std::string usage_text();

/// \brief The default output folder of a case: `out/<stem of case_file>`.
std::string default_output_directory(const std::string& case_file);

}  // namespace seiche::app
