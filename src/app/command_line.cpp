#include "seiche/app/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "seiche/core/diagnostics.hpp"
#include "seiche/time/backend_choice.hpp"

namespace seiche::app {
namespace {

const std::vector<std::string> kRunOptions = {"-o", "--output", "--set", "--threads", "--end-time",
                                              "--max-steps", "--restart", "--checkpoint-every",
                                              "--keep-checkpoints", "--quiet", "--profile",
                                              "--backend"};
const std::vector<std::string> kCheckOptions = {"--set"};
/// The most threads --threads accepts.
constexpr std::int64_t kMaxThreads = 4096;

bool parse_integer(const std::string& text, std::int64_t& value) {
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && stop == end;
}

bool parse_number(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

std::string unknown_option(const std::string& option, const std::vector<std::string>& allowed,
                           const std::string& command) {
  std::string message = "unknown option '" + option + "' for 'seiche " + command + "'";
  const std::string close = closest_match(option, allowed);
  if (!close.empty()) message += "; did you mean '" + close + "'?";
  message += " (allowed: " + join_alternatives(allowed) + ")";
  return message;
}

ParsedCommandLine failure(std::string message) { return {std::nullopt, std::move(message)}; }

}  // namespace

std::string default_output_directory(const std::string& case_file) {
  return (std::filesystem::path("out") / std::filesystem::path(case_file).stem()).string();
}

ParsedCommandLine parse_command_line(const std::vector<std::string>& arguments) {
  CommandLine line;
  if (arguments.empty()) return failure("no command given; try 'seiche --help'");
  const std::string& first = arguments[0];
  if (first == "--version" || first == "-V") {
    if (arguments.size() > 1) return failure("'--version' takes no further arguments");
    line.command = Command::Version;
    return {line, {}};
  }
  if (first == "--help" || first == "-h" || first == "help") {
    line.command = Command::Help;
    return {line, {}};
  }
  if (first != "run" && first != "check") {
    std::string message = "unknown command '" + first + "'";
    const std::string close = closest_match(first, {"run", "check"});
    if (!close.empty()) message += "; did you mean '" + close + "'?";
    return failure(message + " (allowed: run, check, --version, --help)");
  }
  line.command = first == "run" ? Command::Run : Command::Check;
  const std::vector<std::string>& allowed = line.command == Command::Run ? kRunOptions : kCheckOptions;

  for (std::size_t k = 1; k < arguments.size(); ++k) {
    std::string option = arguments[k];
    if (option == "--help" || option == "-h") {
      line.command = Command::Help;
      return {line, {}};
    }
    if (option.empty() || option[0] != '-' || option == "-") {
      if (!line.case_file.empty())
        return failure("more than one case file given ('" + line.case_file + "' and '" + option +
                       "')");
      line.case_file = option;
      continue;
    }
    std::optional<std::string> inline_value;
    if (const std::size_t equals = option.find('='); option.rfind("--", 0) == 0 &&
                                                     equals != std::string::npos) {
      inline_value = option.substr(equals + 1);
      option = option.substr(0, equals);
    }
    if (std::find(allowed.begin(), allowed.end(), option) == allowed.end())
      return failure(unknown_option(option, allowed, first));
    if (option == "--quiet" || option == "--profile") {
      if (inline_value) return failure("'" + option + "' takes no value");
      (option == "--quiet" ? line.quiet : line.profile) = true;
      continue;
    }
    std::string value;
    if (inline_value) {
      value = *inline_value;
    } else {
      if (k + 1 >= arguments.size()) return failure("'" + option + "' needs a value");
      value = arguments[++k];
    }
    if (option == "-o" || option == "--output") {
      if (value.empty()) return failure("'-o' needs a folder name");
      line.output_directory = value;
    } else if (option == "--set") {
      const std::size_t equals = value.find('=');
      if (equals == std::string::npos || equals == 0)
        return failure("'--set " + value + "' is not of the form NAME=VALUE");
      line.sets.emplace_back(value.substr(0, equals), value.substr(equals + 1));
    } else if (option == "--threads") {
      std::int64_t threads = 0;
      if (!parse_integer(value, threads) || threads < 1 || threads > kMaxThreads)
        return failure("'--threads " + value + "': expected a whole number of threads from 1 to " +
                       std::to_string(kMaxThreads));
      line.threads = static_cast<int>(threads);
    } else if (option == "--end-time") {
      double end_time = 0.0;
      if (!parse_number(value, end_time) || end_time <= 0.0)
        return failure("'--end-time " + value + "': expected a positive time in seconds");
      line.end_time = end_time;
    } else if (option == "--max-steps") {
      std::int64_t steps = 0;
      if (!parse_integer(value, steps) || steps < 0)
        return failure("'--max-steps " + value + "': expected a whole number of steps, 0 or more");
      line.max_steps = steps;
    } else if (option == "--checkpoint-every" || option == "--keep-checkpoints") {
      std::int64_t count = 0;
      if (!parse_integer(value, count) || count < 0 || count > 1000000000)
        return failure("'" + option + " " + value + "': expected a whole number" +
                       (option == "--checkpoint-every" ? " of frames, 0 (only when the run stops) or more"
                                                       : " of checkpoints, 0 (keep all) or more"));
      (option == "--checkpoint-every" ? line.checkpoint_every : line.keep_checkpoints) =
          static_cast<int>(count);
    } else if (option == "--restart") {
      if (value.empty()) return failure("'--restart' needs a checkpoint file");
      line.restart = value;
    } else if (option == "--backend") {
      const std::vector<std::string> names(std::begin(time::kBackendNames),
                                           std::end(time::kBackendNames));
      const auto named = std::find(names.begin(), names.end(), value);
      if (named == names.end()) {
        std::string message = "'--backend " + value + "': unknown backend";
        const std::string close = closest_match(value, names);
        if (!close.empty()) message += "; did you mean '" + close + "'?";
        return failure(message + " (allowed: 'auto', 'bytecode' or 'native')");
      }
      line.backend = static_cast<time::BackendRequest>(named - names.begin());
    }
  }
  if (line.case_file.empty())
    return failure("'seiche " + first + "' needs a case file: seiche " + first + " CASE.xml");
  return {line, {}};
}

std::string usage_text() {
  return R"(Seiche: an SPH particle solver whose physics lives in the case file.

usage:
  seiche run CASE.xml [options]    run a case, writing ParaView files (.pvd/.vtp) and CSV tables
  seiche check CASE.xml [--set NAME=VALUE]...
                                   parse, validate and compile; print the plan; allocate nothing
  seiche --version                 print the version
  seiche --help                    print this text

options of 'run':
  -o DIR                 output folder (default out/<case-name>/, created if missing)
  --set NAME=VALUE       override a <parameter> of the case (repeatable; VALUE is an expression)
  --threads N            OpenMP threads (default: all cores; results are identical for any N)
  --end-time T           stop at time T, keeping the case's step and output schedule
  --max-steps N          stop after N steps of this run
  --restart CHECKPOINT   continue from a checkpoint of the same case and --set values
  --checkpoint-every N   a checkpoint every N frames (default: the case's checkpoint_every, 1;
                         0: only when the run stops)
  --keep-checkpoints N   keep the last N checkpoints this run writes (default 2; 0: all)
  --quiet                no progress bar or per-frame lines (warnings and errors still show)
  --profile              print where the run's time went (phases, kinds of work, iterations)
  --backend B            auto (default), bytecode or native: how the equations are evaluated;
                         native compiles the pair sums to machine code with the system compiler
                         (cached), auto does so when the run is long; results are bitwise equal

exit codes: 0 success, 1 internal error, 2 invalid case or arguments, 3 numerical failure.
OMP_WAIT_POLICY: passive unless set (seiche re-executes itself with it). See docs/cli.md.
)";
}

}  // namespace seiche::app
