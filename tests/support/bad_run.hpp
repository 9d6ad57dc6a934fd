#pragma once
// The bad-input contract of `wcmps run`, shared by the driver's tests: exit 2, "wcmps: error: " on
// stderr naming every part, the output folder not created, nothing set up to run.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace wcmps::testing {

/// Runs `wcmps run SCENE -o OUT extra...` into a fresh OUT and checks the bad-input contract.
inline DriverResult expect_bad_run(const std::filesystem::path& scene, const std::vector<std::string>& extra,
                                   const std::vector<std::string>& parts, const DriverOptions& options = {}) {
  const OutputTestFolder tmp("bad_scene");
  const std::filesystem::path out = tmp / "out";
  std::vector<std::string> args{"run", scene.string(), "-o", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const DriverResult r = run_driver(args, options);
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("wcmps: error: ", 0) == 0);
  for (const auto& p : parts) WCMPS_CHECK_CONTAINS(r.err, p);
  CHECK_FALSE(std::filesystem::exists(out));
  WCMPS_CHECK_NOT_CONTAINS(r.out, "initial time step");  // nothing was set up to run
  CHECK(tmp.entries().empty());
  return r;
}

}  // namespace wcmps::testing
