#pragma once
/// \file
/// \brief What every GDAL call of the library needs: the drivers registered (once), and GDAL's
/// own error messages captured instead of printed, so that they can become part of Seiche's.
#include <string>

namespace seiche::gis {

/// Registers GDAL's drivers once per process (thread-safe).
void ensure_gdal_registered();

/// While alive, GDAL errors of this thread are not printed; last() is the latest message.
class QuietGdalErrors {
 public:
  QuietGdalErrors();
  ~QuietGdalErrors();
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
  /// GDAL's latest error message on this thread ("" when none), with a "; " in front.
  std::string last() const;
};

}  // namespace seiche::gis
