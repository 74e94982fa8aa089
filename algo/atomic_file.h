// Writing output files so that a reader never sees a half-written file.
#pragma once
#include <string>

namespace ql {

// Writes `content` to `path` through a temporary file in the same folder and a rename; throws InputError
// naming the path when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

} // namespace ql
