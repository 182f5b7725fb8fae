// Batch runs: many scripts in one asst4-headless process, each with a fresh App on one shared GL
// context (offscreen_run.h's OffscreenRunGl), each into a folder of its own, with one summary line per
// script (batchsummary.h).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "session/replay/run.h"

// The logs a batch keeps in each script's folder: what the script's run printed on stdout and on
// stderr, byte for byte what the same run alone would print.
constexpr const char* kBatchStdoutName = "stdout.txt";
constexpr const char* kBatchStderrName = "stderr.txt";

struct BatchOptions {
  RunOptions each;                   // every option but the script and the folder, for every script
  std::vector<std::string> scripts;  // in the order they run
  std::string outDir;                // script S writes into outDir/<S's file name without extension>
};

// The folder name of each script (its file name without the extension), or a message saying why
// the list cannot be run: empty, stdin ("-"), or two scripts that would share a folder.
std::vector<std::string> batchFolderNames(const std::vector<std::string>& scripts, std::string& problem);

// Runs every script, in order, as runHeadless(options.each with script S and outDir/NAME) would,
// whatever earlier scripts did. Prints to summary one JSON line per script as it finishes, then one
// for the batch (batchsummary.h). Errors of the batch itself (a
// bad list, no --out-dir folder) go to err. Returns 0 if every script passed, else 2 if any had
// bad input, else 1 if any had a runtime error, else 3 (expectations failed). A stop signal ends
// the script it comes in as a run alone ends (its state written) and the batch after it: 128 + N.
int runBatch(const BatchOptions& options, std::ostream& summary, std::ostream& err);
