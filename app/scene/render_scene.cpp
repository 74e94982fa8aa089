#include "app/scene/render_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "algo/candidates/motorcycle.h"
#include "algo/core/decimal.h"
#include "algo/core/error.h"
#include "algo/output/layout_quality.h"
#include "algo/output/motorcycle_export.h"
#include "app/scene/render_palette.h"
#include "engine/renderer.h"

namespace ql {
namespace {

glm::vec3 toGlm(const OpenMesh::Vec3d& p) {
  return glm::vec3(float(p[0]), float(p[1]), float(p[2]));
}

glm::vec3 vertexPosition(const Mesh& mesh, int v) {
  return toGlm(mesh.point(Mesh::VertexHandle(v)));
}

glm::vec4 mix(const glm::vec4& a, const glm::vec4& b, float t) {
  return a * (1.0f - t) + b * t;
}

// Builder of one scene: face colours plus overlay layers, with the mesh's scale for depth biases.
struct SceneBuilder {
  const LayoutPipeline& pipe;
  const MeshDisplay& display;
  const FigureStyle& style;
  std::vector<glm::vec4> faceColor;
  const std::vector<FacePiece>* pieces = nullptr; // cut faces drawn as their pieces (colours in pieceColor)
  std::vector<glm::vec4> pieceColor;
  StageScene scene;

  SceneBuilder(const LayoutPipeline& p, const MeshDisplay& d, const FigureStyle& s)
      : pipe(p), display(d), style(s), faceColor(size_t(p.topology().numFaces), s.surfaceColor) {}

  const QuadTopology& topo() const { return pipe.topology(); }
  // Holds an arrangement for the lifetime of the builder (its pieces are read in finish()).
  const LayoutCheck& keep(LayoutCheck check) {
    kept = std::make_unique<LayoutCheck>(std::move(check));
    return *kept;
  }
  std::unique_ptr<LayoutCheck> kept;
  float lineBias() const { return 0.12f * display.meanEdgeLength; }
  float pointBias() const { return 0.25f * display.meanEdgeLength; }

  LineLayer& lines(float width, float outline = 0) {
    scene.overlay.lines.emplace_back();
    LineLayer& l = scene.overlay.lines.back();
    l.widthPx = width;
    l.outlinePx = outline;
    l.depthBias = lineBias();
    return l;
  }

  std::vector<glm::vec3> candidatePoints(const Candidate& c) const {
    std::vector<glm::vec3> out;
    for (const OpenMesh::Vec3d& p : candidatePolyline3d(pipe.mesh(), topo(), c, 6))
      out.push_back(toGlm(p));
    return out;
  }

  // Patch colours per face (and per piece of `check`'s cut faces), so that patches that share an arc or a face
  // get different colours.
  void colorPatches(const std::vector<int>& patchOfFace, int numPatches, const LayoutCheck* check = nullptr) {
    auto adj = patchAdjacency(patchOfFace, numPatches, display.faceNeighbors);
    auto link = [&](int a, int b) {
      if (a < 0 || b < 0 || a == b || a >= numPatches || b >= numPatches) return;
      adj[size_t(a)].push_back(b);
      adj[size_t(b)].push_back(a);
    };
    if (check) {
      std::vector<int> sideOf(check->arcs.size() * 2, -1); // per dart: the patch on its left
      for (size_t p = 0; p < check->patches.size(); ++p)
        for (size_t k = 0; k < check->patches[p].arcs.size(); ++k)
          sideOf[size_t(check->patches[p].arcs[k]) * 2 + (check->patches[p].forward[k] ? 0 : 1)] = int(p);
      for (size_t a = 0; a < check->arcs.size(); ++a)
        link(sideOf[2 * a], sideOf[2 * a + 1]);
      for (size_t i = 0; i < check->pieces.size(); ++i)
        for (size_t j = i + 1; j < check->pieces.size() && check->pieces[j].face == check->pieces[i].face; ++j)
          link(check->pieces[i].patch, check->pieces[j].patch);
      for (auto& list : adj) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
      }
    }
    const auto& palette = patchPalette();
    std::vector<int> color = greedyColoring(adj, int(palette.size()));
    for (size_t f = 0; f < faceColor.size() && f < patchOfFace.size(); ++f) {
      int p = patchOfFace[f];
      if (p >= 0 && p < numPatches) faceColor[f] = palette[size_t(color[size_t(p)])];
    }
    if (!check) return;
    pieces = &check->pieces;
    pieceColor.assign(check->pieces.size(), style.surfaceColor);
    for (size_t i = 0; i < check->pieces.size(); ++i) {
      int p = check->pieces[i].patch;
      if (p >= 0 && p < numPatches) pieceColor[i] = palette[size_t(color[size_t(p)])];
    }
  }

