// The pieces of the faces cut by the selected polylines (RegionFinder::facePieces): each cell of a dirty face as an
// exact convex polygon, with its patch and, per side, the arc dart that has it on its left.
#include <string>

#include "algo/arrangement/arrangement_regions.h"
#include "algo/core/error.h"

namespace ql {
namespace arrangement_detail {

namespace {

// Twice the signed area of (a, b, p): > 0 when p lies on the left of a -> b.
Rat crossOf(const FacePoint& a, const FacePoint& b, const FacePoint& p) {
  return (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u);
}

// A convex polygon with a label per side (side k from corner k to corner k + 1): a chord index, or -1.
struct LabelledPolygon {
  std::vector<FacePoint> corners;
  std::vector<int> label;
};

// Keeps the part of `poly` where orient * cross(a, b, p) >= 0; the new side along the chord gets `chord`.
LabelledPolygon clip(const LabelledPolygon& poly, const FacePoint& a, const FacePoint& b, int orient, int chord) {
  LabelledPolygon out;
  const size_t n = poly.corners.size();
  auto value = [&](const FacePoint& p) { return orient > 0 ? crossOf(a, b, p) : -crossOf(a, b, p); };
  for (size_t k = 0; k < n; ++k) {
    const FacePoint& p = poly.corners[k];
    const FacePoint& q = poly.corners[(k + 1) % n];
    const Rat dp = value(p), dq = value(q);
    const int sp = sign(dp), sq = sign(dq);
    auto crossing = [&]() {
      const Rat t = dp / (dp - dq);
      return FacePoint{p.u + t * (q.u - p.u), p.v + t * (q.v - p.v)};
    };
    if (sp >= 0) {
      if (sq >= 0) {
        out.corners.push_back(p), out.label.push_back(poly.label[k]);
      } else if (sp > 0) {
        out.corners.push_back(p), out.label.push_back(poly.label[k]);
        out.corners.push_back(crossing()), out.label.push_back(chord);
      } else {
        out.corners.push_back(p), out.label.push_back(chord);
      }
    } else if (sq > 0) {
      out.corners.push_back(crossing()), out.label.push_back(poly.label[k]);
    }
  }
  return out;
}

// The parameter of point m (on the line a -> b) along a -> b.
Rat paramAlong(const FacePoint& a, const FacePoint& b, const FacePoint& m) {
  if (sign(b.u - a.u) != 0) return (m.u - a.u) / (b.u - a.u);
  return (m.v - a.v) / (b.v - a.v);
}

} // namespace

std::vector<FacePiece> RegionFinder::facePieces() {
  const int numFaces = b_.topo->numFaces;
  std::vector<FacePiece> out;
  const Rat zero(0), one(1), half(1, 2);
  for (const DirtyFace& df : dirty_) {
    for (int c = 0; c < int(df.cells.size()); ++c) {
      LabelledPolygon poly;
      poly.corners = {{zero, zero}, {one, zero}, {one, one}, {zero, one}};
      poly.label = {-1, -1, -1, -1};
      for (size_t i = 0; i < df.chords.size(); ++i) {
        const ChordRec& ch = b_.chords[size_t(df.chords[i])];
        poly = clip(poly, ch.a, ch.b, df.cells[size_t(c)][i], int(i));
      }
      QL_ASSERT(poly.corners.size() >= 3,
                "cell " + std::to_string(c) + " of face " + std::to_string(df.face) + " is no polygon");
      const int cell = numFaces + df.base + c;
      if (regionOfCell_[size_t(cell)] < 0) flood(cell);
      const RegionInfo& r = regions_[size_t(regionOfCell_[size_t(cell)])];
      FacePiece piece;
      piece.face = df.face;
      piece.patch = r.cycles.empty() ? -1 : r.cycles.front();
      const size_t n = poly.corners.size();
      for (size_t k = 0; k < n; ++k) {
        int dart = -1;
        const int chord = poly.label[k];
        if (chord >= 0) {
          const ChordRec& ch = b_.chords[size_t(df.chords[size_t(chord)])];
          const FacePoint& p = poly.corners[k];
          const FacePoint& q = poly.corners[(k + 1) % n];
          const Rat s = paramAlong(ch.a, ch.b, FacePoint{half * (p.u + q.u), half * (p.v + q.v)});
          for (const Portion& pt : df.portions)
            if (pt.chord == chord && cmp(pt.s0, s) < 0 && cmp(s, pt.s1) < 0) {
              if (pt.left == c)
                dart = pt.dartLeft;
              else if (pt.right == c)
                dart = pt.dartLeft ^ 1;
              break;
            }
          QL_ASSERT(dart >= 0, "side of cell " + std::to_string(c) + " of face " + std::to_string(df.face) +
                                   " on chord " + std::to_string(chord) + " has no arc");
        }
        piece.sideDart.push_back(dart);
      }
      piece.corners = std::move(poly.corners);
      out.push_back(std::move(piece));
    }
  }
  return out;
}

} // namespace arrangement_detail
} // namespace ql
