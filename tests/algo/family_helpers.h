// Shared helpers of the candidate-family tests (test_extended_candidates.cpp, test_zigzag_candidates.cpp).
#pragma once
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "algo/mesh/default_mesh.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/pipeline/pipeline.h"
#include "test_helpers.h"

namespace qltest {

// The closed generated meshes the family tests run on, with their names.
inline std::vector<std::pair<std::string, ql::Mesh>> closedTestMeshes() {
  std::vector<std::pair<std::string, ql::Mesh>> out;
  out.emplace_back("default", ql::defaultMesh());
  out.emplace_back("cube 4", ql::makeSubdividedCube(4));
  ql::SpiralBlobOptions blob;
  blob.n = 6;
  blob.twist = 3;
  out.emplace_back("spiral blob", ql::makeSpiralBlob(blob));
  out.emplace_back("torus with defects", ql::makeTorusWithDefects());
  return out;
}

// closedTestMeshes(), and the real meshes named when the real meshes' folder is present.
inline std::vector<std::pair<std::string, ql::Mesh>> closedTestMeshesAnd(std::initializer_list<const char*> real) {
  std::vector<std::pair<std::string, ql::Mesh>> out = closedTestMeshes();
  if (!meshDir().empty())
    for (const char* name : real) out.emplace_back(name, ql::loadQuadMesh(meshDir() + "/" + name));
  return out;
}

inline ql::CandidateOptions familyOptions(ql::CandidateFamily family) {
  ql::CandidateOptions o;
  o.family = family;
  return o;
}

// One mesh solved with two candidate families and the same solver options (alpha 1).
struct TwoFamilySolves {
  ql::LayoutPipeline first, second;
  ql::LayoutSolution a, b; // a: first's solution, b: second's
  TwoFamilySolves(const std::shared_ptr<const ql::Mesh>& mesh, ql::CandidateFamily familyA,
                  ql::CandidateFamily familyB, const ql::SolverOptions& so)
      : first(mesh, familyOptions(familyA)), second(mesh, familyOptions(familyB)), a(first.solve(1000, so)),
        b(second.solve(1000, so)) {}
};

} // namespace qltest
