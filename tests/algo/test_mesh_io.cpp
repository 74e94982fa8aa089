// Tests of mesh input: every rejection names the element and the problem; good files in every format load in
// file order; no byte sequence crashes the loader; the command line reports bad input with exit code 2.
#include <gtest/gtest.h>

// OpenMesh's IO templates trip a GCC 12 false positive (-Wmaybe-uninitialized in PropertyT::push_back).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#pragma GCC diagnostic pop

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "algo/core/error.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "tests/algo/test_helpers.h"

namespace {

namespace fs = std::filesystem;
using ql::Mesh;

// A fresh folder under the system temporary directory, removed with everything in it at the end of the test.
class TempDir {
public:
  TempDir() {
    static std::atomic<int> counter{0};
    std::random_device device;
    path_ = fs::temp_directory_path() / ("ql_test_mesh_io_" + std::to_string(::getpid()) + "_" +
                                         std::to_string(counter++) + "_" + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  // Writes bytes to a file of the folder and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path p = path_ / name;
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p.string();
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  fs::path path_;
};

// The unit cube, faces counter-clockwise seen from outside (0-based vertex numbers in the comments).
const std::array<std::array<double, 3>, 8> kCubePoints{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
const std::vector<std::vector<int>> kCubeFaces{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                               {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};

// OBJ text of the given polygons (0-based indices in, 1-based in the file), vertices first.
std::string objOf(const std::vector<std::array<double, 3>>& points, const std::vector<std::vector<int>>& faces) {
  std::ostringstream out;
  for (const auto& p : points)
    out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& f : faces) {
    out << "f";
    for (int v : f)
      out << " " << v + 1;
    out << "\n";
  }
  return out.str();
}

std::vector<std::array<double, 3>> cubePoints(double dx = 0) {
  std::vector<std::array<double, 3>> points(kCubePoints.begin(), kCubePoints.end());
  for (auto& p : points)
    p[0] += dx;
  return points;
}

std::string cubeObj() {
  return objOf(cubePoints(), kCubeFaces);
}

// Loads the file expecting an InputError whose single-line message contains every one of the parts.
void expectRejected(const std::string& path, const std::vector<std::string>& parts,
                    const ql::LoadOptions& options = {}) {
  try {
    ql::loadQuadMesh(path, options);
    ADD_FAILURE() << path << " was accepted";
  } catch (const ql::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind(path, 0), 0u) << "the message does not start with the file name: " << message;
    for (const std::string& part : parts)
      EXPECT_NE(message.find(part), std::string::npos) << message;
  }
}

// The vertex indices of face f, starting at the first vertex the file lists.
std::vector<int> faceVertices(const Mesh& mesh, int f) {
  std::vector<int> out;
  for (auto v : mesh.fv_range(Mesh::FaceHandle(f)))
    out.push_back(v.idx());
  return out;
}

// Writes the mesh as an OpenMesh .om file without OpenMesh's log line.
bool writeOm(const Mesh& mesh, const std::string& path) {
  omlog().disable();
  const bool ok = OpenMesh::IO::write_mesh(mesh, path);
  omlog().enable();
  return ok;
}

// ---- good input ---------------------------------------------------------------------------------------------------

TEST(MeshIo, ObjCubeLoadsInFileOrder) {
  TempDir dir;
  const Mesh mesh = ql::loadQuadMesh(dir.write("cube.obj", cubeObj()));
  ASSERT_EQ(mesh.n_vertices(), 8u);
  ASSERT_EQ(mesh.n_faces(), 6u);
  for (int v = 0; v < 8; ++v)
    EXPECT_EQ(mesh.point(Mesh::VertexHandle(v)),
              OpenMesh::Vec3d(kCubePoints[v][0], kCubePoints[v][1], kCubePoints[v][2]));
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(faceVertices(mesh, f), kCubeFaces[f]) << "face " << f;
}

TEST(MeshIo, ObjAcceptsAllCornerForms) {
  TempDir dir;
  std::string text = "# a cube with texture coordinates and normals\r\nmtllib cube.mtl\no cube\n";
  for (const auto& p : kCubePoints)
    text += "v\t" + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " 1.0\r\n";
  text += "vt 0 0\nvt 1 0\nvn 0 0 1\ng side\ns off\nusemtl red\n\n";
  text += "f 1/1 4/2 3/1 2/2\n";         // a/b
  text += "f 5/1/1 6/2/1 7/1/1 8/2/1\n"; // a/b/c
  text += "f 1//1 2//1 6//1 5//1\n";     // a//c
  text += "f -6 -5 -1 -2\n";             // relative: 3 4 8 7
  text += "f +1 5 8 4\n";                // explicit sign
  text += "f 2 3 7 6   # a comment after a face\n";
  const Mesh mesh = ql::loadQuadMesh(dir.write("forms.obj", text));
  ASSERT_EQ(mesh.n_faces(), 6u);
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(faceVertices(mesh, f), kCubeFaces[f]) << "face " << f;
}

TEST(MeshIo, OffCubeLoads) {
  TempDir dir;
  std::ostringstream off;
  off << "OFF\n# the unit cube\n8 6 12\n";
  for (const auto& p : kCubePoints)
    off << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& f : kCubeFaces)
    off << "4 " << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << "\n";
  const Mesh mesh = ql::loadQuadMesh(dir.write("cube.off", off.str()));
  ASSERT_EQ(mesh.n_faces(), 6u);
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(faceVertices(mesh, f), kCubeFaces[f]);
}

// PLY text/binary of the cube; `faces` overrides the face list, `declaredFaces` the header's face count.
std::string plyOf(const std::string& format, const std::vector<std::vector<int>>& faces, int declaredFaces = -1) {
  std::ostringstream out;
  out << "ply\nformat " << format << " 1.0\ncomment made by the test\nelement vertex 8\n"
      << "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      << "element face " << (declaredFaces >= 0 ? declaredFaces : static_cast<int>(faces.size())) << "\n"
      << "property list uchar int vertex_indices\nend_header\n";
  if (format == "ascii") {
    for (const auto& p : kCubePoints)
      out << p[0] << " " << p[1] << " " << p[2] << " 255\n";
    for (const auto& f : faces) {
      out << f.size();
      for (int v : f)
        out << " " << v;
      out << "\n";
    }
    return out.str();
  }
  const bool big = format == "binary_big_endian";
  auto put = [&](const void* data, size_t size) {
    const auto* bytes = static_cast<const char*>(data);
    for (size_t i = 0; i < size; ++i)
      out.put(bytes[big ? size - 1 - i : i]); // the test host is little endian
  };
  for (const auto& p : kCubePoints) {
    for (double c : p) {
      const float f = static_cast<float>(c);
      put(&f, 4);
    }
    out.put(static_cast<char>(255));
  }
  for (const auto& f : faces) {
    out.put(static_cast<char>(f.size()));
    for (int v : f) {
      const int32_t i = v;
      put(&i, 4);
    }
  }
  return out.str();
}

TEST(MeshIo, PlyCubeLoadsInEveryEncoding) {
  TempDir dir;
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    const Mesh mesh = ql::loadQuadMesh(dir.write("cube_" + format + ".ply", plyOf(format, kCubeFaces)));
    ASSERT_EQ(mesh.n_vertices(), 8u);
    ASSERT_EQ(mesh.n_faces(), 6u);
    EXPECT_EQ(mesh.point(Mesh::VertexHandle(6)), OpenMesh::Vec3d(1, 1, 1));
    for (int f = 0; f < 6; ++f)
      EXPECT_EQ(faceVertices(mesh, f), kCubeFaces[f]);
  }
}

TEST(MeshIo, OmCubeLoads) {
  TempDir dir;
  const Mesh cube = ql::makeSubdividedCube(3);
  const std::string path = dir.file("cube.om");
  ASSERT_TRUE(writeOm(cube, path));
  const Mesh mesh = ql::loadQuadMesh(path);
  ASSERT_EQ(mesh.n_vertices(), cube.n_vertices());
  ASSERT_EQ(mesh.n_faces(), cube.n_faces());
  for (int f = 0; f < static_cast<int>(cube.n_faces()); ++f)
    ASSERT_EQ(faceVertices(mesh, f), faceVertices(cube, f));
}

TEST(MeshIo, GeneratedMeshesPassValidation) {
  EXPECT_NO_THROW(ql::validateQuadMesh(ql::makeSubdividedCube(2), "cube"));
}

// ---- rejections ---------------------------------------------------------------------------------------------------

TEST(MeshIo, RejectsMissingFile) {
  TempDir dir;
  expectRejected(dir.file("nothing_here.obj"), {"not found"});
}

TEST(MeshIo, RejectsEmptyFile) {
  TempDir dir;
  expectRejected(dir.write("empty.obj", ""), {"empty"});
  expectRejected(dir.write("comments.obj", "# nothing but a comment\n\n"), {"no vertices"});
  expectRejected(dir.write("points.obj", "v 0 0 0\nv 1 0 0\n"), {"no faces"});
  expectRejected(dir.write("empty.off", ""), {"empty"});
  expectRejected(dir.write("empty.ply", ""), {"empty"});
  expectRejected(dir.write("empty.om", ""), {"empty"});
}

TEST(MeshIo, RejectsRandomBytes) {
  TempDir dir;
  std::mt19937 random(7);
  std::string bytes(4096, '\0');
  for (char& c : bytes)
    c = static_cast<char>(random());
  for (const std::string ext : {".obj", ".off", ".ply", ".om"})
    expectRejected(dir.write("noise" + ext, bytes), {});
}

TEST(MeshIo, RejectsUnknownExtension) {
  TempDir dir;
  expectRejected(dir.write("cube.stl", cubeObj()), {"unsupported file type", ".stl"});
}

TEST(MeshIo, RejectsTriangle) {
  TempDir dir;
  auto faces = kCubeFaces;
  faces[1] = {4, 5, 6};
  expectRejected(dir.write("triangle.obj", objOf(cubePoints(), faces)), {"face 1", "triangle", "3 vertices"});
}

TEST(MeshIo, RejectsPentagon) {
  TempDir dir;
  auto faces = kCubeFaces;
  faces[3] = {2, 3, 7, 6, 1};
  expectRejected(dir.write("pentagon.obj", objOf(cubePoints(), faces)), {"face 3", "pentagon", "5 vertices"});
}

TEST(MeshIo, RejectsDegenerateFace) {
  TempDir dir;
  auto faces = kCubeFaces;
  faces[4] = {0, 4, 4, 3};
  expectRejected(dir.write("repeat.obj", objOf(cubePoints(), faces)), {"face 4", "degenerate", "vertex 4"});
}

TEST(MeshIo, RejectsIndexOutOfRange) {
  TempDir dir;
  auto faces = kCubeFaces;
  faces[2] = {0, 1, 5, 8}; // written as 9 in the 1-based file
  expectRejected(dir.write("range.obj", objOf(cubePoints(), faces)), {"face 2", "vertex 8", "does not exist"});
  expectRejected(dir.write("zero.obj", cubeObj() + "f 0 1 2 3\n"), {"face 6", "index 0"});
  expectRejected(dir.write("relative.obj", cubeObj() + "f -1 -2 -3 -9\n"), {"face 6", "vertex -1", "does not exist"});
  std::ostringstream off;
  off << "OFF\n8 6 0\n";
  for (const auto& p : kCubePoints)
    off << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (int f = 0; f < 6; ++f)
    off << "4 " << kCubeFaces[f][0] << " " << kCubeFaces[f][1] << " " << (f == 5 ? 42 : kCubeFaces[f][2]) << " "
        << kCubeFaces[f][3] << "\n";
  expectRejected(dir.write("range.off", off.str()), {"face 5", "vertex 42", "does not exist"});
}

TEST(MeshIo, RejectsNonFiniteCoordinates) {
  TempDir dir;
  for (const std::string bad : {"nan", "-inf", "1e999", "NaN"}) {
    SCOPED_TRACE(bad);
    std::string text = cubeObj();
    const size_t at = text.find("v 0 1 0"); // vertex 3
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 7, "v 0 " + bad + " 0");
    expectRejected(dir.write("nan.obj", text), {"vertex 3", "non-finite"});
  }
}

