// Error types of the library: every failure names the element and the problem.
#pragma once
#include <stdexcept>
#include <string>

namespace ql {

// Bad input (a mesh file, an option value): the command line maps it to exit code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A broken internal invariant: a bug, thrown instead of aborting so tests can catch it.
struct InternalError : std::logic_error {
  using std::logic_error::logic_error;
};

// Throws InternalError with the condition text and location when cond is false.
#define QL_ASSERT(cond, msg)                                                                                          \
  do {                                                                                                                 \
    if (!(cond))                                                                                                       \
      throw ::ql::InternalError(std::string("internal error: ") + (msg) + " [" #cond "] at " + __FILE__ + ":" +        \
                                std::to_string(__LINE__));                                                             \
  } while (0)

} // namespace ql
