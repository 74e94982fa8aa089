// A small command-line option parser: `--name value` and `--flag`, with usage errors as UsageError.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "algo/pipeline/pipeline.h"

namespace ql {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;  // without the leading "--"
  bool takesValue;   // `--name VALUE` (true) or a flag (false)
};

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values; // flags map to ""
  bool has(const std::string& n) const { return values.count(n) != 0; }
  std::string get(const std::string& n, const std::string& def = "") const {
    auto it = values.find(n);
    return it == values.end() ? def : it->second;
  }
};

// Parses args against the specs; throws UsageError for an unknown option or a missing value.
ParsedArgs parseArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs);

// Parses an integer in [lo, hi]; throws UsageError naming the option.
long long parseInteger(const std::string& option, const std::string& text, long long lo, long long hi);
// Parses a non-negative decimal number of seconds; throws UsageError naming the option.
double parseSeconds(const std::string& option, const std::string& text);
// Parses "3,17,20" into ids; throws UsageError naming the option.
std::vector<int> parseIdList(const std::string& option, const std::string& text);

// The request of --alpha, --max-wid, --length and --candidates (solve, table, render); without --alpha, the family's
// alpha (toolDefaultAlphaMilli). Throws InputError or UsageError.
LayoutRequest parseLayoutRequest(const ParsedArgs& args);

// Seconds a solve may take unless --time-limit says otherwise (solve, table and render); then the incumbent and
// its gap are reported (solve, table) or the best layout found is drawn (render).
constexpr double kDefaultTimeLimitSeconds = 60;
// The solver's time limit from --time-limit: kDefaultTimeLimitSeconds when absent, -1 (none) for 0.
double timeLimitOption(const ParsedArgs& args);
// The solver's node limit from --node-limit: -1 (none) when absent.
int64_t nodeLimitOption(const ParsedArgs& args);

// Threads that evaluate the branch-and-bound's open nodes unless --threads says otherwise: every core, at least 1.
int defaultThreads();
// The largest --threads accepted.
constexpr int kMaxThreads = 1024;
// The solver's threads from --threads (solve, table, render, view): `fallback` when absent; throws UsageError
// naming the option unless 1 <= N <= kMaxThreads.
int threadsOption(const ParsedArgs& args, int fallback);

// --batch-nodes B: the open nodes the branch-and-bound evaluates together, 1..4096 (default SolverOptions's).
int batchNodesOption(const ParsedArgs& args);
// `view` and the plain `quadlayout`, whose options the viewer parses itself: removes `--threads N` (or
// `--threads=N`) from `args` and returns N, or defaultThreads() when absent; throws UsageError as above.
int takeThreadsOption(std::vector<std::string>& args);

} // namespace ql
