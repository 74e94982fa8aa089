// The layout files: an independent reader of base_complex.obj (it parses the text and checks the quad mesh it
// describes without the arrangement code), patches.txt and separatrices.obj; determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "algo/arrangement/arrangement.h"
#include "algo/candidates/candidates.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "algo/output/layout_writers.h"
#include "algo/pipeline/pipeline.h"
#include "test_helpers.h"

using namespace ql;

namespace {

struct ObjData {
  std::vector<std::array<double, 3>> v;
  std::vector<std::vector<int>> f; // 0-based
  std::vector<std::vector<int>> l; // 0-based
  int nodes = -1;                  // base complex: the node count its first line states (vertices 0 .. nodes - 1)
  std::string error;
};

ObjData parseObj(const std::string& text) {
  ObjData d;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string header = "# quadlayout base complex: ";
    if (lineNo == 1 && line.rfind(header, 0) == 0) d.nodes = std::stoi(line.substr(header.size()));
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      std::array<double, 3> p;
      std::string s[3];
      ls >> s[0] >> s[1] >> s[2];
      for (int k = 0; k < 3; ++k) {
        char* end = nullptr;
        p[k] = std::strtod(s[k].c_str(), &end);
        if (s[k].empty() || *end != 0) d.error = "line " + std::to_string(lineNo) + ": bad number";
      }
      d.v.push_back(p);
    } else if (tag == "f" || tag == "l") {
      std::vector<int> idx;
      int i;
      while (ls >> i)
        idx.push_back(i - 1);
      (tag == "f" ? d.f : d.l).push_back(idx);
    } else {
      d.error = "line " + std::to_string(lineNo) + ": unknown tag " + tag;
    }
  }
  return d;
}

// Checks the base complex text as a quad mesh, against the input mesh; returns "" when everything holds. Vertices
// past the nodes split arcs: each face has four node corners, and every edge is used once in each direction.
std::string checkBaseComplexText(const std::string& text, const Mesh& mesh) {
  ObjData d = parseObj(text);
  if (!d.error.empty()) return d.error;
  const int V = int(d.v.size());
  if (d.nodes < 0 || d.nodes > V) return "the first line does not give the node count";
  // Closed, manifold along edges and consistently oriented: a->b once and b->a once.
  std::map<std::pair<int, int>, int> directed; // directed edge -> times used
  for (size_t fi = 0; fi < d.f.size(); ++fi) {
    const auto& f = d.f[fi];
    const size_t n = f.size();
    if (std::count_if(f.begin(), f.end(), [&](int v) { return v < d.nodes; }) != 4)
      return "face " + std::to_string(fi) + " has no four node corners";
    if (std::set<int>(f.begin(), f.end()).size() != n) return "face " + std::to_string(fi) + " repeats a corner";
    for (size_t k = 0; k < n; ++k) {
      int a = f[k], b = f[(k + 1) % n];
      if (a < 0 || a >= V || b < 0 || b >= V) return "face " + std::to_string(fi) + " has a bad index";
      if (++directed[{a, b}] > 1)
        return "edge " + std::to_string(a) + "-" + std::to_string(b) + " is used twice in one direction";
    }
  }
  int directedCount = 0;
  for (const auto& kv : directed) {
    directedCount += kv.second;
    auto back = directed.find({kv.first.second, kv.first.first});
    if (back == directed.end() || back->second != kv.second)
      return "edge " + std::to_string(kv.first.first) + "-" + std::to_string(kv.first.second) +
             " is not matched by its reverse";
  }
  // Vertex manifoldness: around v each face gives a link edge from its out-neighbour to its in-neighbour; the faces
  // form one fan iff the link graph is one closed walk (balanced and connected).
  std::vector<std::vector<std::pair<int, int>>> link(V);
  for (const auto& f : d.f)
    for (size_t k = 0, n = f.size(); k < n; ++k)
      link[f[k]].emplace_back(f[(k + 1) % n], f[(k + n - 1) % n]);
  std::vector<int> valence(V, 0);
  for (int v = 0; v < V; ++v) {
    if (link[v].empty()) return "node " + std::to_string(v) + " is in no face";
    std::map<int, int> balance;
    std::map<int, std::vector<int>> adj;
    for (const auto& [a, p] : link[v]) {
      ++balance[a];
      --balance[p];
      adj[a].push_back(p);
      adj[p].push_back(a);
    }
    for (const auto& kv : balance)
      if (kv.second != 0) return "fan of node " + std::to_string(v) + " is open";
    std::set<int> seen{adj.begin()->first};
    std::vector<int> stack{adj.begin()->first};
    while (!stack.empty()) {
      int x = stack.back();
      stack.pop_back();
      for (int y : adj[x])
        if (seen.insert(y).second) stack.push_back(y);
    }
    if (seen.size() != adj.size()) return "node " + std::to_string(v) + " is not manifold";
    valence[v] = int(link[v].size());
  }
  const int E = directedCount / 2, F = int(d.f.size());
  const int chi = int(mesh.n_vertices()) - int(mesh.n_edges()) + int(mesh.n_faces());
  if (V - E + F != chi) return "Euler characteristic " + std::to_string(V - E + F) + " != " + std::to_string(chi);
  // Irregular vertices are nodes at their exact positions with their valence; every other node has valence 4.
  std::map<std::array<double, 3>, int> nodeAt;
  for (int v = 0; v < d.nodes; ++v)
    nodeAt[d.v[v]] = v;
  std::set<int> irregularNodes;
  for (auto vh : mesh.vertices()) {
    if (mesh.valence(vh) == 4) continue;
    auto p = mesh.point(vh);
    auto it = nodeAt.find({p[0], p[1], p[2]});
    if (it == nodeAt.end()) return "irregular vertex " + std::to_string(vh.idx()) + " is no node";
    if (valence[it->second] != int(mesh.valence(vh)))
      return "irregular vertex " + std::to_string(vh.idx()) + " has valence " + std::to_string(valence[it->second]);
    irregularNodes.insert(it->second);
  }
  for (int v = 0; v < V; ++v) {
    if (v >= d.nodes && valence[v] != 2)
      return "vertex " + std::to_string(v) + " on an arc has valence " + std::to_string(valence[v]);
    if (v < d.nodes && !irregularNodes.count(v) && valence[v] != 4)
      return "crossing node " + std::to_string(v) + " has valence " + std::to_string(valence[v]);
  }
  return "";
}