  void addIrregular() {
    if (!style.showIrregular || topo().irregularVertices.empty()) return;
    scene.overlay.points.emplace_back();
    PointLayer& pts = scene.overlay.points.back();
    pts.radiusPx = style.irregularRadius;
    pts.outlinePx = 1.0f;
    pts.depthBias = pointBias();
    for (int v : topo().irregularVertices) {
      pts.positions.push_back(vertexPosition(pipe.mesh(), v));
      pts.colors.push_back(packColor(valenceColor(topo().valence[size_t(v)])));
    }
  }

  void addPortArrows(const std::vector<int>& ports, float width, const std::vector<uint32_t>* colors) {
    if (ports.empty()) return;
    scene.overlay.arrows.emplace_back();
    ArrowLayer& a = scene.overlay.arrows.back();
    a.widthPx = width;
    a.depthBias = pointBias();
    for (size_t i = 0; i < ports.size(); ++i) {
      int h = topo().ports[size_t(ports[i])];
      glm::vec3 p0 = vertexPosition(pipe.mesh(), topo().from(h)),
                p1 = vertexPosition(pipe.mesh(), topo().to[size_t(h)]);
      a.tails.push_back(p0);
      a.tips.push_back(p0 + 0.5f * (p1 - p0));
      uint32_t c =
          colors ? (*colors)[i]
                 : packColor(mix(valenceColor(topo().valence[size_t(topo().from(h))]), glm::vec4(0, 0, 0, 1), 0.35f));
      a.colors.push_back(c);
    }
  }

  // The picked port: its half-edge as a thick bright yellow band with a dark rim (a colour used for nothing else),
  // and a dark arrow on top.
  void addPickedPort(int port) {
    const glm::vec4 yellow = pickedPortColor();
    const int h = topo().ports[size_t(port)];
    const glm::vec3 p0 = vertexPosition(pipe.mesh(), topo().from(h));
    const glm::vec3 p1 = vertexPosition(pipe.mesh(), topo().to[size_t(h)]);
    LineLayer& band = lines(style.portWidth * 5.0f, 1.5f);
    band.depthBias = pointBias();
    band.addPolyline({p0, p0 + 0.8f * (p1 - p0)}, packColor(yellow));
    std::vector<uint32_t> dark = {packColor(glm::vec4(0.05f, 0.05f, 0.05f, 1))};
    addPortArrows({port}, style.portWidth * 1.8f, &dark);
  }

