#pragma once
// Triangle meshes from files: OBJ, STL, PLY and the other formats assimp reads. Its own
// library, reachgrasp_mesh_io (target reachgrasp::reachgrasp_mesh_io), so that assimp —
// about 7 ms of every process start — is loaded only by what reads meshes (the urdf
// hand plugin, the tests).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reachgrasp/mesh.hpp"

namespace reachgrasp {

// Files larger than this are refused before they are read.
constexpr std::uintmax_t kMaxMeshFileBytes = 256u << 20;

// The file's mesh, coordinates times `scale` (finite, > 0). An OBJ (by its extension,
// any case) is read by reachgrasp itself (obj_file.hpp): vertex k is the file's k-th `v`
// line, and no other file is opened. Any other format is read by assimp: every mesh of the
// scene as one, polygons triangulated, identical vertices joined (numbered in the order
// the faces first use them: for STL, which has no vertex list, the only numbering there
// is), points and lines left out. Throws std::runtime_error whose words start with the
// file's name: not a regular file, larger than kMaxMeshFileBytes, what the reader says of
// it (with its line for an OBJ), no vertex, a vertex not finite (its number, from 1);
// std::invalid_argument for the scale. Nothing more is checked.
TriangleMesh read_mesh_file(const std::filesystem::path& file, double scale = 1.0);

// A closed mesh read from a file, and what was repaired to make it one.
struct ClosedMeshFile {
  TriangleMesh mesh;
  std::vector<std::string> repairs;  // repair_mesh's sentences; empty when used as read
};

// read_mesh_file, then repair_mesh with `repair` where given, then mesh_problem: a mesh that
// still bounds no solid (open, not manifold, inconsistently or inward wound, degenerate
// faces ...) is refused with its words.
ClosedMeshFile read_closed_mesh_file(const std::filesystem::path& file, double scale = 1.0,
                                     const std::optional<MeshRepair>& repair = std::nullopt);

// read_closed_mesh_file's address, exported under the C name
// reachgrasp_read_closed_mesh_file: for a program that loads this library only when it
// meets a mesh (the experiment reader).
using ClosedMeshReader = ClosedMeshFile (*)(const std::filesystem::path& file, double scale,
                                            const std::optional<MeshRepair>& repair);

}  // namespace reachgrasp
