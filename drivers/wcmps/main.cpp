// wcmps: the driver. Maps errors to the documented exit codes:
// 0 done, 2 bad input, 3 numerical failure, 4 I/O failure (1: internal error).
#include "cli.hpp"
#include "wait_policy.hpp"

#include "wcmps/base/errors.hpp"

#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  using namespace wcmps;
  cli::apply_wait_policy(argc, argv);  // before OpenMP runs anything (it may start the driver again)
  // A file that reaches `ulimit -f` fails its write with EFBIG, an I/O failure (exit 4, the
  // temporary file removed), instead of the silent SIGXFSZ that killed the run mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    const cli::Options o = cli::parse(argc, argv);
    if (o.command == "help") {
      std::fputs(cli::usage(), stdout);
      return exit_ok;
    }
    if (o.command == "version") return cli::version_command();
    if (o.command == "plugins") return cli::plugins_command(o);
    if (o.command == "check") return cli::check_command(o);
    if (o.command == "sweep") return cli::sweep_command(o);
    return cli::run_command(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "wcmps: error: %s\n", e.what());
    return exit_bad_input;
  } catch (const NumericalError& e) {
    spdlog::error("numerical failure: {}", e.what());
    std::fprintf(stderr, "wcmps: numerical failure: %s\n", e.what());
    return exit_numerical;
  } catch (const IoError& e) {
    spdlog::error("I/O failure: {}", e.what());  // into log.txt too, where the run has one
    std::fprintf(stderr, "wcmps: I/O failure: %s\n", e.what());
    return exit_io;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wcmps: internal error: %s\n", e.what());
    return 1;
  }
}