// The named meshes of the real meshes folder that are there (none when it is absent), with their paths.
std::vector<std::pair<std::string, Mesh>> withRealMeshes(const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, Mesh>> meshes;
  if (qltest::meshDir().empty()) return meshes;
  for (const std::string& name : names) {
    const std::string p = qltest::meshDir() + "/" + name;
    if (std::filesystem::exists(p)) meshes.emplace_back(p, loadQuadMesh(p));
  }
  return meshes;
}

struct Layout {
  QuadTopology topo;
  CandidateSet set;
  std::vector<int> selection;
  LayoutCheck check;
};

Layout baseComplex(const Mesh& mesh) {
  Layout L;
  L.topo = buildQuadTopology(mesh);
  CandidateOptions co;
  co.maxWid = 0;
  L.set = findCandidates(L.topo, co);
  for (const Candidate& c : L.set.candidates)
    if (c.Y == 0) L.selection.push_back(c.id);
  L.check = checkLayout(mesh, L.topo, L.set, L.selection);
  return L;
}

std::string baseComplexText(const LayoutCheck& lc) {
  std::ostringstream s;
  writeBaseComplexObj(s, lc);
  return s.str();
}

TEST(LayoutExport, BaseComplexObjOfGeneratedMeshesIsAClosedQuadMesh) {
  for (const Mesh& mesh : {makeSubdividedCube(3), makeTorusWithDefects(), makeSpiralBlob()}) {
    Layout L = baseComplex(mesh);
    ASSERT_TRUE(L.check.valid);
    EXPECT_EQ(checkBaseComplexText(baseComplexText(L.check), mesh), "");
  }
}

TEST(LayoutExport, BaseComplexObjOfRealMeshesIsAClosedQuadMesh) {
  QL_SKIP_WITHOUT_MESHES();
  // Meshes up to ~600 kB (about 10k faces) keep this test within seconds (the arrangement tests take larger ones).
  for (const std::string& path : qltest::realMeshes(600u << 10)) {
    Mesh mesh = loadQuadMesh(path);
    Layout L = baseComplex(mesh);
    ASSERT_TRUE(L.check.valid) << path;
    EXPECT_EQ(checkBaseComplexText(baseComplexText(L.check), mesh), "") << path;
  }
}