TEST(MeshIo, RejectsNonFiniteCoordinatesInBinaryPly) {
  TempDir dir;
  std::string bytes = plyOf("binary_little_endian", kCubeFaces);
  const size_t body = bytes.find("end_header\n") + 11;
  const float nan = std::nanf("");
  std::memcpy(&bytes[body + 2 * 13 + 4], &nan, 4); // vertex 2, y
  expectRejected(dir.write("nan.ply", bytes), {"vertex 2", "non-finite"});
}

TEST(MeshIo, RejectsUnparseableLines) {
  TempDir dir;
  expectRejected(dir.write("word.obj", cubeObj() + "hello world\n"), {"line 15", "unknown OBJ statement 'hello'"});
  expectRejected(dir.write("coord.obj", "v 0 zero 0\n" + cubeObj()), {"vertex 0", "'zero' is not a number"});
  expectRejected(dir.write("ref.obj", cubeObj() + "f 1 2/x 3 4\n"), {"face 6", "malformed vertex reference '2/x'"});
  expectRejected(dir.write("header.off", "OFFICE\n"), {"not an OFF file"});
  expectRejected(dir.write("header.ply", "plyx\n"), {"not a PLY file"});
  expectRejected(dir.write("header.om", "PK\x03\x04 not an om file at all"), {"not an OpenMesh"});
}

