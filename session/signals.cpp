// The stop signals (see signals.h), with POSIX sigaction. The handler writes one flag of type
// volatile sig_atomic_t, the only thing a handler may portably do.
#include "session/signals.h"

#include <csignal>
#include <initializer_list>

namespace {
volatile std::sig_atomic_t g_stopSignal = 0;

extern "C" void recordStopSignal(int signalNumber) {
  if (g_stopSignal == 0) g_stopSignal = signalNumber;
}
}  // namespace

void catchStopSignals(bool restartCalls) {
  struct sigaction action {};
  action.sa_handler = recordStopSignal;
  sigfillset(&action.sa_mask);
  action.sa_flags = restartCalls ? SA_RESTART : 0;
  for (int signalNumber : {SIGINT, SIGTERM, SIGHUP}) sigaction(signalNumber, &action, nullptr);
  // A reader of stdout that went away (`| tee` in a closed terminal) must not end the program
  // before it writes --state-out: writes to it fail instead.
  std::signal(SIGPIPE, SIG_IGN);
}

int stopSignal() { return g_stopSignal; }

bool stopRequested() { return g_stopSignal != 0; }

const char* stopSignalName(int signalNumber) {
  switch (signalNumber) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}