// Optimal layouts use candidates with Y >= 1 (face pieces, crossings inside faces and on edges).
TEST(LayoutExport, SolvedLayoutsAreClosedQuadMeshes) {
  std::vector<std::pair<std::string, Mesh>> meshes = withRealMeshes({"fandisk_qf_1k.obj"});
  meshes.emplace(meshes.begin(), "torus with defects", makeTorusWithDefects());
  for (auto& [name, mesh] : meshes) {
    LayoutPipeline pl(std::make_shared<Mesh>(mesh));
    SolverOptions so;
    so.timeLimitSeconds = 30;
    LayoutSolution sol = pl.solve(1000, so);
    ASSERT_NE(sol.best(), nullptr) << name;
    const LayoutCheck& lc = *sol.best();
    ASSERT_TRUE(lc.valid) << name;
    int wide = 0;
    for (int id : sol.solver.best)
      wide += pl.candidates().candidates[id].Y > 0;
    EXPECT_GT(wide, 0) << name << ": the optimum should use wide candidates";
    EXPECT_EQ(checkBaseComplexText(baseComplexText(lc), mesh), "") << name;
  }
}

// The layouts `solve` returns on real meshes, proved or not (a node limit keeps it short and deterministic; one
// slice of both searches runs at 256 nodes): each exported base complex is a closed quad mesh of its own.
TEST(LayoutExport, SolvedLayoutsOfRealMeshesAreClosedQuadMeshes) {
  QL_SKIP_WITHOUT_MESHES();
  int improved = 0, meshes = 0;
  for (const std::string& path : qltest::realMeshes(600u << 10)) {
    LayoutPipeline pl(std::make_shared<Mesh>(loadQuadMesh(path)));
    SolverOptions so;
    so.nodeLimit = 300;
    so.improveEvery = 256;
    so.improveFirstAt = 256;
    so.maxTies = 1;
    LayoutSolution sol = pl.solve(1000, so);
    ASSERT_NE(sol.best(), nullptr) << path;
    const LayoutCheck& lc = *sol.best();
    ASSERT_TRUE(lc.valid) << path;
    EXPECT_EQ(checkBaseComplexText(baseComplexText(lc), pl.mesh()), "") << path;
    improved += sol.solver.best != pl.initialSelection();
    ++meshes;
  }
  EXPECT_GT(improved, meshes / 2) << "most layouts are not the base complex itself";
}

TEST(LayoutExport, CheckerRejectsBrokenBaseComplexes) {
  Mesh cube = makeSubdividedCube(2);
  Layout L = baseComplex(cube);
  std::string good = baseComplexText(L.check);
  ASSERT_EQ(checkBaseComplexText(good, cube), "");
  // Drop the last face: open. Flip one face: inconsistent orientation. Move a corner node: not at its vertex.
  std::string open = good.substr(0, good.rfind("\nf ") + 1);
  EXPECT_NE(checkBaseComplexText(open, cube), "");
  LayoutCheck flipped = L.check;
  std::reverse(flipped.patches[0].nodes.begin(), flipped.patches[0].nodes.end());
  EXPECT_NE(checkBaseComplexText(baseComplexText(flipped), cube), "");
  LayoutCheck moved = L.check;
  moved.nodes[0].position[0] += 1e-9;
  EXPECT_NE(checkBaseComplexText(baseComplexText(moved), cube), "");
}

// A torus of 16 irregular vertices laid out in 16 patches, where several arcs join the same two nodes: the split
// sides make it a manifold quad mesh, and without the vertices that split them it is none.
TEST(LayoutExport, ArcsBetweenTheSameNodesAreEdgesOfTheirOwn) {
  TorusOptions o;
  o.ringSegments = 16;
  o.tubeSegments = 20;
  const Mesh mesh = makeTorusWithDefects(o);
  LayoutPipeline pl(std::make_shared<Mesh>(mesh));
  SolverOptions so;
  so.nodeLimit = 20000;
  LayoutSolution sol = pl.solve(1000, so);
  ASSERT_NE(sol.best(), nullptr);
  ASSERT_EQ(sol.best()->patches.size(), 16u);
  const std::string text = baseComplexText(*sol.best());
  EXPECT_EQ(checkBaseComplexText(text, mesh), "");
  const ObjData d = parseObj(text);
  ASSERT_GT(d.v.size(), size_t(d.nodes)) << "the layout should have arcs between the same two nodes";
  std::ostringstream merged; // the nodes and their faces' corners only
  merged.precision(17);
  merged << text.substr(0, text.find('\n') + 1);
  for (int v = 0; v < d.nodes; ++v)
    merged << "v " << d.v[v][0] << ' ' << d.v[v][1] << ' ' << d.v[v][2] << '\n';
  for (const auto& f : d.f) {
    merged << 'f';
    for (int v : f)
      if (v < d.nodes) merged << ' ' << v + 1;
    merged << '\n';
  }
  const std::string error = checkBaseComplexText(merged.str(), mesh);
  EXPECT_NE(error.find("is used twice in one direction"), std::string::npos) << error;
}

