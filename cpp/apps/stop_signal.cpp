#include "stop_signal.hpp"

#include <csignal>

namespace terraclean::apps {

namespace {

volatile std::sig_atomic_t received_signal = 0;

extern "C" void note_stop_signal(int signal_number) { received_signal = signal_number; }

}  // namespace

void install_stop_signals() {
  struct sigaction action {};
  action.sa_handler = &note_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() { return received_signal != 0; }

int stop_signal() { return received_signal; }

}  // namespace terraclean::apps
