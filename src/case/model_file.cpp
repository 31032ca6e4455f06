#include "model_file.hpp"

#include <cstdlib>
#include <filesystem>

namespace seiche::case_reader {
namespace {

namespace fs = std::filesystem;

bool is_file(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

/// The path as messages show it: relative to the working folder when it lies below it.
std::string shown(const fs::path& path) {
  std::error_code error;
  const fs::path relative = fs::proximate(path, error);
  const std::string text = relative.lexically_normal().string();
  if (error || text.rfind("..", 0) == 0) return path.lexically_normal().string();
  return text;
}

std::string folder_of(const std::string& case_file) {
  const fs::path folder = fs::path(case_file).parent_path();
  return folder.empty() ? "." : folder.string();
}

}  // namespace

std::vector<std::string> model_search_folders(const std::string& case_file) {
  std::vector<std::string> folders{folder_of(case_file)};
  if (const char* path = std::getenv("SEICHE_MODEL_PATH")) {
    std::string list = path;
    for (std::size_t begin = 0; begin <= list.size();) {
      const std::size_t end = std::min(list.find(':', begin), list.size());
      if (end > begin) folders.push_back(list.substr(begin, end - begin));
      begin = end + 1;
    }
  }
#ifdef SEICHE_SOURCE_MODELS_DIR
  folders.push_back(SEICHE_SOURCE_MODELS_DIR);
#endif
#ifdef SEICHE_INSTALLED_MODELS_DIR
  folders.push_back(SEICHE_INSTALLED_MODELS_DIR);
#endif
  return folders;
}

std::string find_model_file(const std::string& reference, const std::string& case_file,
                            std::vector<std::string>& searched) {
  searched.clear();
  const bool is_path = reference.size() > 4 && reference.compare(reference.size() - 4, 4, ".xml") == 0;
  if (is_path) {
    const fs::path path = fs::path(reference).is_absolute() ? fs::path(reference)
                                                            : fs::path(folder_of(case_file)) / reference;
    searched.push_back(shown(path));
    return is_file(path) ? shown(path) : "";
  }
  for (const std::string& folder : model_search_folders(case_file)) {
    const fs::path path = fs::path(folder) / (reference + ".xml");
    searched.push_back(shown(path));
    if (is_file(path)) return shown(path);
  }
  return "";
}

}  // namespace seiche::case_reader