  // Layout arcs, crossing nodes, and patch colours (bad patches of `check` in red when `markDefects`).
  void addArrangement(const LayoutCheck& check, bool markDefects) {
    int numPatches = int(check.patches.size());
    colorPatches(check.patchOfFace, numPatches, &check);
    int overlaps = 0, bad = 0;
    if (markDefects) {
      std::vector<char> badPatch(static_cast<size_t>(numPatches), 0);
      LineLayer* overlapLines = nullptr;
      for (const LayoutDefect& d : check.defects) {
        if (d.kind == LayoutDefect::Overlap) {
          ++overlaps;
          if (!overlapLines) overlapLines = &lines(style.separatrixWidth * 2.0f);
          addCandidateLines(*overlapLines, d.cut.S.toVector(), glm::vec4(0.85f, 0.1f, 0.65f, 1));
        } else if (d.patch >= 0 && d.patch < numPatches) {
          ++bad;
          badPatch[size_t(d.patch)] = 1;
        }
      }
      for (size_t f = 0; f < faceColor.size() && f < check.patchOfFace.size(); ++f) {
        int p = check.patchOfFace[f];
        if (p >= 0 && p < numPatches && badPatch[size_t(p)]) faceColor[f] = glm::vec4(0.93f, 0.33f, 0.31f, 1);
      }
      for (size_t i = 0; i < check.pieces.size(); ++i) {
        int p = check.pieces[i].patch;
        if (p >= 0 && p < numPatches && badPatch[size_t(p)]) pieceColor[i] = glm::vec4(0.93f, 0.33f, 0.31f, 1);
      }
    }
    LineLayer& arcs = lines(style.separatrixWidth);
    for (const LayoutArc& arc : check.arcs) {
      std::vector<glm::vec3> pts;
      for (const auto& p : arc.points)
        pts.push_back(toGlm(p));
      arcs.addPolyline(pts, packColor(style.separatrixColor));
    }
    scene.overlay.points.emplace_back();
    PointLayer& crossings = scene.overlay.points.back();
    crossings.radiusPx = style.crossingRadius;
    crossings.outlinePx = 1.0f;
    crossings.depthBias = pointBias();
    for (const LayoutNode& n : check.nodes)
      if (!n.irregular) {
        crossings.positions.push_back(toGlm(n.position));
        crossings.colors.push_back(packColor(glm::vec4(0.97f, 0.97f, 0.95f, 1)));
      }
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s, %d patches, %d arcs, %d crossings, euler %d%s%s",
                  check.valid ? "valid" : "invalid", numPatches, int(check.arcs.size()), check.numCrossings(),
                  check.euler, overlaps ? (", " + std::to_string(overlaps) + " overlaps").c_str() : "",
                  bad ? (", " + std::to_string(bad) + " bad patches").c_str() : "");
    scene.caption += buf;
  }

  // A fractional relaxation's support (not a matching, so no arrangement): its polylines, and the members of the
  // pooled cut that rejected it in red.
  void addSupport(const SolverStep& step) {
    addCandidateLines(lines(style.separatrixWidth), step.selection, glm::vec4(0.12f, 0.12f, 0.14f, 1));
    if (step.cuts.empty()) return;
    addCandidateLines(lines(style.separatrixWidth * 2.0f), step.cuts.front().S.toVector(),
                      glm::vec4(0.90f, 0.20f, 0.20f, 1));
    char buf[128];
    std::snprintf(buf, sizeof buf, "support of %d candidates, the rejecting cut's %d in red", int(step.selection.size()),
                  int(step.cuts.front().S.size()));
    scene.caption += buf;
  }

  // The polylines of the candidates `ids` (unknown ids skipped) in one colour.
  void addCandidateLines(LineLayer& layer, const std::vector<int>& ids, const glm::vec4& color) {
    const auto& cands = pipe.candidates().candidates;
    for (int id : ids)
      if (id >= 0 && id < int(cands.size())) layer.addPolyline(candidatePoints(cands[size_t(id)]), packColor(color));
  }

  // Greys out what is drawn so far (faces, pieces, lines): a layout kept while the fixings leave none.
  void grey() {
    auto fade = [](glm::vec4 c) {
      const float l = 0.3f * c.r + 0.59f * c.g + 0.11f * c.b;
      const glm::vec4 g(0.55f + 0.4f * l, 0.55f + 0.4f * l, 0.55f + 0.4f * l, c.a);
      return mix(c, g, 0.85f);
    };
    for (glm::vec4& c : faceColor)
      c = fade(c);
    for (glm::vec4& c : pieceColor)
      c = fade(c);
    for (LineLayer& l : scene.overlay.lines)
      for (uint32_t& c : l.colors)
        c = packColor(mix(unpackColor(c), glm::vec4(0.42f, 0.42f, 0.45f, 1), 0.6f));
  }

