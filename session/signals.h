// SIGINT, SIGTERM and SIGHUP (Ctrl-C, kill, a closed terminal) for both programs: the handler only
// records which signal came; the program's own loop asks for it between events, writes --state-out
// and exits with the conventional status 128 + the signal's number (130, 143, 129).
#pragma once

// Installs the handler for the three signals. With restartCalls, a system call the signal
// interrupts resumes (SA_RESTART: what X and GL calls in the window expect); without it, it fails
// with EINTR, so that the headless runner's blocking read of a script from stdin returns. SIGPIPE
// is ignored.
void catchStopSignals(bool restartCalls);

int stopSignal();                   // 0, or the number of the first of the three signals caught
bool stopRequested();               // stopSignal() != 0: a predicate for loops that can stop
const char* stopSignalName(int signalNumber);  // "SIGINT", "SIGTERM", "SIGHUP"
