#pragma once
/// \file
/// \brief Where a case's model file is (docs/models.md, "Where models are found").
#include <string>
#include <vector>

namespace seiche::case_reader {

/// The folders searched for a model named NAME (the file NAME.xml), in order: the case file's
/// folder, each folder of the environment variable SEICHE_MODEL_PATH (separated by ':'), the
/// source tree's models/ folder and the installed one (both compiled in).
std::vector<std::string> model_search_folders(const std::string& case_file);

/// The model file `reference` (from <case model="...">) names for the case at `case_file`: a
/// path ending in ".xml" is taken relative to the case file's folder (or as it is, when
/// absolute); a name is looked up in model_search_folders. Empty when no such file exists;
/// `searched` then lists the places tried.
std::string find_model_file(const std::string& reference, const std::string& case_file,
                            std::vector<std::string>& searched);

}  // namespace seiche::case_reader
