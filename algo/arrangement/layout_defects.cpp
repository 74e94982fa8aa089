// The quad-layout test and the defects of a selection with their cuts (ALGORITHM.md 6, 7.1).
#include "algo/arrangement/layout_defects.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>

#include "algo/arrangement/arrangement_overlaps.h"

namespace ql {
namespace arrangement_detail {

namespace {

// The selected candidates along the traced faces `cycles`, ascending, each once.
std::vector<int> cutCandidates(const Built& b, const std::vector<int>& cycles) {
  std::vector<int> s;
  for (int c : cycles)
    for (int d : b.cycle(c))
      if (b.arcPoly[d / 2] < b.numSelected) s.push_back(b.selection[b.arcPoly[d / 2]]);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

// Candidates of the whole set whose polylines pass through (or along the boundary of) given mesh faces: from the
// set's index, or from one built for this check when the set's index is missing or stale (hand-made sets).
class FaceCandidates {
public:
  FaceCandidates(const QuadTopology& t, const CandidateSet& set) : stamp_(set.candidates.size(), 0) {
    if (set.index.builtFor(int(set.candidates.size()), t.numFaces)) {
      index_ = &set.index;
    } else {
      own_ = buildCandidateIndex(t, set.candidates);
      index_ = &own_;
    }
  }
  std::vector<int> collect(const std::vector<int>& faces, const std::vector<int>& exclude) {
    ++round_;
    for (int id : exclude)
      stamp_[id] = round_;
    std::vector<int> out;
    const std::vector<int32_t>& start = index_->faceOffsets;
    const std::vector<int32_t>& ids = index_->faceCandidates;
    for (int f : faces)
      for (int i = start[f]; i < start[f + 1]; ++i)
        if (stamp_[ids[i]] != round_) {
          stamp_[ids[i]] = round_;
          out.push_back(ids[i]);
        }
    std::sort(out.begin(), out.end());
    return out;
  }

private:
  const CandidateIndex* index_ = nullptr;
  CandidateIndex own_;
  std::vector<int> stamp_;
  int round_ = 0;
};

// The BadDiskPatch defect of traced face c: its cut is the candidates along it.
LayoutDefect badDiskPatch(const Built& b, int c) {
  LayoutDefect d;
  d.kind = LayoutDefect::BadDiskPatch;
  d.patch = c;
  d.cut.S = cutCandidates(b, {c});
  return d;
}

} // namespace

std::vector<std::pair<int, int>> selectionOverlaps(const Built& b) {
  std::vector<std::pair<int, int>> out;
  auto add = [&](int pa, int pb) {
    // A candidate along the mesh boundary overlaps a fixed arc: the pair (a, a), a cut of that candidate alone.
    int a = b.polyCandidate(pa), c = b.polyCandidate(pb);
    if (a < 0) a = c;
    if (c < 0) c = a;
    if (a < 0) return; // two boundary loops share no edge
    out.emplace_back(std::min(a, c), std::max(a, c));
  };
  for (size_t i = 0; i < b.runs.size();) {
    size_t k = i;
    while (k < b.runs.size() && b.runs[k].edge == b.runs[i].edge)
      ++k;
    for (size_t x = i; x < k; ++x)
      for (size_t y = x + 1; y < k; ++y)
        add(b.runs[x].poly, b.runs[y].poly);
    i = k;
  }
  for (size_t i = 0; i < b.chords.size();) {
    size_t k = i;
    while (k < b.chords.size() && b.chords[k].face == b.chords[i].face)
      ++k;
    for (size_t x = i; x < k; ++x)
      for (size_t y = x + 1; y < k; ++y)
        if (sameChord(b.chords[x].a, b.chords[x].b, b.chords[y].a, b.chords[y].b))
          add(b.chords[x].poly, b.chords[y].poly);
    i = k;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void addOverlapDefects(const std::vector<std::pair<int, int>>& overlaps, LayoutCheck& out) {
  for (const auto& pr : overlaps) {
    LayoutDefect d;
    d.kind = LayoutDefect::Overlap;
    d.cut.S = pr.first == pr.second ? std::vector<int>{pr.first} : std::vector<int>{pr.first, pr.second};
    out.defects.push_back(d);
  }
}

std::vector<char> testPatches(const Built& b, const std::vector<int>& dartNode, int numNodes, LayoutCheck& out) {
  const int F = b.numPatchCycles;
  out.patches.resize(F);
  bool allQuads = true;
  std::vector<char> repeated(F, 0);
  std::vector<int> ns, as;
  // Whether v holds a value twice: pairwise for the short cycles of most patches, else sorted in a copy.
  auto hasRepeat = [](const std::vector<int>& v, std::vector<int>& copy) {
    if (v.size() <= 8) {
      for (size_t i = 0; i < v.size(); ++i)
        for (size_t k = i + 1; k < v.size(); ++k)
          if (v[i] == v[k]) return true;
      return false;
    }
    copy.assign(v.begin(), v.end());
    std::sort(copy.begin(), copy.end());
    return std::adjacent_find(copy.begin(), copy.end()) != copy.end();
  };
  for (int c = 0; c < F; ++c) {
    LayoutPatch& p = out.patches[c];
    const size_t n = b.cycle(c).size();
    p.nodes.reserve(n);
    p.arcs.reserve(n);
    p.forward.reserve(n);
    for (int d : b.cycle(c)) {
      p.nodes.push_back(dartNode[d]);
      p.arcs.push_back(d / 2);
      p.forward.push_back(d % 2 == 0 ? 1 : 0);
    }
    repeated[c] = hasRepeat(p.nodes, ns) || hasRepeat(p.arcs, as);
    p.quad = p.nodes.size() == 4 && !repeated[c];
    allQuads = allQuads && p.quad;
  }
  out.euler = numNodes - b.numArcs() + F;
  out.allDisks = b.numArcs() > 0 && out.euler == b.topo->euler;
  out.valid = out.allDisks && allQuads;
  return repeated;
}

bool regionsNeeded(const Built& b, const std::vector<char>& repeated, const ArrangementOptions& options,
                   const LayoutCheck& out) {
  return options.computeLabels || options.computePieces ||
         (options.collectDefects && !out.valid && b.numArcs() > 0 &&
          (!out.allDisks || std::find(repeated.begin(), repeated.end(), 1) != repeated.end()));
}

void collectDiskDefects(const Built& b, LayoutCheck& out) {
  for (int c = 0; c < b.numPatchCycles; ++c)
    if (b.cycle(c).size() != 4) out.defects.push_back(badDiskPatch(b, c));
}

void collectDefects(const Built& b, RegionFinder& regions, const std::vector<char>& repeated, LayoutCheck& out) {
  std::unique_ptr<FaceCandidates> index;
  std::vector<char> regionDone;
  auto badPatch = [&](int ri) {
    if (int(regionDone.size()) <= ri) regionDone.resize(ri + 1, 0);
    if (regionDone[ri]) return;
    regionDone[ri] = 1;
    const RegionInfo& r = regions.region(ri);
    if (!index) index = std::make_unique<FaceCandidates>(*b.topo, *b.set);
    LayoutDefect d;
    d.kind = LayoutDefect::BadPatch;
    d.patch = r.cycles.front();
    const std::vector<int> members = cutCandidates(b, r.cycles);
    d.cut.C = index->collect(r.faces, members);
    d.cut.S = members;
    out.defects.push_back(std::move(d));
  };
  for (int c = 0; c < b.numPatchCycles; ++c) {
    bool disk = out.allDisks;
    int ri = -1;
    if (!out.allDisks) {
      ri = regions.regionOfCycle(c);
      disk = regions.region(ri).disk();
    }
    if (disk && out.patches[c].quad) continue;
    if (disk && !repeated[c]) {
      out.defects.push_back(badDiskPatch(b, c));
      continue;
    }
    badPatch(ri >= 0 ? ri : regions.regionOfCycle(c));
  }
}

} // namespace arrangement_detail
} // namespace ql
