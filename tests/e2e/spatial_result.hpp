#pragma once
// Reading a 3-D result.json with this test's own geometry: its vectors, and the primitive
// wrenches of a grasp built from the reported points, normals and cone frames.
#include <cmath>
#include <cstddef>
#include <string>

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

// Edge j of contact k along n + μ (cos θ_j t + sin θ_j (n × t)), normalised, θ_j = 2πj/m,
// its torque p × f over ρ (result.json's object.tangents, contact.cone_edges).
inline Eigen::Matrix<double, 6, Eigen::Dynamic> wrenches_of(const nlohmann::json& r, const nlohmann::json& contacts) {
  const double mu = r["contact"]["friction"], rho = r["object"]["torque_scale"];
  const int m = r["contact"]["cone_edges"];
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, m * static_cast<int>(contacts.size()));
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::size_t k = contacts[i];
    const Eigen::Vector3d p = vector_at(r["object"]["points"], k), n = vector_at(r["object"]["normals"], k),
                          t = vector_at(r["object"]["tangents"], k), b = n.cross(t);
    for (int j = 0; j < m; ++j) {
      const double theta = 2 * M_PI * j / m;
      const Eigen::Vector3d f = (n + mu * (std::cos(theta) * t + std::sin(theta) * b)).normalized();
      w.col(m * static_cast<int>(i) + j) << f, p.cross(f) / rho;
    }
  }
  return w;
}

}  // namespace reachgrasp::testing
