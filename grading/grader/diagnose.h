// Naming the mistake: a failed check whose results are a seeded mistake's results on the same check
// (within the check's own tolerances) is "what happens when" that mistake is made. The mistakes'
// results are their signatures (grading/pipeline/signatures.sh): SIGNATURES/MISTAKE/what.txt, the
// mistake in the handout's words, and SIGNATURES/MISTAKE/CHECK/, the outputs of each check it fails.
#pragma once

#include <string>
#include <vector>

#include "grading/grader/checkfile.h"

struct Diagnosis {
  std::string mistake;  // the signature's folder name, e.g. 05-As-without-inverse
  std::string what;     // its what.txt
};

// The mistakes whose outputs on `check` the run's match, every expectation's: a script check's
// outputs are the files in `outputs` (expect-N.json / .png, as childScript names them), a probe's
// its output lines. None when signatures is "" or holds no mistake that failed the check.
std::vector<Diagnosis> diagnoseScript(const std::string& signatures, const Check& check, const std::string& outputs);
std::vector<Diagnosis> diagnoseProbe(const std::string& signatures, const Check& check,
                                     const std::vector<std::string>& lines);

// Keeps a failed run's outputs as a signature: the expect-N files of `outputs`, or the probe's lines,
// into folder (made if missing).
void keepScriptOutputs(const Check& check, const std::string& outputs, const std::string& folder);
void keepProbeOutputs(const std::vector<std::string>& lines, const std::string& folder);
