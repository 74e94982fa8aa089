#include "app/cli/cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "algo/core/decimal.h"

namespace ql {

ParsedArgs parseArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs) {
  ParsedArgs out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), value;
      bool inlineValue = false;
      size_t eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inlineValue = true;
      }
      const OptionSpec* spec = nullptr;
      for (const OptionSpec& s : specs)
        if (s.name == name) spec = &s;
      if (!spec) throw UsageError("unknown option --" + name);
      if (spec->takesValue) {
        if (!inlineValue) {
          if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
          value = args[++i];
        }
      } else if (inlineValue) {
        throw UsageError("option --" + name + " takes no value");
      }
      if (out.values.count(name)) throw UsageError("option --" + name + " given twice");
      out.values[name] = value;
    } else if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && std::isdigit((unsigned char)a[1]))) {
      throw UsageError("unknown option " + a);
    } else {
      out.positional.push_back(a);
    }
  }
  return out;
}

long long parseInteger(const std::string& option, const std::string& text, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw UsageError("option --" + option + ": '" + text + "' is not an integer");
  if (v < lo || v > hi)
    throw UsageError("option --" + option + ": " + text + " is out of range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

double parseSeconds(const std::string& option, const std::string& text) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0)
    throw UsageError("option --" + option + ": '" + text + "' is not a non-negative number of seconds");
  return v;
}

double timeLimitOption(const ParsedArgs& args) {
  if (!args.has("time-limit")) return kDefaultTimeLimitSeconds;
  const double seconds = parseSeconds("time-limit", args.get("time-limit"));
  return seconds == 0 ? -1 : seconds; // 0: no limit
}

int64_t nodeLimitOption(const ParsedArgs& args) {
  if (!args.has("node-limit")) return -1;
  return parseInteger("node-limit", args.get("node-limit"), 1, 4000000000000000000LL);
}

int defaultThreads() {
  const unsigned cores = std::thread::hardware_concurrency(); // 0 when unknown
  return int(std::clamp<unsigned>(cores, 1, kMaxThreads));
}

int threadsOption(const ParsedArgs& args, int fallback) {
  if (!args.has("threads")) return fallback;
  return int(parseInteger("threads", args.get("threads"), 1, kMaxThreads));
}

int batchNodesOption(const ParsedArgs& args) {
  if (!args.has("batch-nodes")) return SolverOptions().batchNodes;
  return int(parseInteger("batch-nodes", args.get("batch-nodes"), 1, 4096));
}

int takeThreadsOption(std::vector<std::string>& args) {
  std::vector<std::string> rest, threads;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--threads" || args[i].rfind("--threads=", 0) == 0) {
      threads.push_back(args[i]);
      if (args[i] == "--threads" && i + 1 < args.size()) threads.push_back(args[++i]);
    } else {
      rest.push_back(args[i]);
    }
  }
  const ParsedArgs parsed = parseArgs(threads, {{"threads", true}});
  args = std::move(rest);
  return threadsOption(parsed, defaultThreads());
}

std::vector<int> parseIdList(const std::string& option, const std::string& text) {
  std::vector<int> ids;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    ids.push_back(int(parseInteger(option, part, 0, 2147483647LL)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return ids;
}

LayoutRequest parseLayoutRequest(const ParsedArgs& a) {
  LayoutRequest r;
  r.candidates.family = kToolDefaultFamily;
  if (a.has("max-wid")) r.candidates.maxWid = int(parseInteger("max-wid", a.get("max-wid"), 0, 1000000000));
  if (a.has("length")) r.candidates.length = parseLengthMode(a.get("length"));
  if (a.has("candidates")) r.candidates.family = parseCandidateFamily(a.get("candidates"));
  r.alphaMilli = a.has("alpha") ? parseAlphaMilli(a.get("alpha")) : toolDefaultAlphaMilli(r.candidates.family);
  if (a.has("zigzag-paths")) {
    if (r.candidates.family != CandidateFamily::Zigzag)
      throw UsageError("option --zigzag-paths needs the zig-zag family, not --candidates " +
                       std::string(toString(r.candidates.family)));
    r.candidates.zigzagPerPort = int(parseInteger("zigzag-paths", a.get("zigzag-paths"), 1, 1000));
  }
  return r;
}

} // namespace ql