  void addFixings(const StageView& view) {
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<int>& ids = pass == 0 ? view.forcedIn : view.forcedOut;
      if (ids.empty()) continue;
      addCandidateLines(lines(style.separatrixWidth * 1.6f, 1.0f), ids,
                        pass == 0 ? glm::vec4(0.15f, 0.70f, 0.30f, 1) : glm::vec4(0.90f, 0.20f, 0.20f, 1));
    }
  }

  // The pieces as surface triangles (a fan per convex piece), placed bilinearly in their face, with the face's
  // frame coordinates for the wireframe; their faces get alpha 0 in vertexColors (not drawn).
  void addPieces() {
    if (!pieces || pieces->empty()) return;
    const SurfaceGeometry& g = display.geometry;
    SurfaceGeometry& out = scene.pieces;
    out.boundsMin = g.boundsMin, out.boundsMax = g.boundsMax;
    for (size_t i = 0; i < pieces->size(); ++i) {
      const FacePiece& pc = (*pieces)[i];
      const size_t f4 = size_t(pc.face) * 4;
      if (f4 + 3 >= g.positions.size()) continue;
      faceColor[size_t(pc.face)].a = 0;
      const uint32_t base = uint32_t(out.positions.size()), color = packColor(pieceColor[i]);
      for (const FacePoint& q : pc.corners) {
        const float u = float(q.u.toDouble()), v = float(q.v.toDouble());
        const float w[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
        glm::vec3 p(0), n(0);
        for (size_t k = 0; k < 4; ++k) {
          p += w[k] * g.positions[f4 + k];
          n += w[k] * g.normals[f4 + k];
        }
        const float len = glm::length(n);
        out.positions.push_back(p);
        out.normals.push_back(len > 0 ? n / len : g.normals[f4]);
        out.corners.emplace_back(u, v);
        scene.pieceColors.push_back(color);
      }
      for (uint32_t k = 1; k + 1 < uint32_t(pc.corners.size()); ++k)
        out.triangles.insert(out.triangles.end(), {base, base + k, base + k + 1});
    }
  }

  StageScene finish() {
    addPieces();
    scene.vertexColors.resize(faceColor.size() * 4);
    for (size_t f = 0; f < faceColor.size(); ++f) {
      uint32_t c = packColor(faceColor[f]);
      for (int k = 0; k < 4; ++k)
        scene.vertexColors[f * 4 + size_t(k)] = c;
    }
    return std::move(scene);
  }
};

void requireSolution(const LayoutSolution* s, Stage stage) {
  if (!s) throw InputError(std::string("stage ") + stageName(stage) + " needs a solution");
}

} // namespace

const char* stageName(Stage s) {
  static const char* names[] = {"mesh", "ports", "initial", "sta", "candidates", "steps", "layout", "ties", "motorcycle"};
  int i = int(s);
  return i >= 0 && i < kStageCount ? names[i] : "?";
}

const char* stageTitle(Stage s) {
  static const char* titles[] = {"Mesh and irregular vertices",
                                 "Ports",
                                 "Initial separatrices (N1)",
                                 "STAs of a port",
                                 "All candidates",
                                 "Branch-and-bound steps",
                                 "Final layout (N2)",
                                 "Ties",
                                 "Motorcycle T-layout"};
  int i = int(s);
  return i >= 0 && i < kStageCount ? titles[i] : "?";
}

bool parseStage(const std::string& text, Stage* out) {
  for (int i = 0; i < kStageCount; ++i)
    if (text == stageName(Stage(i))) {
      *out = Stage(i);
      return true;
    }
  return false;
}

