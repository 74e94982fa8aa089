#include "algo/output/number_text.h"

#include <charconv>

#include "algo/core/error.h"

namespace ql {

void writeNumber(std::ostream& out, double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  QL_ASSERT(r.ec == std::errc(), "number formatting failed");
  out.write(buf, r.ptr - buf);
}

void writeObjVertex(std::ostream& out, const OpenMesh::Vec3d& p) {
  out << 'v';
  for (int k = 0; k < 3; ++k) {
    out << ' ';
    writeNumber(out, p[k]);
  }
  out << '\n';
}

void writeJsonPoint(std::ostream& out, const OpenMesh::Vec3d& p) {
  out << '[';
  for (int k = 0; k < 3; ++k) {
    if (k) out << ", ";
    writeNumber(out, p[k]);
  }
  out << ']';
}

} // namespace ql
