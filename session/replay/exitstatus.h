// The exit statuses of a run (asst4-headless, asst4 --script; docs/headless.md), on their own so that
// what reads them (the batch summary's reader in the grader) needs nothing else of a run.
#pragma once

constexpr int kExitOk = 0;
constexpr int kExitRuntimeError = 1;       // GL, shaders, a file that cannot be written: at the first one
constexpr int kExitBadInput = 2;           // command line, script, pose or expected file: before anything runs
constexpr int kExitExpectationFailed = 3;  // the run went to its end, and an expectation (or --strict) failed
// A stop signal N (SIGINT, SIGTERM, SIGHUP) ends a run with 128 + N.
