#pragma once
/// \file
/// \brief Test helper: runs the built `seiche` in a scratch folder with an environment prefix
/// (`env -u OMP_WAIT_POLICY`, ...), capturing its exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace seiche::app_test {

inline std::string slurp(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// A folder under the build tree, emptied for each use.
inline std::string scratch(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::path(SEICHE_BINARY_DIR) / "test_scratch" / "app" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

/// `cd WHERE && ENVIRONMENT seiche ARGUMENTS` (ENVIRONMENT: an `env ...` prefix or empty).
inline Outcome run_seiche(const std::string& where, const std::string& environment,
                          const std::string& arguments) {
  const std::string command = "cd '" + where + "' && " + environment + " '" + SEICHE_BINARY_DIR +
                              "/seiche' " + arguments + " > stdout.txt 2> stderr.txt";
  const int status = std::system(command.c_str());
  Outcome outcome;
  outcome.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.out = slurp(where + "/stdout.txt");
  outcome.err = slurp(where + "/stderr.txt");
  return outcome;
}

}  // namespace seiche::app_test
