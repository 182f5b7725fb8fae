// Check files: header, expectations and the child's script (see checkfile.h).
#include "checkfile.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "grading/grader/run.h"
#include "session/replay/script.h"

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> result;
  for (std::string w; in >> w;) result.push_back(w);
  return result;
}

double number(const std::string& word, const std::string& where) {
  try {
    size_t used = 0;
    const double value = std::stod(word, &used);
    if (used == word.size() && value >= 0) return value;
  } catch (const std::exception&) {}
  throw CheckError(where + ": expected a number >= 0, got '" + word + "'");
}

bool isSafeFileName(const std::string& name) {
  return !name.empty() && name.find('/') == std::string::npos && name[0] != '.';
}

// An `expect` line: accum (a probe's call, checks only) here, every other kind by the headless
// runner's own parser (session/replay/script.h), so that both read the same syntax.
Expectation parseExpectation(const std::string& line, const std::vector<std::string>& w, const std::string& path,
                             int lineNumber) {
  const std::string where = path + ":" + std::to_string(lineNumber);
  Expectation e;
  e.line = lineNumber;
  if (w.size() > 1 && w[1] == "accum") {
    if (w.size() != 4 && w.size() != 5)
      throw CheckError(where + ": expected 'expect accum SOURCE DESTINATION [OFFSET]'");
    e.kind = CheckExpectKind::Accum;
    e.source = w[2];
    e.destination = w[3];
    e.offset = w.size() == 5 ? static_cast<int>(number(w[4], where)) : 0;
    e.text = "expect accum " + e.source + " " + e.destination + (w.size() == 5 ? " " + w[4] : "");
    return e;
  }
  ScriptEvent event;
  try {
    event = parseScriptLine(line, path, lineNumber).value();
  } catch (const ScriptError& error) {
    const bool knownKind = w.size() > 1 && isExpectKind(w[1]);
    throw CheckError(std::string(error.what()) + (knownKind ? "" : " (or accum, in a probe check)"));
  }
  e.text = expectationText(event);
  switch (event.expect) {
    case ExpectKind::Picked:
      e.kind = CheckExpectKind::Picked;
      e.value = event.name.empty() ? "none" : event.name;
      break;
    case ExpectKind::Eye:
      e.kind = CheckExpectKind::Eye;
      e.value = event.name;
      break;
    case ExpectKind::Mode:
      e.kind = CheckExpectKind::Mode;
      e.value = event.worldSky ? "world-sky" : "sky-sky";
      break;
    case ExpectKind::State:
      e.kind = CheckExpectKind::State;
      e.value = event.path;
      e.tolerance = event.translationTolerance.value_or(-1);
      e.angleTolerance = event.angleTolerance.value_or(-1);
      break;
    case ExpectKind::Image:
      e.kind = CheckExpectKind::Image;
      e.value = event.path;
      e.tolerance = event.maxFraction.value_or(-1);
      break;
    case ExpectKind::Robot:
      e.kind = CheckExpectKind::Robot;
      e.value = event.name;
      break;
  }
  // The reference's files are made in the check's own folder of expected files: a name, no path.
  if ((e.kind == CheckExpectKind::State || e.kind == CheckExpectKind::Image) && !isSafeFileName(e.value))
    throw CheckError(where + ": '" + e.value + "' must be a file name (no '/', not starting with '.')");
  return e;
}

