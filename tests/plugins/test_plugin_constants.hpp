#pragma once
// Constants shared by the test plugins and the tests that load them.

/// The build fingerprint bad_fingerprint_plugin claims (not this build's).
#define WCMPS_TEST_BAD_FINGERPRINT "gcc-1.0;libstdc++-cxx11abi0;eigen-0.0.0-align0-novec;nlohmann-0.0.0;real-float"
/// The API version bad_api_version_plugin claims.
#define WCMPS_TEST_BAD_API_VERSION 999u