TEST(MeshIo, RejectsTruncatedFiles) {
  TempDir dir;
  const std::string obj = cubeObj();
  // A face line cut off: "f 2 3 7 6" becomes "f 2 3".
  expectRejected(dir.write("cut_face.obj", obj.substr(0, obj.size() - 5)), {"face 5", "2 vertices", "truncated"});
  // A vertex line cut off: only the first 7 lines, the last one shortened to two coordinates.
  std::string vertexCut = obj.substr(0, obj.find("v 1 1 1") + 5);
  expectRejected(dir.write("cut_vertex.obj", vertexCut), {"vertex 6", "2 coordinates", "truncated"});
  // A corner cut after its slash.
  expectRejected(dir.write("cut_slash.obj", obj.substr(0, obj.size() - 4) + "7/"), {"face 5", "'7/'", "truncated"});

  std::ostringstream off;
  off << "OFF\n8 6 12\n";
  for (const auto& p : kCubePoints)
    off << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (int f = 0; f < 5; ++f)
    off << "4 " << kCubeFaces[f][0] << " " << kCubeFaces[f][1] << " " << kCubeFaces[f][2] << " " << kCubeFaces[f][3]
        << "\n";
  expectRejected(dir.write("short.off", off.str()), {"5 of 6 faces", "truncated"});
  expectRejected(dir.write("cut_face.off", off.str() + "4 1 2"), {"face 5", "declares 4 vertices but lists 2"});

  const std::string binary = plyOf("binary_little_endian", kCubeFaces);
  expectRejected(dir.write("short_binary.ply", binary.substr(0, binary.size() - 9)), {"truncated"});
  expectRejected(dir.write("header_only.ply", binary.substr(0, binary.find("end_header"))), {"end_header"});
  const std::string ascii = plyOf("ascii", kCubeFaces);
  expectRejected(dir.write("short_ascii.ply", ascii.substr(0, ascii.size() - 6)), {"face 5", "truncated"});

  const std::string om = dir.file("cube.om");
  ASSERT_TRUE(writeOm(ql::makeSubdividedCube(2), om));
  std::ifstream in(om, std::ios::binary);
  const std::string omBytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expectRejected(dir.write("short.om", omBytes.substr(0, 40)), {"truncated"});
}