void parseHeader(Check& check, const std::string& key, const std::vector<std::string>& value, const std::string& rest,
                 const std::string& where) {
  if (key == "task" && value.size() == 1 && value[0].size() == 1 && value[0][0] >= '1' && value[0][0] <= '4') {
    check.task = value[0][0] - '0';
  } else if (key == "part" && value.size() == 1) {
    check.part = value[0];
  } else if (key == "what") {
    check.what = rest;
  } else if (key == "needs") {
    for (const std::string& task : value) {
      if (task.size() != 1 || task[0] < '1' || task[0] > '4')
        throw CheckError(where + ": 'needs:' names tasks (1..4), got '" + task + "'");
      check.needs.push_back(task[0] - '0');
    }
  } else if (key == "options") {
    check.options = value;
  } else if (key == "probe" && value.size() == 1) {
    check.probe = value[0];
  } else if (key == "timeout" && value.size() == 1) {
    check.timeoutSeconds = number(value[0], where);
  } else if (key == "limits") {
    SandboxLimits limits;
    for (const std::string& assignment : value) {
      try {
        setSandboxLimit(limits, assignment);
      } catch (const std::invalid_argument& e) {
        throw CheckError(where + ": " + e.what());
      }
    }
    check.limits = value;
  } else {
    throw CheckError(where + ": unknown header '" + key +
                     ":' (task, part, what, needs, options, probe, timeout, limits)");
  }
}

}  // namespace

Check parseCheck(const std::string& text, const std::string& path, bool isPublic) {
  Check check;
  check.path = path;
  check.isPublic = isPublic;
  check.name = std::filesystem::path(path).stem().string();
  std::istringstream in(text);
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    const std::string where = path + ":" + std::to_string(lineNumber);
    const auto w = words(line);
    std::string event = line;
    if (w.size() >= 2 && w[0] == "#" && w[1].size() > 1 && w[1].back() == ':') {
      const std::string key = w[1].substr(0, w[1].size() - 1);
      const size_t restStart = line.find(w[1]) + w[1].size();
      const size_t first = line.find_first_not_of(" \t", restStart);
      parseHeader(check, key, std::vector<std::string>(w.begin() + 2, w.end()),
                  first == std::string::npos ? "" : line.substr(first), where);
      event.clear();
    } else if (!w.empty() && w[0] == "expect") {
      check.expectations.push_back(parseExpectation(line, w, path, lineNumber));
      event = "\x01";  // placeholder: the expectation's output line goes here
    }
    check.scriptLines.push_back(event);
  }
  if (check.task == 0) throw CheckError(path + ": no '# task: N' header (N = 1..4)");
  if (check.expectations.empty()) throw CheckError(path + ": expects nothing");
  if (!check.needs.empty() && std::find(check.needs.begin(), check.needs.end(), check.task) == check.needs.end())
    throw CheckError(path + ": 'needs:' leaves out the check's own task " + std::to_string(check.task));
  for (const auto& e : check.expectations)
    if ((e.kind == CheckExpectKind::Accum) != !check.probe.empty())
      throw CheckError(path + ":" + std::to_string(e.line) + ": 'expect accum' belongs in probe checks only");
  return check;
}

std::string outputFile(const Check& check, size_t i) {
  const CheckExpectKind kind = check.expectations[i].kind;
  return "expect-" + std::to_string(i + 1) + (kind == CheckExpectKind::Image ? ".png" : ".json");
}

std::string childScript(const Check& check, bool forReference) {
  std::string script;
  size_t next = 0;
  for (const std::string& line : check.scriptLines) {
    if (line != "\x01") {
      script += line + "\n";
      continue;
    }
    const size_t i = next++;
    const Expectation& e = check.expectations[i];
    const bool image = e.kind == CheckExpectKind::Image;
    if (forReference) {
      if (e.kind == CheckExpectKind::State || image)
        script += std::string(image ? "screenshot " : "state ") + e.value + "\n";
      else
        script += "\n";
    } else {
      script += std::string(image ? "screenshot " : "state ") + outputFile(check, i) + "\n";
    }
  }
  if (!forReference) script += "screenshot final.png\n";
  return script;
}

std::vector<Check> loadChecks(const std::string& folder, bool isPublic) {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".check") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<Check> checks;
  for (const auto& path : paths) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    if (!file) throw CheckError(path + ": cannot read");
    checks.push_back(parseCheck(text.str(), path, isPublic));
  }
  return checks;
}
