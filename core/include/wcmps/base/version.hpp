#pragma once
// Version information of the core library (the driver's --version and every run's output).
#include <string>

namespace wcmps {

/// Semantic version of wcmps, e.g. "0.1.0".
const char* version();
/// Git revision the core was built from ("unknown" outside a git checkout).
const char* git_revision();
/// Compiler and standard library the core was built with.
std::string compiler_description();
/// Threads OpenMP will use by default.
int available_threads();

}  // namespace wcmps