TEST(MeshIo, PlyFaceCountMustMatchTheHeader) {
  TempDir dir;
  // One more face than declared: data after the last element.
  auto faces = kCubeFaces;
  faces.push_back({0, 1, 2, 3});
  expectRejected(dir.write("extra.ply", plyOf("binary_little_endian", faces, 6)), {"after the last element"});
  // A non-manifold seventh face is named, not silently dropped.
  auto nonManifold = kCubeFaces;
  nonManifold.push_back({1, 0, 3, 2});
  expectRejected(dir.write("third.ply", plyOf("ascii", nonManifold)), {"face 6"});
}

TEST(MeshIo, RejectsNonManifoldEdge) {
  TempDir dir;
  auto points = cubePoints();
  points.push_back({0, -1, 0});
  points.push_back({1, -1, 0});
  auto faces = kCubeFaces;
  faces.push_back({1, 0, 8, 9}); // a fin on the edge 0-1, which faces 0 and 2 already share
  expectRejected(dir.write("fin.obj", objOf(points, faces)),
                 {"face 6", "third face on the edge between vertex 0 and vertex 1", "non-manifold edge"});
}

TEST(MeshIo, RejectsNonManifoldVertex) {
  TempDir dir;
  // Two cubes touching at one corner: vertex 6 = (1,1,1) of the first is vertex 0 of the second.
  auto points = cubePoints();
  std::vector<std::vector<int>> faces = kCubeFaces;
  std::vector<int> second(8);
  second[0] = 6;
  for (int v = 1; v < 8; ++v) {
    second[v] = static_cast<int>(points.size());
    points.push_back({kCubePoints[v][0] + 1, kCubePoints[v][1] + 1, kCubePoints[v][2] + 1});
  }
  for (const auto& f : kCubeFaces)
    faces.push_back({second[f[0]], second[f[1]], second[f[2]], second[f[3]]});
  expectRejected(dir.write("touching.obj", objOf(points, faces)), {"vertex 6", "non-manifold", "2 separate fans"});

  // A bow-tie: two quads sharing only vertex 2 (rejected before the boundary).
  const std::string bowTie = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 1 0\nv 2 2 0\nv 1 2 0\nf 1 2 3 4\nf 3 5 6 7\n";
  expectRejected(dir.write("bowtie.obj", bowTie), {"vertex 2", "non-manifold"});
  expectRejected(dir.write("bowtie2.obj", bowTie), {"vertex 2", "non-manifold"}, ql::LoadOptions{true});
}