TEST(LayoutExport, PatchesTxtHasOneLabelPerFaceInOrder) {
  Mesh mesh = makeSpiralBlob();
  Layout L = baseComplex(mesh);
  std::ostringstream s;
  writePatchesTxt(s, L.check);
  std::istringstream in(s.str());
  std::vector<int> labels;
  int x;
  while (in >> x)
    labels.push_back(x);
  ASSERT_EQ(labels.size(), mesh.n_faces());
  EXPECT_EQ(labels, L.check.patchOfFace);
  std::set<int> used(labels.begin(), labels.end());
  EXPECT_EQ(used.size(), L.check.patches.size());
  EXPECT_GE(*used.begin(), 0);
  EXPECT_LT(*used.rbegin(), int(L.check.patches.size()));
}

TEST(LayoutExport, SeparatricesObjHasOnePolylinePerCandidate) {
  Mesh mesh = makeTorusWithDefects();
  Layout L = baseComplex(mesh);
  std::ostringstream s;
  writeSeparatricesObj(s, L.check);
  ObjData d = parseObj(s.str());
  ASSERT_EQ(d.error, "");
  ASSERT_EQ(d.l.size(), L.selection.size());
  for (size_t i = 0; i < d.l.size(); ++i) {
    const Candidate& c = L.set.candidates[L.selection[i]];
    ASSERT_EQ(d.l[i].size(), candidatePieces(L.topo, c).size() + 1); // edge pieces only: one point per vertex passed
    auto p0 = mesh.point(Mesh::VertexHandle(c.vertex0)), p1 = mesh.point(Mesh::VertexHandle(c.vertex1));
    EXPECT_EQ(d.v[d.l[i].front()], (std::array<double, 3>{p0[0], p0[1], p0[2]}));
    EXPECT_EQ(d.v[d.l[i].back()], (std::array<double, 3>{p1[0], p1[1], p1[2]}));
  }
}

TEST(LayoutExport, OutputIsDeterministic) {
  Mesh mesh = makeSpiralBlob();
  Layout a = baseComplex(mesh), b = baseComplex(mesh);
  std::ostringstream s1, s2;
  writeBaseComplexObj(s1, a.check);
  writeSeparatricesObj(s1, a.check);
  writePatchesTxt(s1, a.check);
  writeBaseComplexObj(s2, b.check);
  writeSeparatricesObj(s2, b.check);
  writePatchesTxt(s2, b.check);
  EXPECT_EQ(s1.str(), s2.str());
}

TEST(LayoutExport, NumbersRoundTripWithSeventeenDigits) {
  LayoutCheck lc;
  LayoutNode n;
  n.position = OpenMesh::Vec3d(0.1, 1.0 / 3.0, -123456.789012345678);
  lc.nodes.push_back(n);
  std::ostringstream s;
  writeBaseComplexObj(s, lc);
  ObjData d = parseObj(s.str());
  ASSERT_EQ(d.v.size(), 1u);
  EXPECT_EQ(d.v[0], (std::array<double, 3>{0.1, 1.0 / 3.0, -123456.789012345678}));
}

// The integers of the list that follows `key` on a line of layout.json ("key": [1, 2, 3]), or of the number after it.
std::vector<int> intsAfter(const std::string& line, const std::string& key) {
  std::vector<int> out;
  size_t pos = line.find("\"" + key + "\": ");
  if (pos == std::string::npos) return out;
  pos += key.size() + 4;
  const bool list = line[pos] == '[';
  const size_t end = list ? line.find(']', pos) : line.find_first_of(",}", pos);
  std::istringstream in(line.substr(pos + (list ? 1 : 0), end - pos - (list ? 1 : 0)));
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stoi(item));
  return out;
}