MeshDisplay buildMeshDisplay(const Mesh& mesh, const QuadTopology& topo) {
  MeshDisplay d;
  const int F = topo.numFaces, V = topo.numVertices;
  std::vector<glm::vec3> pos(static_cast<size_t>(V));
  for (int v = 0; v < V; ++v)
    pos[size_t(v)] = vertexPosition(mesh, v);
  SurfaceGeometry& g = d.geometry;
  g.positions.reserve(size_t(F) * 4);
  g.corners.reserve(size_t(F) * 4);
  g.triangles.reserve(size_t(F) * 6);
  std::vector<int> corner(size_t(F) * 4);
  std::vector<glm::vec3> faceNormal(static_cast<size_t>(F));
  static const glm::vec2 kCorners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int f = 0; f < F; ++f) {
    int h = topo.faceHalfedge[size_t(f)];
    for (int k = 0; k < 4; ++k, h = topo.next[size_t(h)])
      corner[size_t(f) * 4 + size_t(k)] = topo.from(h);
    const int* c = &corner[size_t(f) * 4];
    // Area-weighted quad normal: cross product of the diagonals.
    faceNormal[size_t(f)] = glm::cross(pos[size_t(c[2])] - pos[size_t(c[0])], pos[size_t(c[3])] - pos[size_t(c[1])]);
    uint32_t base = uint32_t(f) * 4;
    for (int k = 0; k < 4; ++k) {
      g.positions.push_back(pos[size_t(c[k])]);
      g.corners.push_back(kCorners[k]);
    }
    float d02 = glm::length(pos[size_t(c[2])] - pos[size_t(c[0])]),
          d13 = glm::length(pos[size_t(c[3])] - pos[size_t(c[1])]);
    if (d02 <= d13)
      g.triangles.insert(g.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    else
      g.triangles.insert(g.triangles.end(), {base, base + 1, base + 3, base + 1, base + 2, base + 3});
  }
  // Smooth normals that keep creases: a corner averages the normals of the faces round its vertex that are
  // within 40 degrees of its own face (so a cube stays flat-sided and organic meshes stay smooth).
  std::vector<int> start(static_cast<size_t>(V) + 1, 0), incident(size_t(F) * 4);
  for (int v : corner)
    ++start[size_t(v) + 1];
  for (int v = 0; v < V; ++v)
    start[size_t(v) + 1] += start[size_t(v)];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (size_t i = 0; i < corner.size(); ++i)
    incident[size_t(fill[size_t(corner[i])]++)] = int(i / 4);
  const float cosCrease = std::cos(40.0f * float(M_PI) / 180.0f);
  g.normals.reserve(g.positions.size());
  for (int f = 0; f < F; ++f) {
    glm::vec3 own = faceNormal[size_t(f)];
    float ownLen = glm::length(own);
    glm::vec3 ownDir = ownLen > 0 ? own / ownLen : glm::vec3(0, 0, 1);
    for (int k = 0; k < 4; ++k) {
      int v = corner[size_t(f) * 4 + size_t(k)];
      glm::vec3 n(0);
      for (int i = start[size_t(v)]; i < start[size_t(v) + 1]; ++i) {
        glm::vec3 m = faceNormal[size_t(incident[size_t(i)])];
        float len = glm::length(m);
        if (len > 0 && glm::dot(m / len, ownDir) >= cosCrease) n += m;
      }
      float len = glm::length(n);
      g.normals.push_back(len > 0 ? n / len : ownDir);
    }
  }
  if (V > 0) {
    g.boundsMin = g.boundsMax = pos[0];
    for (const glm::vec3& p : pos) {
      g.boundsMin = glm::min(g.boundsMin, p);
      g.boundsMax = glm::max(g.boundsMax, p);
    }
  }
  d.faceNeighbors.assign(size_t(F), {});
  for (int f = 0; f < F; ++f) {
    int h = topo.faceHalfedge[size_t(f)];
    for (int k = 0; k < 4; ++k, h = topo.next[size_t(h)]) {
      int g2 = topo.face[size_t(QuadTopology::opp(h))];
      if (g2 >= 0) d.faceNeighbors[size_t(f)].push_back(g2);
    }
  }
  double total = 0;
  for (int e = 0; e < topo.numEdges; ++e)
    total += glm::length(pos[size_t(topo.to[size_t(2 * e)])] - pos[size_t(topo.to[size_t(2 * e + 1)])]);
  d.meanEdgeLength = topo.numEdges > 0 ? float(total / topo.numEdges) : 1.0f;
  d.packedVertices = packSurfaceVertices(d.geometry);
  return d;
}

