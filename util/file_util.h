// Small file helpers shared by algo/ and engine/: reading a whole file, and writing one so that a reader never
// sees it half-written.
#pragma once
#include <stdexcept>
#include <string>

namespace ql {

// A file that cannot be read or written; the message starts with the path ("PATH: file not found").
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a whole file; throws FileError when it does not exist, is not a regular file, or cannot be read.
std::string readWholeFile(const std::string& path);

// Writes `content` to `path` through a temporary file in the same folder and a rename; throws FileError naming the
// path when it cannot be written (the temporary file is removed then).
void writeFileAtomically(const std::string& path, const std::string& content);

} // namespace ql
