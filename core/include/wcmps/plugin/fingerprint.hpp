#pragma once
// The build fingerprint: what must match between the host and a plugin for the C++ objects they
// exchange to have the same layout (compiler, standard library ABI, Eigen and nlohmann-json
// versions and settings, scalar type). It is a string literal built from macros, so each side
// records the values it was compiled with; the loader refuses a plugin whose string differs.
#include "wcmps/base/real.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <type_traits>

#define WCMPS_FP_STR2(x) #x
#define WCMPS_FP_STR(x) WCMPS_FP_STR2(x)

#if defined(__clang__)
#define WCMPS_FP_COMPILER "clang-" WCMPS_FP_STR(__clang_major__) "." WCMPS_FP_STR(__clang_minor__)
#elif defined(__GNUC__)
#define WCMPS_FP_COMPILER "gcc-" WCMPS_FP_STR(__GNUC__) "." WCMPS_FP_STR(__GNUC_MINOR__)
#else
#define WCMPS_FP_COMPILER "unknown-compiler"
#endif

#if defined(_GLIBCXX_USE_CXX11_ABI)
#define WCMPS_FP_STDLIB "libstdc++-cxx11abi" WCMPS_FP_STR(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define WCMPS_FP_STDLIB "libc++-" WCMPS_FP_STR(_LIBCPP_ABI_VERSION)
#else
#define WCMPS_FP_STDLIB "unknown-stdlib"
#endif

#if defined(EIGEN_DONT_VECTORIZE)
#define WCMPS_FP_EIGEN_VEC "novec"
#else
#define WCMPS_FP_EIGEN_VEC "vec"
#endif

#define WCMPS_FP_EIGEN                                                                               \
  "eigen-" WCMPS_FP_STR(EIGEN_WORLD_VERSION) "." WCMPS_FP_STR(EIGEN_MAJOR_VERSION) "." WCMPS_FP_STR( \
      EIGEN_MINOR_VERSION) "-align" WCMPS_FP_STR(EIGEN_MAX_STATIC_ALIGN_BYTES) "-" WCMPS_FP_EIGEN_VEC

#define WCMPS_FP_JSON                                                     \
  "nlohmann-" WCMPS_FP_STR(NLOHMANN_JSON_VERSION_MAJOR) "." WCMPS_FP_STR( \
      NLOHMANN_JSON_VERSION_MINOR) "." WCMPS_FP_STR(NLOHMANN_JSON_VERSION_PATCH)

#define WCMPS_FP_REAL "real-double"

/// The fingerprint of the translation unit that expands it.
#define WCMPS_BUILD_FINGERPRINT \
  WCMPS_FP_COMPILER ";" WCMPS_FP_STDLIB ";" WCMPS_FP_EIGEN ";" WCMPS_FP_JSON ";" WCMPS_FP_REAL

static_assert(std::is_same_v<wcmps::Real, double>, "WCMPS_FP_REAL must name the scalar type");

namespace wcmps {
/// The host's fingerprint (compiled into the core library).
const char* host_build_fingerprint();
}  // namespace wcmps
