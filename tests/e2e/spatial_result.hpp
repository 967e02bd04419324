#pragma once
// Reading a 3-D result.json with this test's own geometry: its vectors, the object (the
// primitive of its keys or the reported mesh), and the primitive wrenches of a grasp built
// from the reported points, normals and cone frames.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "sah_reference.hpp"

namespace reachgrasp::testing {

// Entry k of a list of vectors; z = 0 for a planar object's two coordinates.
inline Eigen::Vector3d vector_at(const nlohmann::json& list, std::size_t k) {
  return Eigen::Vector3d(list[k][0].get<double>(), list[k][1].get<double>(),
                         list[k].size() > 2 ? list[k][2].get<double>() : 0.0);
}

// The sphere, box or cylinder of a 3-D experiment's own [object] keys as the test's solid
// (sah_reference.hpp); false for any other shape.
inline bool primitive_of_keys(const nlohmann::json& r, sah::Solid& solid) {
  const nlohmann::json& keys = r["config"]["object"];
  const auto key = [&](const char* name) { return keys[name].get<double>(); };
  const std::string shape = keys["shape"];
  if (shape == "sphere") solid.ball_radius = key("radius");
  else if (shape == "box") solid.box_half = 0.5 * Eigen::Vector3d(key("width"), key("height"), key("depth"));
  else if (shape == "cylinder") solid.cylinder_radius = key("radius"), solid.cylinder_half_length = 0.5 * key("length");
  else return false;
  return true;
}

// Whether the ray x + t·direction (t > 0) crosses the triangle (Möller–Trumbore).
inline bool ray_crosses(const Eigen::Vector3d& x, const Eigen::Vector3d& direction, const std::array<Eigen::Vector3d, 3>& t) {
  const Eigen::Vector3d e1 = t[1] - t[0], e2 = t[2] - t[0], p = direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-15) return false;
  const Eigen::Vector3d s = x - t[0];
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = direction.dot(q) / det;
  return v >= 0.0 && u + v <= 1.0 && e2.dot(q) / det > 0.0;
}

