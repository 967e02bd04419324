#pragma once
// Triangle meshes from files: OBJ, STL, PLY and the other formats assimp reads. Its own
// library, reachgrasp_mesh_io (target reachgrasp::reachgrasp_mesh_io), so that assimp —
// about 7 ms of every process start — is loaded only by what reads meshes (the urdf
// hand plugin, the tests).

#include <cstdint>
#include <filesystem>

#include "reachgrasp/mesh.hpp"

namespace reachgrasp {

// Files larger than this are refused before they are read.
constexpr std::uintmax_t kMaxMeshFileBytes = 256u << 20;

// Every mesh of the file's scene as one, polygons triangulated, identical vertices joined,
// coordinates times `scale` (finite, > 0); points and lines are left out. Throws
// std::runtime_error whose words start with the file's name: not a regular file, larger
// than kMaxMeshFileBytes, what assimp says of it, no vertex, a vertex not finite (its
// number, from 1); std::invalid_argument for the scale. Nothing more is checked.
TriangleMesh read_mesh_file(const std::filesystem::path& file, double scale = 1.0);

// read_mesh_file, then mesh_problem: a mesh that bounds no solid (open, not manifold,
// inconsistently or inward wound, degenerate faces ...) is refused with its words.
TriangleMesh read_closed_mesh_file(const std::filesystem::path& file, double scale = 1.0);

// read_closed_mesh_file's address, exported under the C name
// reachgrasp_read_closed_mesh_file: for a program that loads this library only when it
// meets a mesh (the experiment reader).
using ClosedMeshReader = TriangleMesh (*)(const std::filesystem::path& file, double scale);

}  // namespace reachgrasp
