// The rubric's file and the checks' parts (see rubric.h).
#include "rubric.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

const RubricPart* Rubric::find(const std::string& name) const {
  for (const auto& p : parts)
    if (p.name == name) return &p;
  return nullptr;
}

double Rubric::taskPoints(int task) const {
  double sum = 0;
  for (const auto& p : parts)
    if (p.task == task) sum += p.points;
  return sum;
}

std::vector<const RubricPart*> Rubric::partsOf(int task) const {
  std::vector<const RubricPart*> of;
  for (const auto& p : parts)
    if (p.task == task) of.push_back(&p);
  return of;
}

Rubric builtInRubric() {
  Rubric r;
  const double weights[] = {20, 35, 35, 10};
  for (int t = 1; t <= 4; ++t)
    r.parts.push_back({"task" + std::to_string(t), t, weights[t - 1], "", "Task " + std::to_string(t)});
  return r;
}

namespace {

bool isPartName(const std::string& name) {
  if (name.empty() || name.size() > 40) return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-')) return false;
  return true;
}

}  // namespace

Rubric parseRubric(const std::string& text, const std::string& path) {
  Rubric r;
  r.source = path;
  std::istringstream in(text);
  int lineNumber = 0;
  std::map<int, int> firstLineOfTask;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    const std::string where = path + ":" + std::to_string(lineNumber);
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#') continue;
    RubricPart p;
    std::string task, points, standIns;
    if (keyword != "part" || !(words >> p.name >> task >> points >> standIns))
      throw CheckError(where + ": expected 'part NAME TASK POINTS STAND-INS WHAT...', got '" + line + "'");
    if (standIns != "-") {
      std::istringstream list(standIns);
      for (std::string name; std::getline(list, name, ',');)
        if (name != "eye" && name != "view" && name != "draw" && name != "accumulator")
          throw CheckError(where + ": unknown stand-in '" + name + "' (eye, view, draw, accumulator, or - for none)");
      p.standIns = standIns;
    }
    if (!isPartName(p.name))
      throw CheckError(where + ": a part's name is a word of letters, digits and '-', got '" + p.name + "'");
    if (task.size() != 1 || task[0] < '1' || task[0] > '4')
      throw CheckError(where + ": the task is 1..4, got '" + task + "'");
    p.task = task[0] - '0';
    try {
      size_t used = 0;
      p.points = std::stod(points, &used);
      if (used != points.size() || !(p.points > 0) || !std::isfinite(p.points)) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw CheckError(where + ": points are a number above 0, got '" + points + "'");
    }
    std::getline(words >> std::ws, p.what);
    if (p.what.empty()) throw CheckError(where + ": part '" + p.name + "' says nothing of what it is");
    if (r.find(p.name)) throw CheckError(where + ": part '" + p.name + "' is named twice");
    if (firstLineOfTask.count(p.task) && r.parts.back().task != p.task)
      throw CheckError(where + ": Task " + task + "'s parts are not together (it began on line " +
                       std::to_string(firstLineOfTask[p.task]) + ")");
    firstLineOfTask.emplace(p.task, lineNumber);
    r.parts.push_back(p);
  }
  double total = 0;
  for (int t = 1; t <= 4; ++t) {
    if (r.partsOf(t).empty()) throw CheckError(path + ": Task " + std::to_string(t) + " has no part");
    total += r.taskPoints(t);
  }
  if (std::fabs(total - 100) > 1e-9)
    throw CheckError(path + ": the parts' points add up to " + std::to_string(total) + ", not 100");
  return r;
}

Rubric loadRubric(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  if (!file) throw CheckError(path + ": cannot read the rubric");
  return parseRubric(text.str(), path);
}

void assignParts(const Rubric& rubric, std::vector<Check>& checks, bool everyPartChecked) {
  const std::string from = rubric.source.empty() ? "the built-in rubric" : rubric.source;
  std::set<std::string> counted;
  for (auto& c : checks) {
    const auto parts = rubric.partsOf(c.task);
    if (c.part.empty()) {
      if (parts.size() != 1) {
        std::string names;
        for (const auto* p : parts) names += (names.empty() ? "" : ", ") + p->name;
        throw CheckError(c.path + ": Task " + std::to_string(c.task) + " has " + std::to_string(parts.size()) +
                         " parts in " + from + " (" + names + "): say which with '# part: NAME'");
      }
      c.part = parts[0]->name;
    }
    const RubricPart* p = rubric.find(c.part);
    if (!p) throw CheckError(c.path + ": part '" + c.part + "' is not in " + from);
    if (p->task != c.task)
      throw CheckError(c.path + ": part '" + c.part + "' is Task " + std::to_string(p->task) + "'s in " + from +
                       ", but the check is Task " + std::to_string(c.task) + "'s");
    counted.insert(c.part);
    if (!p->standIns.empty() && c.probe.empty()) {
      c.options.push_back("--stand-in");
      c.options.push_back(p->standIns);
    }
  }
  if (!everyPartChecked) return;
  for (const auto& p : rubric.parts)
    if (!counted.count(p.name))
      throw CheckError(from + ": part '" + p.name + "' (Task " + std::to_string(p.task) +
                       ") has no check: its points could not be earned");
}
