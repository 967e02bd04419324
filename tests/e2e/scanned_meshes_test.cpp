// Scanned meshes as published (issue 30): a mesh wound inward and a mesh with a small hole
// are repaired on the way in, with a warning and object.repairs, and every contact index
// in and out is the file's own vertex number (its `v` lines, from 0), which the old reader
// (assimp, numbering vertices by first use) did not keep; a scan decimated to `points`
// says which of the file's vertices it kept.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "reachgrasp/mesh.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

// A 30 mm ball whose vertices the file lists in a shuffled order; `edit` spoils it as a scan.
struct ScannedBall {
  Eigen::Matrix3Xd file_vertices;  // in the file's order
  std::vector<std::uint32_t> equator;  // file numbers of three vertices 120 degrees apart

  ScannedBall(const fs::path& file, void (*edit)(TriangleMesh&)) {
    TriangleMesh mesh = sphere_mesh(30.0, 48, 24);
    edit(mesh);
    std::vector<std::uint32_t> order(static_cast<std::size_t>(mesh.vertices.cols()));
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    std::vector<std::uint32_t> number(order.size());  // the generator's vertex -> the file's number
    file_vertices.resize(3, mesh.vertices.cols());
    std::ofstream out(file);
    out.precision(17);
    for (std::size_t k = 0; k < order.size(); ++k) {
      number[order[k]] = static_cast<std::uint32_t>(k);
      file_vertices.col(static_cast<Eigen::Index>(k)) = mesh.vertices.col(order[k]);
      const Vector3d p = mesh.vertices.col(order[k]);
      out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    for (const auto& f : mesh.faces)
      out << "f " << number[f[0]] + 1 << " " << number[f[1]] + 1 << " " << number[f[2]] + 1 << "\n";
    for (const double azimuth : {0.0, 120.0, 240.0}) {
      const Vector3d direction(std::cos(azimuth * M_PI / 180), std::sin(azimuth * M_PI / 180), 0.0);
      Eigen::Index best = 0;
      (file_vertices.transpose() * direction).maxCoeff(&best);
      equator.push_back(static_cast<std::uint32_t>(best));
    }
  }
  std::string start() const {
    return std::to_string(equator[0]) + "," + std::to_string(equator[1]) + "," + std::to_string(equator[2]);
  }
};

void wind_inward(TriangleMesh& mesh) {
  for (auto& f : mesh.faces) std::swap(f[1], f[2]);
}
// One triangle off the top cap: a hole of 3 edges, under 4 mm each.
void make_hole(TriangleMesh& mesh) { mesh.faces.erase(mesh.faces.begin()); }

TEST(ScannedMeshes, AreRepairedAndTheirContactIndicesAreTheFilesVertexNumbers) {
  const fs::path dir = scratch_directory("scanned_meshes");
  const std::vector<std::pair<std::string, void (*)(TriangleMesh&)>> cases = {{"inward", wind_inward},
                                                                              {"holed", make_hole}};
  for (const auto& [name, edit] : cases) {
    SCOPED_TRACE(name);
    const ScannedBall ball(dir / (name + ".obj"), edit);
    const fs::path experiment = dir / (name + ".ini");
    std::ofstream(experiment) << "[object]\nshape = mesh\nfile = " << name << ".obj\n"
                              << "[contact]\nfriction = 0.5\n[hand]\nplugin = free_fingertips\nfingers = 3\n"
                              << "[fc_test]\nplugin = simplex\n[search]\nstart = " << ball.start() << "\n";
    const fs::path out = dir / ("out_" + name);
    const CommandResult r = run_command({"run", experiment.string(), "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: " + (dir / (name + ".obj")).string()), std::string::npos) << r.err;
    const auto result = nlohmann::json::parse(read_file(out / "result.json"));
    const std::string repair = name == "inward" ? "wound inward" : "closed 1 hole (3 edges)";
    ASSERT_EQ(result["object"]["repairs"].size(), 1u);
    EXPECT_NE(result["object"]["repairs"][0].get<std::string>().find(repair), std::string::npos) << result["object"];

    // The start, given in file numbers, is the grasp (free fingertips without a bound reach
    // any), reported in file numbers; and every point of the object is the file's vertex of
    // its number, moved to the centre of mass (the hole's fan adds one vertex after them).
    EXPECT_EQ(result["grasp"]["contacts"].get<std::vector<std::uint32_t>>(), ball.equator);
    const auto& points = result["object"]["points"];
    const Eigen::Index n = ball.file_vertices.cols();
    ASSERT_EQ(points.size(), static_cast<std::size_t>(n + (name == "holed" ? 1 : 0)));
    const auto point = [&](Eigen::Index k) {
      const auto p = points[static_cast<std::size_t>(k)].get<std::vector<double>>();
      return Vector3d(p[0], p[1], p[2]);
    };
    const Vector3d shift = point(0) - ball.file_vertices.col(0);
    for (Eigen::Index k = 0; k < n; ++k)
      ASSERT_LT((point(k) - ball.file_vertices.col(k) - shift).norm(), 1e-9) << "vertex " << k;
    for (const std::uint32_t k : ball.equator)
      EXPECT_NEAR(point(k).norm(), 30.0, 1e-3) << "contact " << k << " on the ball";

    // check takes and gives file numbers too.
    const CommandResult checked = run_command({"check", experiment.string(), "--contacts", ball.start()});
    ASSERT_EQ(checked.exit_code, 0) << checked.err;
    const auto check = nlohmann::json::parse(checked.out);
    EXPECT_EQ(check["contacts"].get<std::vector<std::uint32_t>>(), ball.equator);
    EXPECT_TRUE(check["force_closure"].get<bool>());

    // Without repair the scan is refused as before, saying what would take it.
    const CommandResult refused = run_command({"run", experiment.string(), "--out", (dir / "refused").string(), "--set",
                                               "object.repair=false"});
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_NE(refused.err.find(name == "inward" ? "wound inward" : "open: edge"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("[object] repair = true"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(dir / "refused"));
  }
  fs::remove_all(dir);
}

// A scan with more vertices than `points` is decimated to at most that many (and not far
// fewer), each a vertex of the file's, unmoved: result.json's object.file_vertices gives
// each point's number in the file, after the re-winding of an inward scan too.
TEST(ScannedMeshes, LargerThanPointsAreDecimatedToVerticesOfTheFilesOwn) {
  const fs::path dir = scratch_directory("decimated_mesh");
  const ScannedBall ball(dir / "ball.obj", wind_inward);
  const fs::path experiment = dir / "ball.ini";
  std::ofstream(experiment) << "[object]\nshape = mesh\nfile = ball.obj\npoints = 400\n"
                            << "[hand]\nplugin = free_fingertips\nfingers = 3\n";
  const CommandResult r = run_command({"run", experiment.string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(read_file(dir / "out" / "result.json"));
  const auto& points = result["object"]["points"];
  const auto numbers = result["object"]["file_vertices"].get<std::vector<std::uint32_t>>();
  EXPECT_LE(points.size(), 400u);
  EXPECT_GE(points.size(), 380u);
  ASSERT_EQ(numbers.size(), points.size());
  EXPECT_NE(result["object"]["description"].get<std::string>().find("decimated"), std::string::npos);
  const auto point = [&](std::size_t k) {
    const auto p = points[k].get<std::vector<double>>();
    return Vector3d(p[0], p[1], p[2]);
  };
  const Vector3d shift = point(0) - ball.file_vertices.col(numbers[0]);
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    ASSERT_LT(numbers[k], ball.file_vertices.cols());
    EXPECT_LT((point(k) - ball.file_vertices.col(numbers[k]) - shift).norm(), 1e-9) << "point " << k;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reachgrasp::testing
