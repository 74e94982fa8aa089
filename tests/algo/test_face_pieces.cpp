// The exact pieces of the cut faces (LayoutCheck::pieces): every piece next to an arc carries the patch that
// layout.json names on that side of the arc (read back from the written text), the pieces of a face tile it exactly,
// and a cut face's label (patches.txt) is the patch of one of its pieces.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "algo/arrangement/arrangement.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/output/layout_writers.h"
#include "algo/pipeline/pipeline.h"
#include "test_helpers.h"

using namespace ql;

namespace {

// The "left" and "right" patch of every arc, parsed from writeLayoutJson's text.
void arcSides(const LayoutCheck& layout, std::vector<int>* left, std::vector<int>* right) {
  std::ostringstream out;
  writeLayoutJson(out, layout);
  std::istringstream in(out.str());
  const std::regex arcLine("^\\s*\\{\"nodes\": \\[-?\\d+, -?\\d+\\], \"candidate\": -?\\d+, \"left\": (-?\\d+), "
                           "\"right\": (-?\\d+), \"points\"");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, arcLine)) {
      left->push_back(std::stoi(m[1]));
      right->push_back(std::stoi(m[2]));
    }
}

// Twice the signed area of a polygon, exactly.
Rat twiceArea(const std::vector<FacePoint>& p) {
  Rat a(0);
  for (size_t k = 0; k < p.size(); ++k) {
    const FacePoint& q = p[k];
    const FacePoint& r = p[(k + 1) % p.size()];
    a = a + (q.u * r.v - r.u * q.v);
  }
  return a;
}

struct PieceTally {
  int pieces = 0, sides = 0, faces = 0;
};

void checkPieces(const std::string& name, const LayoutPipeline& pl, const std::vector<int>& selection,
                 PieceTally& counts) {
  const LayoutCheck check = pl.arrangement(selection, true, true);
  EXPECT_TRUE(check.valid) << name;
  std::vector<int> left, right;
  arcSides(check, &left, &right);
  EXPECT_EQ(left.size(), check.arcs.size()) << name << ": arcs read back from layout.json";
  if (left.size() != check.arcs.size()) return;
  const int numPatches = int(check.patches.size());
  for (size_t i = 0; i < check.pieces.size();) {
    const int f = check.pieces[i].face;
    if (i > 0) {
      EXPECT_LT(check.pieces[i - 1].face, f) << name << ": faces in ascending order";
    }
    Rat total(0);
    bool holdsLabel = false;
    for (; i < check.pieces.size() && check.pieces[i].face == f; ++i) {
      const FacePiece& p = check.pieces[i];
      ++counts.pieces;
      EXPECT_GE(p.patch, 0) << name << ": piece " << i << " of face " << f;
      EXPECT_LT(p.patch, numPatches) << name << ": piece " << i << " of face " << f;
      const Rat area = twiceArea(p.corners);
      EXPECT_GT(sign(area), 0) << name << ": piece " << i << " of face " << f << " is not counter-clockwise";
      total = total + area;
      holdsLabel = holdsLabel || p.patch == check.patchOfFace[size_t(f)];
      ASSERT_EQ(p.sideDart.size(), p.corners.size()) << name;
      for (size_t k = 0; k < p.sideDart.size(); ++k) {
        const int d = p.sideDart[k];
        if (d < 0) continue;
        ++counts.sides;
        ASSERT_LT(size_t(d / 2), check.arcs.size()) << name;
        const int expected = d % 2 == 0 ? left[size_t(d / 2)] : right[size_t(d / 2)];
        EXPECT_EQ(p.patch, expected) << name << ": piece " << i << " of face " << f << ", side " << k << " on arc "
                                     << d / 2 << (d % 2 == 0 ? " (left)" : " (right)");
      }
    }
    EXPECT_EQ(total.n, 2) << name << ": the pieces of face " << f << " do not tile it";
    EXPECT_EQ(total.d, 1) << name << ": the pieces of face " << f << " do not tile it";
    EXPECT_TRUE(holdsLabel) << name << ": face " << f << "'s label in patches.txt is none of its pieces' patches";
    ++counts.faces;
  }
}

} // namespace

TEST(FacePieces, PiecesNextToAnArcCarryThePatchLayoutJsonNamesOnThatSide) {
  struct Case {
    std::string name;
    Mesh mesh;
  };
  std::vector<Case> cases;
  cases.push_back({"torus with defects", makeTorusWithDefects()});
  TorusOptions dense;
  dense.ringSegments = 24;
  dense.tubeSegments = 12;
  dense.defectPairs = 2;
  cases.push_back({"torus 24 x 12", makeTorusWithDefects(dense)});
  if (!qltest::meshDir().empty())
    for (const char* file : {"fandisk_quad.obj", "cup_qf_1k.obj"}) {
      const std::string p = qltest::meshDir() + "/" + file;
      if (std::filesystem::exists(p)) cases.push_back({file, loadQuadMesh(p)});
    }
  for (const Case& c : cases) {
    LayoutPipeline pl(std::make_shared<Mesh>(c.mesh));
    SolverOptions so;
    so.nodeLimit = 2000;
    so.maxTies = 2;
    LayoutSolution sol = pl.solve(1000, so);
    ASSERT_FALSE(sol.solver.ties.empty()) << c.name;
    PieceTally n;
    for (const auto& tie : sol.solver.ties)
      checkPieces(c.name, pl, tie, n);
    // Wide candidates cross faces: there must be something to check.
    EXPECT_GT(n.faces, 0) << c.name;
    EXPECT_GT(n.sides, n.faces) << c.name;
  }
}

// The pieces follow the arcs exactly, so both sides of a chord show up, with different patches.
TEST(FacePieces, ACutFaceHasPiecesOfDifferentPatches) {
  LayoutPipeline pl(std::make_shared<Mesh>(makeTorusWithDefects()));
  SolverOptions so;
  so.nodeLimit = 2000;
  LayoutSolution sol = pl.solve(1000, so);
  ASSERT_NE(sol.best(), nullptr);
  const LayoutCheck check = pl.arrangement(sol.solver.best, true, true);
  int mixed = 0;
  for (size_t i = 0; i + 1 < check.pieces.size(); ++i)
    mixed += check.pieces[i].face == check.pieces[i + 1].face && check.pieces[i].patch != check.pieces[i + 1].patch;
  EXPECT_GT(mixed, 0);
  // Without the option there are no pieces, and the labels per face stay as they were.
  const LayoutCheck plain = pl.arrangement(sol.solver.best, true, false);
  EXPECT_TRUE(plain.pieces.empty());
  EXPECT_EQ(plain.patchOfFace, check.patchOfFace);
}
