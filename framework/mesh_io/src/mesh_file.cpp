#include "reachgrasp/mesh_file.hpp"

#include <algorithm>
#include <cctype>

#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "obj_file.hpp"

namespace reachgrasp {

namespace fs = std::filesystem;

TriangleMesh read_mesh_file(const fs::path& file, double scale) {
  if (!(std::isfinite(scale) && scale > 0.0))
    throw std::invalid_argument("read_mesh_file: the scale must be finite and > 0, got " + std::to_string(scale));
  const std::string name = file.string();
  std::error_code error;
  if (!fs::is_regular_file(file, error)) throw std::runtime_error(name + ": no such file, or not a regular file");
  if (const std::uintmax_t size = fs::file_size(file, error); error || size > kMaxMeshFileBytes)
    throw std::runtime_error(name + ": more than the " + std::to_string(kMaxMeshFileBytes) + " bytes allowed");
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".obj") return detail::read_obj_file(file, scale);
  Assimp::Importer importer;
  // Positions alone: without its other components (an STL's face normals, say) a corner
  // shared by several faces is one vertex once joined.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  const aiScene* scene = importer.ReadFile(name, aiProcess_RemoveComponent | aiProcess_Triangulate |
                                                     aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) throw std::runtime_error(name + ": " + importer.GetErrorString());
  std::vector<Eigen::Vector3d> points;
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& part = *scene->mMeshes[m];
    const auto first = static_cast<std::uint32_t>(points.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      const Eigen::Vector3d point(p.x, p.y, p.z);
      if (!point.allFinite())
        throw std::runtime_error(name + ": vertex " + std::to_string(points.size() + 1) + " is not finite");
      points.push_back(scale * point);
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // a point or a line
      mesh.faces.push_back({first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  if (points.empty()) throw std::runtime_error(name + ": no vertices");
  mesh.vertices.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) mesh.vertices.col(static_cast<Eigen::Index>(k)) = points[k];
  return mesh;
}

ClosedMeshFile read_closed_mesh_file(const fs::path& file, double scale, const std::optional<MeshRepair>& repair,
                                     std::size_t max_vertices) {
  ClosedMeshFile read{read_mesh_file(file, scale), {}, {}};
  if (repair) read.repairs = repair_mesh(read.mesh, *repair);
  if (const std::optional<std::string> problem = mesh_problem(read.mesh))
    throw std::runtime_error(file.string() + ": the mesh bounds no solid: " + *problem);
  if (max_vertices > 0 && static_cast<std::size_t>(read.mesh.vertices.cols()) > max_vertices) {
    DecimatedMesh decimated = decimate_mesh(read.mesh, max_vertices);
    if (const std::optional<std::string> problem = mesh_problem(decimated.mesh))
      throw std::runtime_error(file.string() + ": decimated to " + std::to_string(max_vertices) +
                               " vertices, the mesh bounds no solid: " + *problem);
    read.mesh = std::move(decimated.mesh);
    read.file_vertices = std::move(decimated.kept);
  }
  return read;
}

}  // namespace reachgrasp

extern "C" __attribute__((visibility("default")))
const reachgrasp::ClosedMeshReader reachgrasp_read_closed_mesh_file = &reachgrasp::read_closed_mesh_file;
