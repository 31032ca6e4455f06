#pragma once
/// \file
/// \brief Builds generated C++ into a shared library with the system compiler and loads it, with
/// a cache: a library is compiled once per source text, compiler and machine, and reused by every
/// later run (native_backend.cpp).
///
/// The compiler is the one Seiche was built with, or $SEICHE_NATIVE_CXX. Flags: -O3 -march=native
/// (the library runs on the machine that compiled it), -ffp-contract=off (no fused multiply-add:
/// every operation rounds as the bytecode's), -fno-math-errno and -fno-trapping-math (as the
/// kernel files: they change no value), -fopenmp-simd, -fPIC -shared, -std=c++20.
/// The cache is $SEICHE_NATIVE_CACHE, else $XDG_CACHE_HOME/seiche/native, else
/// $HOME/.cache/seiche/native, else (no usable home) $TMPDIR/seiche-native-UID. A library is written under a temporary name and renamed into place,
/// so runs that compile the same source at once never load a half-written file.
#include <memory>
#include <string>

namespace seiche::exec {

/// A loaded shared library; unloaded when the last copy of its handle goes.
class NativeLibrary {
 public:
  explicit NativeLibrary(void* handle) : handle_(handle) {}
  ~NativeLibrary();
  NativeLibrary(const NativeLibrary&) = delete;
  NativeLibrary& operator=(const NativeLibrary&) = delete;
  /// The address of an `extern "C"` symbol, or null.
  void* symbol(const std::string& name) const;

 private:
  void* handle_;
};

struct NativeBuild {
  std::shared_ptr<NativeLibrary> library;  ///< null when the build failed
  std::string path;                        ///< the library file
  bool from_cache = false;                 ///< loaded without compiling
  double compile_seconds = 0.0;
  std::string failure;  ///< why there is no library (the compiler's first lines)
};

/// Compiles `source` (or finds it in the cache) and loads it.
NativeBuild build_native_library(const std::string& source);

/// The cache folder (created if missing); empty when none can be made, or when
/// $SEICHE_NATIVE_CACHE names one that cannot be written.
std::string native_cache_folder();

}  // namespace seiche::exec
