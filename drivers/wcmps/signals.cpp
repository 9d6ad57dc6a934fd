// The graceful stop (see signals.hpp).
#include "signals.hpp"

#include "wcmps/output/atomic_file.hpp"

#include <unistd.h>
#include <csignal>

namespace wcmps::cli {

namespace {

std::atomic<int> requested{0};

extern "C" void on_stop_signal(int sig) {
  int none = 0;
  if (requested.compare_exchange_strong(none, sig)) return;  // the first: the run stops after its step
  // The second: at once, with nothing half-written left behind.
  output::remove_temporary_files_now();
  ::_exit(128 + sig);
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress goes on; the run checks the flag after the step
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
}

const std::atomic<int>& stop_signal() { return requested; }

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

}  // namespace wcmps::cli
