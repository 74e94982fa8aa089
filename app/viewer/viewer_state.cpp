#include "app/viewer/viewer_state.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "algo/core/decimal.h"
#include "algo/core/error.h"
#include "algo/pipeline/pipeline.h"
#include "util/file_util.h"

namespace ql {

// ---- StageNavigator ----------------------------------------------------------------------------------------

void StageNavigator::setCounts(int numPorts, int numSteps, int numTies) {
  numPorts_ = std::max(numPorts, 0);
  numSteps_ = std::max(numSteps, 0);
  numTies_ = std::max(numTies, 0);
  view_.port = numPorts_ == 0 ? 0 : std::clamp(view_.port, 0, numPorts_ - 1);
  if (stepFollowsLast_ || view_.step >= numSteps_) view_.step = numSteps_ > 0 ? numSteps_ - 1 : -1;
  view_.tie = numTies_ == 0 ? 0 : std::clamp(view_.tie, 0, numTies_ - 1);
}

void StageNavigator::nextStage() {
  if (int(view_.stage) + 1 < kStageCount) setStage(Stage(int(view_.stage) + 1));
}

void StageNavigator::previousStage() {
  if (int(view_.stage) > 0) setStage(Stage(int(view_.stage) - 1));
}

void StageNavigator::setStage(Stage s) {
  view_.stage = s;
  if (s != Stage::Sta) view_.candidate = -1;
}

void StageNavigator::moveWithin(int delta) {
  switch (view_.stage) {
  case Stage::Sta:
    setPort(view_.port + delta);
    break;
  case Stage::Steps:
    setStep(view_.step + delta);
    break;
  case Stage::Ties:
    setTie(view_.tie + delta);
    break;
  default:
    break;
  }
}

void StageNavigator::setPort(int p) {
  if (numPorts_ == 0) return;
  int clamped = std::clamp(p, 0, numPorts_ - 1);
  if (clamped != view_.port) view_.candidate = -1;
  view_.port = clamped;
}

void StageNavigator::setStep(int k) {
  if (numSteps_ == 0) return;
  view_.step = std::clamp(k, 0, numSteps_ - 1);
  stepFollowsLast_ = view_.step == numSteps_ - 1;
}

void StageNavigator::setTie(int k) {
  if (numTies_ == 0) return;
  view_.tie = std::clamp(k, 0, numTies_ - 1);
}

// ---- FixingsModel ------------------------------------------------------------------------------------------

namespace {

bool contains(const std::vector<int>& v, int id) {
  return std::binary_search(v.begin(), v.end(), id);
}

void insertSorted(std::vector<int>& v, int id) {
  auto it = std::lower_bound(v.begin(), v.end(), id);
  if (it == v.end() || *it != id) v.insert(it, id);
}

void erase(std::vector<int>& v, int id) {
  auto it = std::lower_bound(v.begin(), v.end(), id);
  if (it != v.end() && *it == id) v.erase(it);
}

} // namespace

bool FixingsModel::isIn(int id) const {
  return contains(in_, id);
}
bool FixingsModel::isOut(int id) const {
  return contains(out_, id);
}

void FixingsModel::apply(const Snapshot& next) {
  if (next.in == in_ && next.out == out_) return;
  undo_.push_back({in_, out_});
  redo_.clear();
  in_ = next.in;
  out_ = next.out;
  ++revision_;
}

void FixingsModel::forceIn(int id) {
  Snapshot s{in_, out_};
  insertSorted(s.in, id);
  erase(s.out, id);
  apply(s);
}

void FixingsModel::forceOut(int id) {
  Snapshot s{in_, out_};
  insertSorted(s.out, id);
  erase(s.in, id);
  apply(s);
}

void FixingsModel::remove(int id) {
  Snapshot s{in_, out_};
  erase(s.in, id);
  erase(s.out, id);
  apply(s);
}

void FixingsModel::clear() {
  apply({{}, {}});
}

bool FixingsModel::undo() {
  if (undo_.empty()) return false;
  redo_.push_back({in_, out_});
  in_ = undo_.back().in;
  out_ = undo_.back().out;
  undo_.pop_back();
  ++revision_;
  return true;
}

bool FixingsModel::redo() {
  if (redo_.empty()) return false;
  undo_.push_back({in_, out_});
  in_ = redo_.back().in;
  out_ = redo_.back().out;
  redo_.pop_back();
  ++revision_;
  return true;
}

std::string FixingsModel::toText() const {
  std::ostringstream o;
  o << "in";
  for (int id : in_)
    o << ' ' << id;
  o << "\nout";
  for (int id : out_)
    o << ' ' << id;
  o << '\n';
  return o.str();
}

void FixingsModel::loadText(const std::string& text, int numCandidates) {
  Snapshot s;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word) || word[0] == '#') continue;
    if (word != "in" && word != "out") continue; // other lines of a layout file
    std::string tok;
    while (ls >> tok) {
      char* end = nullptr;
      long id = std::strtol(tok.c_str(), &end, 10);
      if (*end != '\0' || id < 0 || id >= numCandidates)
        throw InputError("fixings line " + std::to_string(lineNo) + ": '" + tok + "' is not a candidate id (0.." +
                         std::to_string(numCandidates - 1) + ")");
      insertSorted(word == "in" ? s.in : s.out, int(id));
    }
  }
  for (int id : s.in)
    if (contains(s.out, id)) throw InputError("fixings: candidate " + std::to_string(id) + " is both in and out");
  apply(s);
}

