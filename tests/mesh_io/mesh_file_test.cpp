// Mesh files (mesh_file.hpp, assimp): a generated box written by this test as OBJ, ASCII
// STL and ASCII PLY reads back as the same closed solid (its vertices joined, its volume
// by the divergence theorem), scaled; bad files are refused with words naming them; a
// large mesh is decimated to vertices of the file's own.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <unistd.h>

#include "reachgrasp/mesh.hpp"
#include "reachgrasp/mesh_file.hpp"
#include "mesh_volume.hpp"

namespace reachgrasp {
namespace {

namespace fs = std::filesystem;

using testing::enclosed_volume;

class MeshFiles : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("reachgrasp_mesh_io_" + std::to_string(::getpid()));
  TriangleMesh box = box_mesh(Eigen::Vector3d(2.0, 1.5, 1.0), 2);
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  fs::path obj(const TriangleMesh& mesh, const std::string& name, const std::string& extra = "") {
    std::ofstream out(dir / name);
    out << extra;
    for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
      out << "v " << mesh.vertices(0, v) << " " << mesh.vertices(1, v) << " " << mesh.vertices(2, v) << "\n";
    for (const auto& f : mesh.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
    return dir / name;
  }
  fs::path stl(const TriangleMesh& mesh) {
    std::ofstream out(dir / "box.stl");
    out << "solid box\n";
    for (const auto& f : mesh.faces) {
      const Eigen::Vector3d a = mesh.vertices.col(f[0]), b = mesh.vertices.col(f[1]), c = mesh.vertices.col(f[2]);
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
      for (const Eigen::Vector3d& p : {a, b, c}) out << "vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
      out << "endloop\nendfacet\n";
    }
    out << "endsolid box\n";
    return dir / "box.stl";
  }
  fs::path ply(const TriangleMesh& mesh) {
    std::ofstream out(dir / "box.ply");
    out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertices.cols()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.faces.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
      out << mesh.vertices(0, v) << " " << mesh.vertices(1, v) << " " << mesh.vertices(2, v) << "\n";
    for (const auto& f : mesh.faces) out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
    return dir / "box.ply";
  }
  void expect_refusal(const fs::path& file, const std::string& words) {
    std::string message;
    try {
      read_mesh_file(file);
    } catch (const std::runtime_error& error) {
      message = error.what();
    }
    EXPECT_NE(message.find(file.string() + words), std::string::npos) << "'" << words << "' in: " << message;
  }
  static std::string refusal(const fs::path& file, double scale = 1.0) {
    try {
      read_closed_mesh_file(file, scale);
    } catch (const std::exception& error) {
      return error.what();
    }
    return "";
  }
};

TEST_F(MeshFiles, ObjStlAndPlyReadBackAsTheSameClosedSolid) {
  for (const fs::path& file : {obj(box, "box.obj"), stl(box), ply(box)}) {
    const TriangleMesh read = read_closed_mesh_file(file, 10.0).mesh;
    EXPECT_EQ(read.vertices.cols(), box.vertices.cols()) << file << ": the STL's corners joined";
    EXPECT_EQ(read.faces.size(), box.faces.size()) << file;
    EXPECT_NEAR(enclosed_volume(read), 1000.0 * 3.0, 1e-3) << file << " (2 x 1.5 x 1, scaled by 10)";
    EXPECT_FALSE(mesh_problem(read).has_value()) << file;
  }
}

TEST_F(MeshFiles, BadFilesAreRefusedNamingThemAndWhatIsWrong) {
  const auto expect = [&](const fs::path& file, const std::string& words) {
    const std::string message = refusal(file);
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find(words), std::string::npos) << "'" << words << "' in: " << message;
  };
  expect(dir / "gone.obj", "no such file");
  expect(dir, "not a regular file");
  std::ofstream(dir / "empty.obj") << "";
  expect(dir / "empty.obj", "");
  EXPECT_FALSE(refusal(dir / "empty.obj").empty());
  std::ofstream(dir / "nan.obj") << "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  expect(dir / "nan.obj", "is not finite");
  TriangleMesh open = box;
  open.faces.pop_back();
  expect(obj(open, "open.obj"), "open");
  TriangleMesh inward = box;
  for (auto& f : inward.faces) std::swap(f[1], f[2]);
  expect(obj(inward, "inward.obj"), "inward");
  EXPECT_THROW(read_mesh_file(obj(box, "box.obj"), 0.0), std::invalid_argument);
  EXPECT_THROW(read_mesh_file(obj(box, "box.obj"), std::nan("")), std::invalid_argument);
}

// An OBJ keeps the file's numbers: vertex k is its k-th `v` line, whatever the order the
// faces use them in, with texture and normal indices on the corners, polygons, negative
// corners, and statements this reader ignores (a material library that does not exist
// among them: it is never opened).
TEST_F(MeshFiles, AnObjKeepsTheFilesVertexNumbers) {
  // The box's vertices in reverse order, so that numbering by first use would differ.
  const auto n = static_cast<std::uint32_t>(box.vertices.cols());
  std::ofstream out(dir / "numbered.obj");
  out << "# scanned\nmtllib missing.mtl\no part\n";
  for (std::uint32_t k = 0; k < n; ++k) {
    const Eigen::Vector3d p = box.vertices.col(n - 1 - k);
    out << "v " << p.x() << " " << p.y() << " " << p.z() << " 0.5 0.5 0.5\nvt 0 0\nvn 0 0 1\n";
  }
  out << "usemtl skin\ns off\n";
  for (std::size_t f = 0; f < box.faces.size(); ++f) {
    const auto& face = box.faces[f];
    const auto number = [&](std::uint32_t k) { return std::to_string(n - k); };  // 1-based, reversed
    if (f % 3 == 0)
      out << "f " << number(face[0]) << "/1/1 " << number(face[1]) << "//2 " << number(face[2]) << "/3\n";
    else if (f % 3 == 1)  // counted back from the last v line (-1)
      out << "f " << -static_cast<int>(face[0]) - 1 << " " << -static_cast<int>(face[1]) - 1 << " "
          << -static_cast<int>(face[2]) - 1 << "\n";
    else
      out << "f " << number(face[0]) << " " << number(face[1]) << " " << number(face[2]) << "\n";
  }
  out.close();
  const TriangleMesh read = read_closed_mesh_file(dir / "numbered.obj").mesh;
  ASSERT_EQ(read.vertices.cols(), box.vertices.cols());
  for (std::uint32_t k = 0; k < n; ++k) EXPECT_EQ(read.vertices.col(k), box.vertices.col(n - 1 - k)) << k;
  ASSERT_EQ(read.faces.size(), box.faces.size());
  for (std::size_t f = 0; f < box.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(read.faces[f][c], n - 1 - box.faces[f][c]) << f;

  // A quad is split into a fan; bad corners name the line.
  std::ofstream(dir / "quad.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  EXPECT_EQ(read_mesh_file(dir / "quad.obj").faces.size(), 2u);
  std::ofstream(dir / "range.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\n\nf 1 2 4\n";
  expect_refusal(dir / "range.obj", ":5: face corner '4': vertex out of range (3 vertices so far)");
  std::ofstream(dir / "short.obj") << "v 0 0 0\nv 1 0 0\nf 1 2\n";
  expect_refusal(dir / "short.obj", ":3: a face needs at least 3 corners, got 2");
  std::ofstream(dir / "word.obj") << "v 0 zero 0\n";
  expect_refusal(dir / "word.obj", ":1: vertex 1: expected three coordinates, got 'zero'");
}

// Repairs on the way in: with a MeshRepair, an inward-wound OBJ and one with a hole read as
// closed solids whose first vertices are the file's; without one, both are refused.
TEST_F(MeshFiles, RepairsMakeAScanAsPublishedClosed) {
  TriangleMesh inward = box;
  for (auto& f : inward.faces) std::swap(f[1], f[2]);
  // One triangle of a finer box: a hole of 3 edges, 0.14 of the diagonal round.
  const TriangleMesh fine = box_mesh(Eigen::Vector3d(2.0, 1.5, 1.0), 16);
  TriangleMesh holed = fine;
  holed.faces.erase(holed.faces.begin());
  for (const auto& [file, mesh] : {std::pair{obj(inward, "inward.obj"), box}, {obj(holed, "holed.obj"), fine}}) {
    EXPECT_FALSE(refusal(file).empty()) << file;
    const ClosedMeshFile read = read_closed_mesh_file(file, 1.0, MeshRepair{});
    EXPECT_EQ(read.repairs.size(), 1u) << file;
    EXPECT_EQ(read.mesh.vertices.leftCols(mesh.vertices.cols()), mesh.vertices) << file;
    EXPECT_NEAR(enclosed_volume(read.mesh), 3.0, 1e-9) << file;
  }
}

// A mesh with more vertices than asked for is decimated on reading (decimate_mesh, CGAL's
// edge collapse): at most as many vertices and not far fewer, still a closed solid, every
// vertex one of the file's, unmoved and kept once, numbered in file_vertices; the surface
// close to the sphere it was sampled from (every face within 2 of its radius 50, its volume
// within 3 %). A mesh with as many or fewer is read as it is.
TEST_F(MeshFiles, ALargeMeshIsDecimatedToVerticesOfTheFilesOwn) {
  const fs::path file = obj(sphere_mesh(50.0, 160, 80), "sphere.obj");
  const TriangleMesh as_read = read_mesh_file(file);
  ASSERT_GT(as_read.vertices.cols(), 12000);
  const ClosedMeshFile read = read_closed_mesh_file(file, 1.0, std::nullopt, 2000);
  const Eigen::Index n = read.mesh.vertices.cols();
  EXPECT_LE(n, 2000);
  EXPECT_GE(n, 1900);
  EXPECT_EQ(mesh_problem(read.mesh), std::nullopt);
  ASSERT_EQ(read.file_vertices.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(std::set<std::uint32_t>(read.file_vertices.begin(), read.file_vertices.end()).size(), read.file_vertices.size());
  for (Eigen::Index k = 0; k < n; ++k)
    ASSERT_EQ(read.mesh.vertices.col(k), as_read.vertices.col(read.file_vertices[static_cast<std::size_t>(k)])) << k;
  for (const auto& face : read.mesh.faces) {
    const Eigen::Vector3d centroid =
        (read.mesh.vertices.col(face[0]) + read.mesh.vertices.col(face[1]) + read.mesh.vertices.col(face[2])) / 3.0;
    EXPECT_GT(centroid.norm(), 48.0);
  }
  const double ball = 4.0 / 3.0 * std::numbers::pi * 50.0 * 50.0 * 50.0;
  EXPECT_NEAR(enclosed_volume(read.mesh), ball, 0.03 * ball);
  EXPECT_TRUE(read_closed_mesh_file(file, 1.0, std::nullopt, static_cast<std::size_t>(as_read.vertices.cols())).file_vertices.empty());
}

}  // namespace
}  // namespace reachgrasp
