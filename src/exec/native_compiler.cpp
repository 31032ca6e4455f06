/// \file
/// \brief The native backend's compiler driver and library cache (native_compiler.hpp).
#include "native_compiler.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace seiche::exec {
namespace {

const char* const kFlags[] = {"-std=c++20",      "-O3",          "-march=native",
                              "-ffp-contract=off", "-fno-math-errno", "-fno-trapping-math", "-fopenmp-simd",
                              "-fPIC",           "-shared",      "-w"};

std::string compiler() {
  const char* chosen = std::getenv("SEICHE_NATIVE_CXX");
  return chosen != nullptr && *chosen != '\0' ? chosen : SEICHE_NATIVE_CXX;
}

/// FNV-1a, 64 bits: a name for a source text that is the same in every run and build.
std::uint64_t fnv1a(const std::string& text, std::uint64_t hash = 14695981039346656037ull) {
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

/// What the library's code depends on besides its source: the compiler, the flags and the CPU
/// (-march=native), so a cache shared between machines never loads a library built for another.
std::string build_identity() {
  std::string identity = compiler();
  for (const char* flag : kFlags) identity += std::string(" ") + flag;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0 || line.rfind("flags", 0) == 0) {
      identity += "\n" + line;
      if (line.rfind("flags", 0) == 0) break;
    }
  return identity;
}

std::string environment_folder(const char* variable, const char* below) {
  const char* value = std::getenv(variable);
  if (value == nullptr || *value == '\0') return {};
  return std::string(value) + below;
}

/// Runs the compiler on `source_path` into `library_path`, its messages into `log_path`; true
/// when it succeeded.
bool run_compiler(const std::string& source_path, const std::string& library_path,
                  const std::string& log_path) {
  std::vector<std::string> arguments{compiler()};
  for (const char* flag : kFlags) arguments.emplace_back(flag);
  arguments.insert(arguments.end(), {"-o", library_path, source_path});
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t child = 0;
  const int spawned = posix_spawnp(&child, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    std::ofstream(log_path) << "cannot run the compiler '" << arguments[0] << "'\n";
    return false;
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// The first lines of the compiler's messages.
std::string log_head(const std::string& log_path) {
  std::ifstream log(log_path);
  std::string line, head;
  for (int k = 0; k < 6 && std::getline(log, line); ++k) head += line + "\n";
  return head;
}

NativeBuild load(const std::string& path, bool from_cache) {
  NativeBuild build;
  build.path = path;
  build.from_cache = from_cache;
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    build.failure = std::string("cannot load ") + path + ": " + dlerror();
  else
    build.library = std::make_shared<NativeLibrary>(handle);
  return build;
}

}  // namespace

NativeLibrary::~NativeLibrary() {
  dlclose(handle_);
}

void* NativeLibrary::symbol(const std::string& name) const {
  return dlsym(handle_, name.c_str());
}

std::string native_cache_folder() {
  std::vector<std::string> choices;
  for (std::string folder : {environment_folder("SEICHE_NATIVE_CACHE", ""),
                             environment_folder("XDG_CACHE_HOME", "/seiche/native"),
                             environment_folder("HOME", "/.cache/seiche/native")})
    if (!folder.empty()) choices.push_back(folder);
  // Without a home (or an unwritable one): a folder of this user under the system's temp folder.
  std::error_code error;
  const std::filesystem::path temporary = std::filesystem::temp_directory_path(error);
  if (!error)
    choices.push_back((temporary / ("seiche-native-" + std::to_string(getuid()))).string());
  for (const std::string& folder : choices) {
    std::filesystem::create_directories(folder, error);
    if (std::filesystem::is_directory(folder, error) && access(folder.c_str(), W_OK) == 0)
      return folder;
    if (folder == choices.front() && !environment_folder("SEICHE_NATIVE_CACHE", "").empty())
      return {};  // the folder the user named is not usable: say so rather than use another
  }
  return {};
}

NativeBuild build_native_library(const std::string& source) {
  const std::string folder = native_cache_folder();
  if (folder.empty())
    return NativeBuild{nullptr, {}, false, 0.0,
                       "no writable cache folder for the library (SEICHE_NATIVE_CACHE, "
                       "XDG_CACHE_HOME, HOME or the temp folder)"};
  char name[32];
  std::snprintf(name, sizeof name, "%016llx",
                static_cast<unsigned long long>(fnv1a(source, fnv1a(build_identity()))));
  const std::string stem = folder + "/" + name;
  if (std::filesystem::exists(stem + ".so")) {
    NativeBuild cached = load(stem + ".so", true);
    if (cached.library) return cached;
  }
  // Temporary names of this process: a run compiling the same source at once writes its own.
  const std::string unique = stem + "." + std::to_string(getpid());
  std::ofstream(unique + ".cpp") << source;
  const auto start = std::chrono::steady_clock::now();
  const bool compiled = run_compiler(unique + ".cpp", unique + ".so", unique + ".log");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code error;
  NativeBuild build;
  if (compiled) {
    std::filesystem::rename(unique + ".cpp", stem + ".cpp", error);  // kept beside it, to read
    std::filesystem::rename(unique + ".so", stem + ".so", error);
    build = error ? NativeBuild{nullptr, {}, false, 0.0, "cannot write " + stem + ".so"}
                  : load(stem + ".so", false);
  } else {
    // The refused source stays (one per source text), for a bug report.
    std::filesystem::rename(unique + ".cpp", stem + ".failed.cpp", error);
    build.failure = "the compiler failed on " + stem + ".failed.cpp:\n" + log_head(unique + ".log");
  }
  build.compile_seconds = seconds;
  for (const char* suffix : {".cpp", ".so", ".log"}) std::filesystem::remove(unique + suffix, error);
  return build;
}

}  // namespace seiche::exec