// ---- LayoutFile ---------------------------------------------------------------------------------------------

std::string LayoutFile::toText() const {
  std::ostringstream o;
  o << "quadlayout-layout 1\n";
  o << "mesh " << mesh << '\n';
  o << "alpha " << milliTextFixed(alphaMilli) << '\n';
  o << "length " << toString(length) << '\n';
  if (family != CandidateFamily::Paper) o << "candidates " << toString(family) << '\n';
  o << fixingsText;
  if (!fixingsText.empty() && fixingsText.back() != '\n') o << '\n';
  o << "selection";
  for (int id : selection)
    o << ' ' << id;
  o << '\n';
  return o.str();
}

LayoutFile LayoutFile::fromText(const std::string& text) {
  LayoutFile f;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool header = false;
  std::ostringstream fixings;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key) || key[0] == '#') continue;
    auto bad = [&](const std::string& what) {
      return InputError("layout file line " + std::to_string(lineNo) + ": " + what);
    };
    // The word after `key`, parsed by `parse` (which throws InputError); the error names the line and the choices.
    auto parseWord = [&](std::istringstream& words, auto parse, const char* choices) {
      std::string m;
      words >> m;
      try {
        return parse(m);
      } catch (const InputError&) {
        throw bad(key + " '" + m + "' is not one of " + choices);
      }
    };
    if (key == "quadlayout-layout") {
      int version = 0;
      if (!(ls >> version) || version != 1) throw bad("unsupported version");
      header = true;
    } else if (!header) {
      throw bad("not a quadlayout layout file (no 'quadlayout-layout 1' header)");
    } else if (key == "mesh") {
      std::getline(ls >> std::ws, f.mesh);
      if (f.mesh.empty()) throw bad("empty mesh");
    } else if (key == "alpha") {
      std::string a;
      ls >> a;
      f.alphaMilli = parseAlphaMilli(a);
    } else if (key == "length") {
      f.length = parseWord(ls, parseLengthMode, "edges, geometric");
    } else if (key == "candidates") {
      f.family = parseWord(ls, parseCandidateFamily, "paper, extended, zigzag");
    } else if (key == "in" || key == "out") {
      fixings << line << '\n';
    } else if (key == "selection") {
      std::string tok;
      while (ls >> tok) {
        char* end = nullptr;
        long id = std::strtol(tok.c_str(), &end, 10);
        if (*end != '\0' || id < 0) throw bad("'" + tok + "' is not a candidate id");
        f.selection.push_back(int(id));
      }
    } else {
      throw bad("unknown key '" + key + "'");
    }
  }
  if (!header) throw InputError("layout file: empty or not a quadlayout layout file");
  if (f.mesh.empty()) throw InputError("layout file: no mesh line");
  f.fixingsText = fixings.str();
  return f;
}

// ---- ViewerSettings ----------------------------------------------------------------------------------------