TEST(MeshIo, RejectsFlippedFace) {
  TempDir dir;
  for (int flipped : {0, 2, 5}) {
    SCOPED_TRACE(flipped);
    auto faces = kCubeFaces;
    std::reverse(faces[flipped].begin(), faces[flipped].end());
    expectRejected(dir.write("flipped.obj", objOf(cubePoints(), faces)),
                   {"face " + std::to_string(flipped) + " (line", "is flipped", "same way as in neighbouring face",
                    "inconsistent orientation"});
  }
}

TEST(MeshIo, RejectsNonOrientableMesh) {
  TempDir dir;
  // A Moebius band of four quads: bottom vertices 0..3, top vertices 4..7, the last quad glued with a half twist.
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < 4; ++i)
    points.push_back({double(i), 0, 0});
  for (int i = 0; i < 4; ++i)
    points.push_back({double(i), 0, 1});
  const std::vector<std::vector<int>> faces{{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 0, 7}};
  expectRejected(dir.write("moebius.obj", objOf(points, faces)), {"not orientable"}, ql::LoadOptions{true});
}

TEST(MeshIo, RejectsUnreferencedVertex) {
  TempDir dir;
  auto points = cubePoints();
  points.insert(points.begin() + 3, {5, 5, 5});
  auto faces = kCubeFaces;
  for (auto& f : faces)
    for (int& v : f)
      if (v >= 3) ++v;
  expectRejected(dir.write("lonely.obj", objOf(points, faces)), {"vertex 3", "not used by any face"});
}

TEST(MeshIo, AcceptsSeveralComponentsUnlessOneIsAsked) {
  TempDir dir;
  auto points = cubePoints();
  auto moved = cubePoints(3);
  points.insert(points.end(), moved.begin(), moved.end());
  auto faces = kCubeFaces;
  for (const auto& f : kCubeFaces)
    faces.push_back({f[0] + 8, f[1] + 8, f[2] + 8, f[3] + 8});
  const std::string path = dir.write("two.obj", objOf(points, faces));
  const Mesh mesh = ql::loadQuadMesh(path);
  EXPECT_EQ(mesh.n_faces(), 12u);
  ql::LoadOptions oneOnly;
  oneOnly.allowComponents = false;
  expectRejected(path, {"2 connected components", "face 6"}, oneOnly);
}

