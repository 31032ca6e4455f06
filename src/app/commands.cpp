#include "seiche/app/commands.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>

#include "seiche/app/progress.hpp"
#include "seiche/app/wait_policy.hpp"
#include "seiche/case/case_reader.hpp"
#include "seiche/expr/compiler.hpp"
#include "seiche/io/atomic_file.hpp"
#include "seiche/time/simulation.hpp"

#ifndef SEICHE_VERSION
#define SEICHE_VERSION "unknown"
#endif

namespace seiche::app {
namespace {

void print_diagnostics(const DiagnosticSink& diagnostics) {
  std::fputs(diagnostics.format_all().c_str(), stderr);
  std::fflush(stderr);
}

struct CompiledCase {
  Model model;
  plan::Plan plan;
  std::string hash;
  std::vector<std::pair<std::string, std::string>> data_files;  ///< (path, hash): RunOptions'
};

/// (path relative to the case file's folder, hash of the bytes) of each data file, once each.
std::vector<std::pair<std::string, std::string>> data_file_hashes(const Model& model) {
  const std::filesystem::path folder = std::filesystem::path(model.file).parent_path();
  std::vector<std::pair<std::string, std::string>> hashes;
  for (const std::string& file : model.data_files) {
    const std::filesystem::path path(file);
    const std::string shown =
        folder.empty() || path.is_absolute() ? file : path.lexically_relative(folder).string();
    if (std::any_of(hashes.begin(), hashes.end(), [&](const auto& entry) { return entry.first == shown; }))
      continue;
    std::string reason;
    hashes.emplace_back(shown, content_hash(read_text_file(file, reason).value_or("")));
  }
  return hashes;
}

/// Reads, validates and compiles the case; prints every diagnostic (warnings too).
std::optional<CompiledCase> compile_case(const CommandLine& line) {
  DiagnosticSink diagnostics;
  std::string reason;
  const std::optional<std::string> text = read_text_file(line.case_file, reason);
  if (!text) {
    diagnostics.error({line.case_file, 0, 0}, "cannot read the case file: " + reason);
    print_diagnostics(diagnostics);
    return std::nullopt;
  }
  CaseOverrides overrides{line.sets};
  // The text read here is the text validated and hashed: one read of the file.
  std::optional<Model> model = read_case_text(*text, line.case_file, overrides, diagnostics);
  std::optional<plan::Plan> plan;
  if (model) plan = expr::compile_model(*model, diagnostics);
  print_diagnostics(diagnostics);
  if (!model || !plan) return std::nullopt;
  // The hash covers the model file too: a checkpoint of a run with another model is refused.
  // The data files (series, rasters, shorelines) have a hash each, so that a restart on changed
  // data can name the file.
  // Comments and layout are not part of the run's identity (canonical_case_text).
  std::string hashed = canonical_case_text(*text);
  if (!model->model_source.file.empty())
    hashed += canonical_case_text(read_text_file(model->model_source.file, reason).value_or(""));
  std::vector<std::pair<std::string, std::string>> data_files = data_file_hashes(*model);
  return CompiledCase{std::move(*model), std::move(*plan), case_hash(hashed, overrides),
                      std::move(data_files)};
}

/// The --profile table on stdout (run.log has it too).
void print_profile(const CommandLine& line, const time::Simulation& simulation) {
  if (!line.profile) return;
  std::printf("\n%s", time::profile_table(simulation.profile()).c_str());
  std::fflush(stdout);
}

int all_cores() { return std::max(1, omp_get_num_procs()); }

}  // namespace

const char* version() { return SEICHE_VERSION; }

int check_command(const CommandLine& line) {
  const std::optional<CompiledCase> compiled = compile_case(line);
  if (!compiled) return kInvalidInput;
  std::fputs(describe_case_values(compiled->model).c_str(), stdout);
  std::fputs(compiled->plan.describe().c_str(), stdout);
  return kSuccess;
}

int run_command(const CommandLine& line, const std::string& invocation) {
  if (line.profile && !exec::kProfilingCompiled) {
    std::fprintf(stderr, "seiche: error: '--profile': this seiche was built without the profile "
                         "hooks (cmake -DSEICHE_PROFILING=OFF); rebuild with ON to use it\n");
    return kInvalidInput;
  }
  std::optional<CompiledCase> compiled = compile_case(line);
  if (!compiled) return kInvalidInput;
  const int threads = line.threads > 0 ? line.threads : all_cores();
  omp_set_num_threads(threads);

  time::RunOptions options;
  options.output_directory =
      line.output_directory.empty() ? default_output_directory(line.case_file) : line.output_directory;
  options.stop_time = line.end_time.value_or(0.0);
  options.max_steps = line.max_steps.value_or(-1);
  options.threads = threads;
  options.restart_file = line.restart;
  options.checkpoint_every = line.checkpoint_every.value_or(-1);
  options.keep_checkpoints = line.keep_checkpoints.value_or(2);
  options.case_hash = compiled->hash;
  options.data_files = compiled->data_files;
  options.profile = line.profile;
  options.backend = line.backend;
  options.log_header = {std::string("seiche ") + version(), "command: " + invocation,
                        wait_policy_note()};
  for (const auto& [name, value] : line.sets) options.log_header.push_back("--set " + name + "=" + value);

  DiagnosticSink diagnostics;
  std::unique_ptr<time::Simulation> simulation = time::Simulation::create(
      std::move(compiled->model), std::move(compiled->plan), options, diagnostics);
  print_diagnostics(diagnostics);
  if (!simulation) return kInvalidInput;

  const ProgressReporter::Style style = line.quiet ? ProgressReporter::Style::Quiet
                                        : isatty(STDOUT_FILENO) ? ProgressReporter::Style::Bar
                                                                : ProgressReporter::Style::Lines;
  ProgressReporter progress(style, stdout, stderr);
  const time::RunResult result = simulation->run(&progress);
  progress.finish();
  const std::string collection = simulation->output().collection_path();
  if (result.status == time::RunStatus::NumericalFailure) {
    print_profile(line, *simulation);
    std::fprintf(stderr, "%s: error: %s\n", line.case_file.c_str(), result.message.c_str());
    if (result.last_checkpoint.empty()) {
      std::fprintf(stderr, "%s: note: no frame or checkpoint was written\n", line.case_file.c_str());
      return kNumericalFailure;
    }
    std::fprintf(stderr, "%s: note: the last good state (t = %.10g, step %llu) is in %s and %s\n",
                 line.case_file.c_str(), result.time,
                 static_cast<unsigned long long>(result.step), collection.c_str(),
                 result.last_checkpoint.c_str());
    return kNumericalFailure;
  }
  if (!line.quiet)
    std::printf("%s at t = %.10g after %llu steps; ParaView files: %s\n",
                time::describe(result.status), result.time,
                static_cast<unsigned long long>(result.step), collection.c_str());
  print_profile(line, *simulation);
  return kSuccess;
}

int seiche_main(const std::vector<std::string>& arguments) {
  const ParsedCommandLine parsed = parse_command_line(arguments);
  if (!parsed.command_line) {
    std::fprintf(stderr, "seiche: error: %s\n", parsed.error.c_str());
    return kInvalidInput;
  }
  const CommandLine& line = *parsed.command_line;
  try {
    switch (line.command) {
      case Command::Version: std::printf("seiche %s\n", version()); return kSuccess;
      case Command::Help: std::fputs(usage_text().c_str(), stdout); return kSuccess;
      case Command::Check: return check_command(line);
      case Command::Run: {
        std::string invocation = "seiche";
        for (const std::string& argument : arguments) invocation += " " + argument;
        return run_command(line, invocation);
      }
    }
  } catch (const io::IoError& error) {  // a full disk, a file size limit, ...
    std::fprintf(stderr, "seiche: error: %s; what was written before it is intact\n", error.what());
    return kInternalError;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "seiche: internal error: %s\n", error.what());
    return kInternalError;
  }
  return kInternalError;
}

}  // namespace seiche::app
