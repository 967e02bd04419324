#pragma once
// The volume a closed, outward-wound mesh encloses, by the divergence theorem (signed
// tetrahedra from the origin): the tests' own, sharing no code with mesh.cpp.
#include <Eigen/Geometry>

#include "reachgrasp/mesh.hpp"

namespace reachgrasp::testing {

inline double enclosed_volume(const TriangleMesh& mesh) {
  double six = 0.0;
  for (const auto& f : mesh.faces)
    six += mesh.vertices.col(f[0]).dot(mesh.vertices.col(f[1]).cross(mesh.vertices.col(f[2])));
  return six / 6.0;
}

}  // namespace reachgrasp::testing
