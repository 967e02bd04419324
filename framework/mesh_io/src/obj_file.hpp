#pragma once
// Wavefront OBJ, read here rather than by assimp so that a vertex keeps the file's number:
// vertex k of the mesh is the file's k-th `v` line (OBJ counts from 1, the mesh from 0).
// assimp splits vertices per texture coordinate and joins them again in the order the
// faces use them, which no viewer or user can relate to the file.

#include <filesystem>

#include "reachgrasp/mesh.hpp"

namespace reachgrasp::detail {

// `v x y z` lines (further numbers, w or a colour, are ignored) and `f` lines of 3 or
// more corners `i`, `i/t`, `i//n` or `i/t/n` (negative i counts back from the last `v`
// so far), a polygon split into a fan from its first corner; every other statement
// (vt, vn, l, p, o, g, s, usemtl, mtllib ...) is ignored, and no other file is opened.
// Coordinates times `scale`. Throws std::runtime_error "FILE:LINE: what" for a number
// that does not parse or is not finite, a corner out of range, a face of fewer than 3
// corners; "FILE: no vertices" for none.
TriangleMesh read_obj_file(const std::filesystem::path& file, double scale);

}  // namespace reachgrasp::detail
