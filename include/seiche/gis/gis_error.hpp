#pragma once
/// \file
/// \brief The one error of the GIS library: a file that cannot be read as asked, with a message
/// that names the file and says why (the caller adds the case file's line).
#include <stdexcept>
#include <string>

namespace seiche::gis {

class GisError : public std::runtime_error {
 public:
  explicit GisError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace seiche::gis
