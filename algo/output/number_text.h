// Numbers, points and lists as the layout files write them: 17 significant digits (every double round-trips),
// independently of the locale, so that the same layout always gives the same bytes.
#pragma once
#include <ostream>
#include <vector>

#include "algo/mesh/mesh.h"

namespace ql {

// x with 17 significant digits.
void writeNumber(std::ostream& out, double x);

// An OBJ vertex line: "v x y z\n".
void writeObjVertex(std::ostream& out, const OpenMesh::Vec3d& p);

// A JSON point: "[x, y, z]".
void writeJsonPoint(std::ostream& out, const OpenMesh::Vec3d& p);

// A JSON list of integers: "[1, 2, 3]".
template <class T> void writeJsonIntList(std::ostream& out, const std::vector<T>& values) {
  out << '[';
  for (size_t i = 0; i < values.size(); ++i)
    out << (i ? ", " : "") << int(values[i]);
  out << ']';
}

} // namespace ql
