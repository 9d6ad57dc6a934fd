// Test plugin: a shared object without a manifest whose constructor aborts the process the moment
// it is opened (as a broken or hostile library in a plugin folder would). A scene that names only
// models found elsewhere must never open it; a look-up that does names the file before it dies.
#include <cstdlib>

namespace {
__attribute__((constructor)) void boom() { std::abort(); }
}  // namespace