std::vector<int> staRectangleFaces(const QuadTopology& topo, const Candidate& c) {
  std::vector<int> faces;
  if (c.Y < 1 || c.X < 1 || c.halfedge0 < 0 || !c.explicitPieces.empty()) return faces; // no rectangle
  const bool left = c.side != StaSide::Right;
  int rowStart = c.halfedge0; // x-halfedge at (0, j)
  for (int j = 0; j < c.Y; ++j) {
    int h = rowStart;
    for (int i = 0; i < c.X; ++i) {
      int f = left ? topo.face[size_t(h)] : topo.face[size_t(QuadTopology::opp(h))];
      if (f < 0) break;
      faces.push_back(f);
      if (i + 1 < c.X) h = topo.straight(h);
    }
    rowStart = left ? topo.upLeft(rowStart) : topo.upRight(rowStart);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

StageScene buildStageScene(const LayoutPipeline& pipe, const MeshDisplay& display, const LayoutSolution* solution,
                           const StageView& view, const FigureStyle& style) {
  SceneBuilder b(pipe, display, style);
  const QuadTopology& topo = pipe.topology();
  const auto& cands = pipe.candidates().candidates;
  char buf[256];
  switch (view.stage) {
  case Stage::Mesh: {
    const std::string loops = topo.boundaryLoops > 0 ? ", boundary loops " + std::to_string(topo.boundaryLoops) : "";
    const std::string parts = topo.components > 1 ? ", " + std::to_string(topo.components) + " components" : "";
    std::snprintf(buf, sizeof buf, "%d faces, %d vertices, %d irregular, genus %d%s%s", topo.numFaces,
                  topo.numVertices, int(topo.irregularVertices.size()), topo.genus, loops.c_str(), parts.c_str());
    b.scene.caption = buf;
    break;
  }
  case Stage::Ports: {
    std::vector<int> all(topo.ports.size());
    for (size_t i = 0; i < all.size(); ++i)
      all[i] = int(i);
    b.addPortArrows(all, style.portWidth, nullptr);
    std::snprintf(buf, sizeof buf, "%d ports at %d irregular vertices", int(topo.ports.size()),
                  int(topo.irregularVertices.size()));
    b.scene.caption = buf;
    break;
  }
  case Stage::Initial: {
    const InitialLayout& init = pipe.initial();
    b.colorPatches(init.patchOfFace, init.numPatches);
    LineLayer& l = b.lines(style.separatrixWidth);
    for (const InitialSeparatrix& s : init.separatrices) {
      std::vector<glm::vec3> pts;
      if (!s.halfedges.empty()) pts.push_back(vertexPosition(pipe.mesh(), topo.from(s.halfedges[0])));
      for (int h : s.halfedges)
        pts.push_back(vertexPosition(pipe.mesh(), topo.to[size_t(h)]));
      l.addPolyline(pts, packColor(style.separatrixColor));
    }
    std::snprintf(buf, sizeof buf, "N1 = %d patches, %d initial separatrices, energy %lld", init.numPatches,
                  int(init.separatrices.size()), (long long)init.energy);
    b.scene.caption = buf;
    break;
  }
  case Stage::Sta: {
    if (topo.ports.empty()) {
      b.scene.caption = "no ports: the mesh has no irregular vertex";
      break;
    }
    if (view.port < 0 || view.port >= int(topo.ports.size()))
      throw InputError("port " + std::to_string(view.port) + " out of range 0.." +
                       std::to_string(topo.ports.size() - 1));
    const std::vector<int>& ids = pipe.candidates().ofPort[size_t(view.port)];
    if (view.candidate >= 0 && std::find(ids.begin(), ids.end(), view.candidate) == ids.end())
      throw InputError("candidate " + std::to_string(view.candidate) + " is not an STA of port " +
                       std::to_string(view.port));
    const glm::vec4 leftTint(0.30f, 0.58f, 0.90f, 1), rightTint(0.98f, 0.62f, 0.18f, 1);
    const glm::vec4 leftLine(0.05f, 0.40f, 0.85f, 1), rightLine(0.90f, 0.40f, 0.0f, 1);
    std::vector<int> leftCount(static_cast<size_t>(topo.numFaces), 0), rightCount(size_t(topo.numFaces), 0);
    LineLayer& geo = b.lines(style.geodesicWidth);
    std::vector<int> otherPorts;
    std::vector<uint32_t> otherColors;
    int nLeft = 0, nRight = 0, nZero = 0, nImmersed = 0, nZigzag = 0;
    for (int id : ids) {
      if (view.candidate >= 0 && id != view.candidate) continue;
      const Candidate& c = cands[size_t(id)];
      bool left = c.side == StaSide::Left, right = c.side == StaSide::Right;
      nLeft += left, nRight += right, nZero += c.Y == 0, nImmersed += c.immersed, nZigzag += c.zigzag;
      for (int f : staRectangleFaces(topo, c))
        ++(left ? leftCount : rightCount)[size_t(f)];
      glm::vec4 lc = left ? leftLine : right ? rightLine : style.separatrixColor;
      geo.addPolyline(b.candidatePoints(c), packColor(lc));
      const int other = c.port0 == view.port ? c.port1 : c.port0;
      if (other < 0) continue; // ends on the boundary (open meshes): no far port
      otherPorts.push_back(other);
      otherColors.push_back(packColor(lc));
    }
    for (int f = 0; f < topo.numFaces; ++f) {
      glm::vec4 col = style.surfaceColor;
      if (leftCount[size_t(f)]) col = mix(col, leftTint, 1.0f - std::pow(0.72f, float(leftCount[size_t(f)])));
      if (rightCount[size_t(f)]) col = mix(col, rightTint, 1.0f - std::pow(0.72f, float(rightCount[size_t(f)])));
      b.faceColor[size_t(f)] = col;
    }
    b.addPortArrows(otherPorts, style.portWidth * 1.3f, &otherColors);
    b.addPickedPort(view.port);
    std::snprintf(buf, sizeof buf, "port %d: %d left STAs, %d right STAs, %d initial (%d candidates)", view.port, nLeft,
                  nRight, nZero, int(ids.size()));
    b.scene.caption = buf;
    if (pipe.family() != CandidateFamily::Paper)
      b.scene.caption += "; " + std::to_string(nImmersed) + " of the STAs from immersed rectangles";
    if (pipe.family() == CandidateFamily::Zigzag)
      b.scene.caption += "; " + std::to_string(nZigzag) + " zig-zag separatrices";
    break;
  }
  case Stage::Candidates: {
    // Energies for the view's alpha (the stored ones are for the alpha the pipeline was built with).
    std::vector<int64_t> energy(cands.size());
    int64_t lo = INT64_MAX, hi = INT64_MIN;
    for (size_t i = 0; i < cands.size(); ++i) {
      energy[i] = candidateEnergy(cands[i], view.alphaMilli);
      lo = std::min(lo, energy[i]), hi = std::max(hi, energy[i]);
    }
    LineLayer& l = b.lines(style.candidateWidth);
    // Highest energies first, so the cheap candidates end on top.
    std::vector<int> order(cands.size());
    for (size_t i = 0; i < order.size(); ++i)
      order[i] = int(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return energy[size_t(a)] > energy[size_t(c)]; });
    for (int id : order) {
      float t = hi > lo ? float(double(energy[size_t(id)] - lo) / double(hi - lo)) : 0.0f;
      l.addPolyline(b.candidatePoints(cands[size_t(id)]), packColor(rampColor(0.85f * t)));
    }
    const CandidateStats& st = pipe.candidates().stats;
    std::snprintf(buf, sizeof buf,
                  "%d candidates (%d initial, %d left, %d right STAs), coloured by energy %s (purple) to "
                  "%s (amber)",
                  st.count, st.wid0, st.staLeft, st.staRight, milliTextFixed(lo == INT64_MAX ? 0 : lo).c_str(),
                  milliTextFixed(hi == INT64_MIN ? 0 : hi).c_str());
    b.scene.caption = buf;
    if (pipe.family() != CandidateFamily::Paper)
      b.scene.caption += "; " + std::to_string(st.immersed) + " of them from immersed rectangles";
    if (pipe.family() == CandidateFamily::Zigzag)
      b.scene.caption += "; " + std::to_string(st.zigzag) + " zig-zag separatrices";
    break;
  }
  case Stage::Steps: {
    requireSolution(solution, view.stage);
    const auto& steps = solution->solver.steps;
    if (steps.empty()) {
      b.scene.caption = "no recorded solver steps";
      break;
    }
    int k = view.step < 0 ? int(steps.size()) - 1 : view.step;
    if (k >= int(steps.size()))
      throw InputError("step " + std::to_string(view.step) + " out of range 0.." + std::to_string(steps.size() - 1));
    const SolverStep& s = steps[size_t(k)];
    std::snprintf(buf, sizeof buf, "step %d of %d: %s %s%s, ", k, int(steps.size()),
                  s.fromSearch ? "incumbent" : "bound", milliTextFixed(s.bound).c_str(),
                  s.fractional              ? " (fractional relaxation, rejected by a pooled cut)"
                  : s.fromPool              ? " (rejected by a pooled cut)"
                  : s.fromNeighbourhood     ? " (neighbourhood search)"
                  : s.fromSearch            ? " (cycle-exchange search)"
                                            : "");
    b.scene.caption = buf;
    if (s.fractional)
      b.addSupport(s);
    else
      b.addArrangement(b.keep(pipe.arrangement(s.selection, true, true)), true);
    break;
  }
  case Stage::Layout:
  case Stage::Ties: {
    requireSolution(solution, view.stage);
    int k = view.stage == Stage::Layout ? 0 : view.tie;
    if (solution->ties.empty()) throw InputError("the solver found no layout (" + solution->solver.failure + ")");
    if (k < 0 || k >= int(solution->ties.size()))
      throw InputError("tie " + std::to_string(view.tie) + " out of range 0.." +
                       std::to_string(solution->ties.size() - 1));
    std::snprintf(buf, sizeof buf, "%s%d of %d, energy %s, ", view.stage == Stage::Ties ? "solution " : "layout ",
                  k + 1, int(solution->ties.size()), milliTextFixed(solution->solver.energy).c_str());
    b.scene.caption = buf;
    const std::vector<int>& sel =
        k < int(solution->solver.ties.size()) ? solution->solver.ties[size_t(k)] : solution->solver.best;
    b.addArrangement(b.keep(pipe.arrangement(sel, true, true)), false);
    break;
  }
  case Stage::Motorcycle: {
    const MotorcycleLayout mc = traceMotorcycles(topo);
    const MotorcycleGraph graph = buildMotorcycleGraph(topo, mc);
    b.colorPatches(mc.patchOfFace, mc.numPatches());
    LineLayer& l = b.lines(style.separatrixWidth);
    for (const MotorcycleTrail& tr : mc.trails) {
      std::vector<glm::vec3> pts{vertexPosition(pipe.mesh(), topo.from(tr.halfedges.front()))};
      for (int h : tr.halfedges)
        pts.push_back(vertexPosition(pipe.mesh(), topo.to[size_t(h)]));
      l.addPolyline(pts, packColor(style.separatrixColor));
    }
    b.scene.overlay.points.emplace_back();
    PointLayer& nodes = b.scene.overlay.points.back();
    nodes.radiusPx = style.crossingRadius;
    nodes.outlinePx = 1.0f;
    nodes.depthBias = b.pointBias();
    for (int v : graph.nodes.vertices)
      if (!topo.irregular(v)) {
        nodes.positions.push_back(vertexPosition(pipe.mesh(), v));
        nodes.colors.push_back(packColor(glm::vec4(0.97f, 0.97f, 0.95f, 1)));
      }
    std::snprintf(buf, sizeof buf, "%d patches (%d quads), %d trails, %d T-junctions, lower bound %d",
                  mc.numPatches(), mc.numQuadPatches(), int(mc.trails.size()), graph.tJunctions,
                  layoutLowerBound(topo));
    b.scene.caption = buf;
    break;
  }
  }
  if (view.greyed && stageNeedsSolution(view.stage)) {
    b.grey();
    b.scene.caption = "the last valid layout, greyed: " + b.scene.caption;
  }
  if (view.stage != Stage::Motorcycle) b.addFixings(view);
  b.addIrregular();
  return b.finish();
}

} // namespace ql
