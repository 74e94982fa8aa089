// Small file helpers shared by the engine and the app: atomic writes, reading a whole file.
#pragma once
#include <string>

namespace ql {

// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so readers never see a
// half-written file; throws std::runtime_error naming the path on failure.
void writeBytesAtomically(const std::string& path, const std::string& bytes);

// Reads a whole file; throws std::runtime_error naming the path on failure.
std::string readWholeFile(const std::string& path);

// A temporary path next to `path` (same folder, unique per process and call).
std::string temporarySibling(const std::string& path);

} // namespace ql