// The distance from x to the triangle t (Ericson, Real-Time Collision Detection, 5.1.5:
// the closest point by the Voronoi region of x).
inline double triangle_distance(const Eigen::Vector3d& x, const std::array<Eigen::Vector3d, 3>& t) {
  const Eigen::Vector3d ab = t[1] - t[0], ac = t[2] - t[0], ap = x - t[0];
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = x - t[1];
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (x - (t[0] + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = x - t[2];
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (x - (t[0] + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (x - (t[1] + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t[2] - t[1]))).norm();
  const double denominator = 1.0 / (va + vb + vc);
  return (x - (t[0] + ab * vb * denominator + ac * vc * denominator)).norm();
}

// An object for a test: its signed distance (negative inside), and whether a point is
// inside it, deeper than 1e-6.
struct ObjectModel {
  std::function<double(const Eigen::Vector3d&)> signed_distance;
  std::function<bool(const Eigen::Vector3d&)> inside;
};

constexpr int kCells = 64;  // of the mesh's grid, each way

// The reported mesh: the distance to its nearest triangle, inside by the parity of the
// crossings of a ray (its triangles bucketed on a grid across the ray, for the hundreds of
// thousands of link samples).
inline ObjectModel mesh_model(const nlohmann::json& r) {
  struct Mesh {
    std::vector<std::array<Eigen::Vector3d, 3>> triangles;
    Eigen::Vector3d direction = Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized();  // off every axis and diagonal
    Eigen::Vector3d u, v;                                                        // across the ray
    double low_u = INFINITY, low_v = INFINITY, cell = 0.0;
    std::vector<std::vector<std::size_t>> buckets = std::vector<std::vector<std::size_t>>(kCells * kCells);
    int index(double value, double low) const { return std::clamp(static_cast<int>((value - low) / cell), 0, kCells - 1); }
  };
  auto mesh = std::make_shared<Mesh>();
  mesh->u = mesh->direction.unitOrthogonal();
  mesh->v = mesh->direction.cross(mesh->u);
  for (const auto& f : r["object"]["faces"])
    mesh->triangles.push_back({vector_at(r["object"]["points"], f[0]), vector_at(r["object"]["points"], f[1]),
                               vector_at(r["object"]["points"], f[2])});
  double high = -INFINITY;
  for (const auto& t : mesh->triangles)
    for (const Eigen::Vector3d& p : t) {
      mesh->low_u = std::min(mesh->low_u, p.dot(mesh->u)), mesh->low_v = std::min(mesh->low_v, p.dot(mesh->v));
      high = std::max({high, p.dot(mesh->u), p.dot(mesh->v)});
    }
  mesh->cell = (high - std::min(mesh->low_u, mesh->low_v)) / kCells + 1e-9;
  for (std::size_t k = 0; k < mesh->triangles.size(); ++k) {
    const auto& t = mesh->triangles[k];
    const auto [u0, u1] = std::minmax({t[0].dot(mesh->u), t[1].dot(mesh->u), t[2].dot(mesh->u)});
    const auto [v0, v1] = std::minmax({t[0].dot(mesh->v), t[1].dot(mesh->v), t[2].dot(mesh->v)});
    for (int a = mesh->index(u0, mesh->low_u); a <= mesh->index(u1, mesh->low_u); ++a)
      for (int b = mesh->index(v0, mesh->low_v); b <= mesh->index(v1, mesh->low_v); ++b)
        mesh->buckets[static_cast<std::size_t>(a * kCells + b)].push_back(k);
  }
  const auto inside = [mesh](const Eigen::Vector3d& x) {
    const double xu = x.dot(mesh->u), xv = x.dot(mesh->v);
    if (xu < mesh->low_u || xv < mesh->low_v) return false;
    int crossings = 0;
    for (const std::size_t k : mesh->buckets[static_cast<std::size_t>(mesh->index(xu, mesh->low_u) * kCells +
                                                                       mesh->index(xv, mesh->low_v))])
      crossings += ray_crosses(x, mesh->direction, mesh->triangles[k]);
    return crossings % 2 == 1;
  };
  return ObjectModel{[mesh, inside](const Eigen::Vector3d& x) {
                       double nearest = INFINITY;
                       for (const auto& t : mesh->triangles) nearest = std::min(nearest, triangle_distance(x, t));
                       return inside(x) ? -nearest : nearest;
                     },
                     inside};
}

// The test's solid for a result (sah_reference.hpp): the reported contour as a prism of the
// reported thickness; a 3-D sphere, box or cylinder of the experiment's own keys; any
// other 3-D object the reported mesh (its vertices the solid's corners).
inline sah::Solid solid_of(const nlohmann::json& r) {
  sah::Solid solid;
  if (r["object"]["dimension"] != 3) {
    for (const auto& p : r["object"]["points"]) solid.contour.emplace_back(p[0].get<double>(), p[1].get<double>());
    solid.half_thickness = 0.5 * r["object"]["thickness"].get<double>();
  } else if (!primitive_of_keys(r, solid)) {
    solid.mesh_distance = mesh_model(r).signed_distance;
    for (std::size_t k = 0; k < r["object"]["points"].size(); ++k) solid.mesh_vertices.push_back(vector_at(r["object"]["points"], k));
  }
  return solid;
}

// The object for a test: solid_of's, with a mesh's own (fast) inside test.
inline ObjectModel object_model(const nlohmann::json& r) {
  sah::Solid primitive;
  if (r["object"]["dimension"] == 3 && !primitive_of_keys(r, primitive)) return mesh_model(r);
  auto solid = std::make_shared<const sah::Solid>(solid_of(r));
  return ObjectModel{[solid](const Eigen::Vector3d& x) { return solid->signed_distance(x); },
                     [solid](const Eigen::Vector3d& x) { return solid->signed_distance(x) < -1e-6; }};
}


// Edge j of contact k along n + μ (cos θ_j t + sin θ_j (n × t)), normalised, θ_j = 2πj/m,
// its torque p × f over ρ (result.json's object.tangents, contact.cone_edges); soft
// fingers (contact.torsion γ > 0) add the normal force with torques p × n ± γ n, over ρ.
inline Eigen::Matrix<double, 6, Eigen::Dynamic> wrenches_of(const nlohmann::json& r, const nlohmann::json& contacts) {
  const double mu = r["contact"]["friction"], rho = r["object"]["torque_scale"];
  const double gamma = r["contact"].value("torsion", 0.0);
  const int m = r["contact"]["cone_edges"], per_contact = m + (gamma > 0 ? 2 : 0);
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, per_contact * static_cast<int>(contacts.size()));
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::size_t k = contacts[i];
    const Eigen::Vector3d p = vector_at(r["object"]["points"], k), n = vector_at(r["object"]["normals"], k),
                          t = vector_at(r["object"]["tangents"], k), b = n.cross(t);
    const int first = per_contact * static_cast<int>(i);
    for (int j = 0; j < m; ++j) {
      const double theta = 2 * M_PI * j / m;
      const Eigen::Vector3d f = (n + mu * (std::cos(theta) * t + std::sin(theta) * b)).normalized();
      w.col(first + j) << f, p.cross(f) / rho;
    }
    if (gamma > 0) {
      w.col(first + m) << n, (p.cross(n) + gamma * n) / rho;
      w.col(first + m + 1) << n, (p.cross(n) - gamma * n) / rho;
    }
  }
  return w;
}

}  // namespace reachgrasp::testing
