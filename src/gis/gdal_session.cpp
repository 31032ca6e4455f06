#include "gdal_session.hpp"

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>

namespace seiche::gis {

void ensure_gdal_registered() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

QuietGdalErrors::QuietGdalErrors() {
  ensure_gdal_registered();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
}

QuietGdalErrors::~QuietGdalErrors() { CPLPopErrorHandler(); }

std::string QuietGdalErrors::last() const {
  const char* message = CPLGetLastErrorMsg();
  if (message == nullptr || *message == 0) return "";
  return std::string("; GDAL says: ") + message;
}

}  // namespace seiche::gis