TEST(MeshIo, AcceptsOpenMeshUnlessClosedOnesAreAsked) {
  TempDir dir;
  // A 2 x 2 grid patch; vertex 0 is on its boundary.
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      points.push_back({double(i), double(j), 0});
  const std::vector<std::vector<int>> faces{{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
  const std::string path = dir.write("grid.obj", objOf(points, faces));
  EXPECT_EQ(ql::loadQuadMesh(path).n_faces(), 4u);
  ql::LoadOptions closedOnly;
  closedOnly.allowBoundary = false;
  try {
    ql::loadQuadMesh(path, closedOnly);
    ADD_FAILURE() << "the open grid was accepted as closed";
  } catch (const ql::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": the mesh is open (boundary at vertex 0) and only closed meshes are accepted here");
  }
}

TEST(MeshIo, RejectsOpenMeshPinchedAtABoundaryVertex) {
  TempDir dir;
  // Two squares sharing only vertex 2: the boundary passes it twice (two fans).
  const std::vector<std::array<double, 3>> points{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                  {2, 1, 0}, {2, 2, 0}, {1, 2, 0}};
  const std::vector<std::vector<int>> faces{{0, 1, 2, 3}, {2, 4, 5, 6}};
  expectRejected(dir.write("pinched.obj", objOf(points, faces)), {"vertex 2", "non-manifold"});
}

TEST(MeshIo, ValidateQuadMeshChecksInMemoryMeshes) {
  Mesh mesh = ql::makeSubdividedCube(1);
  EXPECT_NO_THROW(ql::validateQuadMesh(mesh, "cube"));
  mesh.add_vertex(Mesh::Point(9, 9, 9));
  try {
    ql::validateQuadMesh(mesh, "cube+1");
    ADD_FAILURE() << "an isolated vertex was accepted";
  } catch (const ql::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cube+1: vertex 8 is not used"), std::string::npos) << e.what();
  }
  Mesh triangle;
  std::vector<Mesh::VertexHandle> v;
  for (int i = 0; i < 3; ++i)
    v.push_back(triangle.add_vertex(Mesh::Point(i, i * i, 0)));
  triangle.add_face(v);
  EXPECT_THROW(ql::validateQuadMesh(triangle, "tri"), ql::InputError);
  Mesh bad = ql::makeSubdividedCube(1);
  bad.point(Mesh::VertexHandle(5))[1] = std::nan("");
  EXPECT_THROW(ql::validateQuadMesh(bad, "nan"), ql::InputError);
}

// ---- robustness ---------------------------------------------------------------------------------------------------

// Loads the bytes as a file of the given extension: only a mesh or an InputError may come out.
void loadOrReject(const TempDir& dir, const std::string& bytes, const std::string& ext, int& loaded) {
  const std::string path = dir.write("fuzz" + ext, bytes);
  try {
    const Mesh mesh = ql::loadQuadMesh(path);
    ++loaded;
    EXPECT_GT(mesh.n_faces(), 0u);
  } catch (const ql::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(MeshIo, FuzzedBytesGiveAMeshOrAnInputError) {
  TempDir dir;
  std::mt19937 random(12345);
  std::ostringstream objText;
  {
    const Mesh cube = ql::makeSubdividedCube(2);
    for (auto v : cube.vertices())
      objText << "v " << cube.point(v)[0] << " " << cube.point(v)[1] << " " << cube.point(v)[2] << "\n";
    for (auto f : cube.faces()) {
      objText << "f";
      for (auto v : cube.fv_range(f))
        objText << " " << v.idx() + 1;
      objText << "\n";
    }
  }
  const std::string obj = objText.str();
  const std::string ply = plyOf("binary_little_endian", kCubeFaces);
  const std::string om = dir.file("seed.om");
  ASSERT_TRUE(writeOm(ql::makeSubdividedCube(2), om));
  std::ifstream in(om, std::ios::binary);
  const std::string omBytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  int loaded = 0;
  const char alphabet[] = "v f 0123456789-./#\n\t e+nai";
  for (int round = 0; round < 40; ++round) {
    // Random bytes, random text from the OBJ alphabet, a random truncation, random byte changes.
    std::string noise(random() % 300, '\0');
    for (char& c : noise)
      c = static_cast<char>(random());
    std::string text(random() % 300, '\0');
    for (char& c : text)
      c = alphabet[random() % (sizeof(alphabet) - 1)];
    for (const std::string ext : {".obj", ".off", ".ply", ".om"})
      loadOrReject(dir, noise, ext, loaded);
    loadOrReject(dir, text, ".obj", loaded);
    loadOrReject(dir, obj.substr(0, random() % obj.size()), ".obj", loaded);
    loadOrReject(dir, ply.substr(0, random() % ply.size()), ".ply", loaded);
    loadOrReject(dir, omBytes.substr(0, random() % omBytes.size()), ".om", loaded);
    for (const std::string* seed : {&obj, &ply, &omBytes}) {
      std::string mutated = *seed;
      for (int k = 0; k < 3; ++k)
        mutated[random() % mutated.size()] = static_cast<char>(random());
      loadOrReject(dir, mutated, seed == &obj ? ".obj" : seed == &ply ? ".ply" : ".om", loaded);
    }
  }
  loadOrReject(dir, obj, ".obj", loaded);
  EXPECT_GE(loaded, 1); // the untouched cube at least
}

// ---- the real meshes ----------------------------------------------------------------------------------------------

TEST(MeshIo, EveryRealMeshLoads) {
  QL_SKIP_WITHOUT_MESHES();
  const std::vector<std::string> meshes = qltest::realMeshes();
  ASSERT_FALSE(meshes.empty());
  for (const std::string& path : meshes) {
    SCOPED_TRACE(path);
    Mesh mesh;
    ASSERT_NO_THROW(mesh = ql::loadQuadMesh(path));
    EXPECT_GT(mesh.n_faces(), 0u);
    EXPECT_NO_THROW(ql::validateQuadMesh(mesh, path));
  }
}

TEST(MeshIo, RealOpenMeshesLoad) {
  QL_SKIP_WITHOUT_MESHES();
  const fs::path open = fs::path(qltest::meshDir()) / "open";
  if (!fs::is_directory(open)) GTEST_SKIP() << "no folder " << open << ": skipping";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(open)) {
    if (entry.path().extension() != ".obj") continue;
    ++count;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(ql::loadQuadMesh(path));
    ql::LoadOptions closedOnly;
    closedOnly.allowBoundary = false;
    expectRejected(path, {"the mesh is open (boundary at vertex "}, closedOnly);
  }
  EXPECT_EQ(count, 2);
}

TEST(MeshIo, ShuffledRealMeshStillLoads) {
  // add_face in any face order must succeed once the soup is validated.
  QL_SKIP_WITHOUT_MESHES();
  const std::string source = qltest::meshDir() + "/bunny_qf_1k.obj";
  if (!fs::exists(source)) GTEST_SKIP() << source << " is absent";
  const Mesh mesh = ql::loadQuadMesh(source);
  std::vector<int> order(mesh.n_faces());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  std::ostringstream out;
  for (auto v : mesh.vertices())
    out << "v " << mesh.point(v)[0] << " " << mesh.point(v)[1] << " " << mesh.point(v)[2] << "\n";
  for (int f : order) {
    out << "f";
    for (int v : faceVertices(mesh, f))
      out << " " << v + 1;
    out << "\n";
  }
  TempDir dir;
  const Mesh shuffled = ql::loadQuadMesh(dir.write("shuffled.obj", out.str()));
  ASSERT_EQ(shuffled.n_faces(), mesh.n_faces());
  for (size_t i = 0; i < order.size(); ++i)
    ASSERT_EQ(faceVertices(shuffled, static_cast<int>(i)), faceVertices(mesh, order[i]));
}

// ---- the command line ---------------------------------------------------------------------------------------------

struct RunResult {
  int exitCode = -1;
  std::string err;
};

// Runs the built quadlayout with the arguments, stdout discarded, stderr captured.
RunResult runQuadlayout(const TempDir& dir, const std::string& args) {
  const std::string errFile = dir.file("stderr.txt");
  const std::string command = "'" + std::string(QL_BINARY) + "' " + args + " > /dev/null 2> '" + errFile + "'";
  RunResult result;
  const int status = std::system(command.c_str());
  if (status != -1 && WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  std::ifstream in(errFile);
  result.err.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return result;
}

TEST(MeshIoCli, SolveOnBadFilesExitsWithCodeTwoAndOneLine) {
  if (!fs::exists(QL_BINARY)) GTEST_SKIP() << "the quadlayout executable " << QL_BINARY << " is not built";
  TempDir dir;
  auto faces = kCubeFaces;
  faces[1] = {4, 5, 6};
  const std::string triangle = dir.write("triangle.obj", objOf(cubePoints(), faces));
  const std::string empty = dir.write("empty.obj", "");
  struct Case {
    std::string path, expected;
  };
  for (const Case& c : {Case{triangle, "face 1"}, Case{empty, "empty"}, Case{dir.file("missing.obj"), "not found"}}) {
    SCOPED_TRACE(c.path);
    const RunResult r = runQuadlayout(dir, "solve '" + c.path + "'");
    EXPECT_EQ(r.exitCode, 2);
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "stderr is not exactly one line: " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
}

} // namespace
