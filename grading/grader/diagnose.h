// Naming the mistake: a failed check whose results are a seeded mistake's results on the same check
// (within the check's own tolerances) is "what happens when" that mistake is made. The mistakes'
// results are their signatures (grading/pipeline/signatures.sh): SIGNATURES/MISTAKE/what.txt, the
// mistake in the handout's words, and SIGNATURES/MISTAKE/CHECK/, the outputs of each check it fails
// and reason.txt, its run's reason for failing (normalisedReason; empty if the run itself succeeded).
// Two runs that both ended before writing any output match only when they ended for the same
// reason: a submission that crashes at start-up is not a mistake whose run stops at its first pick.
#pragma once

#include <string>
#include <vector>

#include "grading/grader/checkfile.h"

struct Diagnosis {
  std::string mistake;  // the signature's folder name, e.g. 05-As-without-inverse
  std::string what;     // its what.txt
};

// The file of a signature's check folder that holds its run's reason for failing.
inline constexpr const char* kSignatureReasonFile = "reason.txt";

// A run's reason for failing (CheckResult::reason, the grader's folders already named by their role)
// as signatures keep and compare it: its first line, each path that is left cut to its last part,
// and no process ID or address, so that where and when it ran do not matter.
std::string normalisedReason(const std::string& reason);

// The mistakes whose outputs on `check` the run's match, every expectation's: a script check's
// outputs are the files in `outputs` (expect-N.json / .png, as childScript names them), a probe's
// its output lines. When neither run wrote any of them, the run's `reason` (its CheckResult::reason)
// must be the mistake's, normalised, and not empty. None when signatures is "" or holds no mistake
// that failed the check.
std::vector<Diagnosis> diagnoseScript(const std::string& signatures, const Check& check, const std::string& outputs,
                                      const std::string& reason);
std::vector<Diagnosis> diagnoseProbe(const std::string& signatures, const Check& check,
                                     const std::vector<std::string>& lines, const std::string& reason);

// Keeps a failed run's outputs as a signature: the expect-N files of `outputs`, or the probe's lines,
// and the run's reason, normalised (kSignatureReasonFile), into folder (made if missing).
void keepScriptOutputs(const Check& check, const std::string& outputs, const std::string& reason,
                       const std::string& folder);
void keepProbeOutputs(const std::vector<std::string>& lines, const std::string& reason, const std::string& folder);
