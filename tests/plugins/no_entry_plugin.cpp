// Test plugin: a valid shared object that exports functions, but not the wcmps_plugin_entry
// symbol (one is misspelt). The loader must refuse it as "not a wcmps plugin".
extern "C" __attribute__((visibility("default"))) int wcmps_plugin_entry_v2() { return 2; }
extern "C" __attribute__((visibility("default"))) int wcmps_plugin_entri() { return 1; }
