#include "util/file_util.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace ql {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw FileError(path + ": " + what); }

// A temporary path next to `path` (same folder, unique per process and call, ending in ".partial").
std::string temporarySibling(const std::string& path) {
  static std::atomic<int> counter{0};
  return path + "." + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".partial";
}

} // namespace

std::string readWholeFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail(path, "file not found");
  if (!std::filesystem::is_regular_file(status)) fail(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file for reading");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) fail(path, "cannot read the file");
  in.seekg(0, std::ios::beg);
  data.resize(static_cast<size_t>(size));
  if (size > 0 && !in.read(&data[0], size)) fail(path, "cannot read the file");
  return data;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = temporarySibling(path);
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(path, std::string("cannot write (") + std::strerror(errno) + ")");
  const size_t n = std::fwrite(content.data(), 1, content.size(), f);
  bool ok = n == content.size();
  ok = (std::fflush(f) == 0) && ok;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::remove(tmp.c_str());
    fail(path, "write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    fail(path, "cannot rename into place (" + ec.message() + ")");
  }
}

} // namespace ql