std::string describeFixing(const CandidateSet& candidates, int id, bool in) {
  std::string what = in ? "forcing in " : "forcing out ";
  if (id < 0 || id >= int(candidates.candidates.size())) return what + "candidate " + std::to_string(id);
  const Candidate& c = candidates.candidates[size_t(id)];
  const std::string to = c.endsOnBoundary() ? "the boundary" : "port " + std::to_string(c.port1);
  return what + "the separatrix from port " + std::to_string(c.port0) + " to " + to + " (" + std::to_string(c.X) +
         " x " + std::to_string(c.Y) + ")";
}

std::string infeasibleFixingsMessage(const CandidateSet& candidates, const std::vector<int>& in,
                                     const std::vector<int>& out) {
  std::vector<std::string> parts;
  for (int id : in)
    parts.push_back(describeFixing(candidates, id, true));
  for (int id : out)
    parts.push_back(describeFixing(candidates, id, false));
  if (parts.empty()) return "no quad layout exists on this mesh";
  std::string text;
  for (size_t i = 0; i < parts.size(); ++i)
    text += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  text[0] = char(std::toupper(static_cast<unsigned char>(text[0])));
  return text + (parts.size() == 1 ? " leaves no quad layout; undo it or remove it from the list"
                                   : " leave no quad layout; undo them or remove them from the list");
}

std::string messageNamingPath(const std::string& path, const std::string& error) {
  if (path.empty() || error.rfind(path, 0) == 0) return error;
  return path + ": " + error;
}

void ViewerSettings::addRecent(const std::string& file) {
  if (file.empty() || file == "default" || file.rfind("gen:", 0) == 0) return;
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(file, ec);
  const std::string path = ec ? file : abs.lexically_normal().string();
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), path), recentFiles.end());
  recentFiles.insert(recentFiles.begin(), path);
  if (recentFiles.size() > 10) recentFiles.resize(10);
}

std::string ViewerSettings::toText() const {
  std::ostringstream o;
  o << "window " << windowWidth << ' ' << windowHeight << '\n';
  o << "ui_scale " << uiScale << '\n';
  o << "panels " << showLeftPanel << ' ' << showRightPanel << ' ' << showHelp << '\n';
  o << "panel_widths " << leftPanelWidth << ' ' << rightPanelWidth << '\n';
  o << "display " << wireframe << ' ' << flatShading << '\n';
  for (const std::string& f : recentFiles)
    o << "recent " << f << '\n';
  return o.str();
}

ViewerSettings ViewerSettings::fromText(const std::string& text) {
  ViewerSettings s;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "window") {
      int w = 0, h = 0;
      if (ls >> w >> h && w >= 200 && h >= 150 && w <= 16384 && h <= 16384) s.windowWidth = w, s.windowHeight = h;
    } else if (key == "ui_scale") {
      float f = 0;
      if (ls >> f && f >= 0 && f <= 4) s.uiScale = f;
    } else if (key == "panels") {
      int a = 1, b = 1, c = 0;
      if (ls >> a >> b >> c) s.showLeftPanel = a != 0, s.showRightPanel = b != 0, s.showHelp = c != 0;
    } else if (key == "panel_widths") {
      float a = 0, b = 0;
      if (ls >> a >> b && a >= 120 && b >= 120 && a <= 1200 && b <= 1200) s.leftPanelWidth = a, s.rightPanelWidth = b;
    } else if (key == "display") {
      int w = 1, f = 0;
      if (ls >> w >> f) s.wireframe = w != 0, s.flatShading = f != 0;
    } else if (key == "recent") {
      std::string rest;
      std::getline(ls >> std::ws, rest);
      if (!rest.empty() && s.recentFiles.size() < 10) s.recentFiles.push_back(rest);
    }
  }
  return s;
}

std::string configDir() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return std::string(xdg) + "/quadlayout";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.config/quadlayout";
  return "";
}

ViewerSettings loadSettings() {
  std::string dir = configDir();
  if (dir.empty()) return ViewerSettings();
  try {
    return ViewerSettings::fromText(readWholeFile(dir + "/settings.txt"));
  } catch (const std::exception&) {
    return ViewerSettings();
  }
}

bool saveSettings(const ViewerSettings& s) {
  std::string dir = configDir();
  if (dir.empty()) return false;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  try {
    writeFileAtomically(dir + "/settings.txt", s.toText());
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

} // namespace ql
