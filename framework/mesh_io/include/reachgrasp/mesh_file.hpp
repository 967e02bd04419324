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

// A closed mesh read from a file, what was repaired to make it one, and what it kept of
// the file's vertices.
struct ClosedMeshFile {
  TriangleMesh mesh;
  std::vector<std::string> repairs;  // repair_mesh's sentences; empty when used as read
  // Decimated: vertex k is the file's vertex file_vertices[k] (numbers past the file's are
  // those repair_mesh added). Empty: vertex k is the file's vertex k.
  std::vector<std::uint32_t> file_vertices;
};

// read_mesh_file, then repair_mesh with `repair` where given, then mesh_problem: a mesh that
// still bounds no solid (open, not manifold, inconsistently or inward wound, degenerate
// faces ...) is refused with its words. Then, with more than `max_vertices` vertices (0:
// no limit), decimate_mesh to that many.
ClosedMeshFile read_closed_mesh_file(const std::filesystem::path& file, double scale = 1.0,
                                     const std::optional<MeshRepair>& repair = std::nullopt,
                                     std::size_t max_vertices = 0);

// A closed mesh decimated to at most `vertices` (>= 4) vertices by CGAL's edge-collapse
// simplification (Surface_mesh_simplification): shortest edge first, each edge collapsed
// onto one of its ends, so that every vertex kept is one of the input's, unmoved; a
// collapse that would turn a face's normal by more than 90° is not made
// (Bounded_normal_change_filter), and it stops short of `vertices` if none is left.
// kept[k] is the input vertex that vertex k is (the lowest where positions repeat). A
// mesh with at most `vertices` vertices is returned as it is, with kept empty.
struct DecimatedMesh {
  TriangleMesh mesh;
  std::vector<std::uint32_t> kept;
};
DecimatedMesh decimate_mesh(const TriangleMesh& mesh, std::size_t vertices);

// read_closed_mesh_file's address, exported under the C name
// reachgrasp_read_closed_mesh_file: for a program that loads this library only when it
// meets a mesh (the experiment reader).
using ClosedMeshReader = ClosedMeshFile (*)(const std::filesystem::path& file, double scale,
                                            const std::optional<MeshRepair>& repair, std::size_t max_vertices);

}  // namespace reachgrasp