// Reads layout.json line by line and checks it against itself and against base_complex.obj: every side of a patch
// is its arc in the stated direction between consecutive corners, the patch is on the side of the arc the arc says,
// the patch across is the one on the arc's other side, the labels add up to the mesh faces, and patch k has the
// corners of face k + 1 of base_complex.obj. Returns "" when everything holds.
std::string checkLayoutJson(const std::string& json, const std::string& baseComplex, int meshFaces) {
  struct Arc {
    int node0, node1, candidate, left, right;
  };
  std::vector<Arc> arcs;
  std::vector<std::vector<int>> corners, sides, forward, across;
  std::vector<int> faces;
  std::istringstream in(json);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("{\"nodes\": [") != std::string::npos) {
      const std::vector<int> n = intsAfter(line, "nodes");
      if (n.size() != 2) return "an arc line without two nodes: " + line.substr(0, 80);
      arcs.push_back({n[0], n[1], intsAfter(line, "candidate").at(0), intsAfter(line, "left").at(0),
                      intsAfter(line, "right").at(0)});
    } else if (line.find("{\"corners\": ") != std::string::npos) {
      corners.push_back(intsAfter(line, "corners"));
      sides.push_back(intsAfter(line, "sides"));
      forward.push_back(intsAfter(line, "forward"));
      across.push_back(intsAfter(line, "neighbours"));
      faces.push_back(intsAfter(line, "faces").at(0));
    }
  }
  const ObjData obj = parseObj(baseComplex);
  if (obj.f.size() != corners.size()) return "patch count differs from base_complex.obj";
  int labelled = 0;
  for (size_t c = 0; c < corners.size(); ++c) {
    const std::string at = "patch " + std::to_string(c) + ": ";
    const size_t n = corners[c].size();
    if (sides[c].size() != n || forward[c].size() != n || across[c].size() != n) return at + "lists differ in size";
    std::vector<int> objCorners; // face c + 1 without the vertices that split its sides
    for (int v : obj.f[c])
      if (v < obj.nodes) objCorners.push_back(v);
    if (corners[c] != objCorners) return at + "corners differ from base_complex.obj";
    for (size_t k = 0; k < n; ++k) {
      const int a = sides[c][k];
      if (a < 0 || a >= int(arcs.size())) return at + "bad arc";
      const Arc& arc = arcs[size_t(a)];
      const int from = corners[c][k], to = corners[c][(k + 1) % n];
      if (forward[c][k] ? (arc.node0 != from || arc.node1 != to) : (arc.node0 != to || arc.node1 != from))
        return at + "side " + std::to_string(k) + " does not join its corners";
      if ((forward[c][k] ? arc.left : arc.right) != int(c)) return at + "not on the side its arc names";
      if (across[c][k] != (forward[c][k] ? arc.right : arc.left)) return at + "wrong neighbour";
    }
    labelled += faces[c];
  }
  if (labelled != meshFaces) return "labels count " + std::to_string(labelled) + " faces";
  for (const Arc& arc : arcs)
    if ((arc.left < 0 || arc.right < 0) != (arc.candidate < 0)) return "an arc without a patch on a side";
  return "";
}

} // namespace

TEST(LayoutExport, LayoutJsonAgreesWithItselfAndWithTheBaseComplex) {
  std::vector<std::pair<std::string, Mesh>> meshes =
      withRealMeshes({"fandisk_quad.obj", "open/inspired_mesh_quads_conjugate_open.obj"});
  meshes.emplace(meshes.begin(), "torus with defects", makeTorusWithDefects());
  meshes.emplace(meshes.begin() + 1, "spiral blob", makeSpiralBlob());
  for (auto& [name, mesh] : meshes) {
    LayoutPipeline pl(std::make_shared<Mesh>(mesh));
    SolverOptions so;
    so.nodeLimit = 2000;
    LayoutSolution sol = pl.solve(1000, so);
    ASSERT_NE(sol.best(), nullptr) << name;
    std::ostringstream json;
    writeLayoutJson(json, *sol.best());
    EXPECT_EQ(checkLayoutJson(json.str(), baseComplexText(*sol.best()), int(mesh.n_faces())), "") << name;
    EXPECT_NE(json.str().find("\"valid\": true"), std::string::npos) << name;
  }
  // The checker sees a wrong direction.
  Layout L = baseComplex(makeSubdividedCube(2));
  L.check.patches[0].forward[0] ^= 1;
  std::ostringstream broken;
  writeLayoutJson(broken, L.check);
  EXPECT_NE(checkLayoutJson(broken.str(), baseComplexText(L.check), 24), "");
}
