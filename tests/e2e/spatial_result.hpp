#pragma once
// Reading a 3-D result.json with this test's own geometry: its vectors, and the primitive
// wrenches of a grasp built from the reported points, normals and cone frames.
#include <cmath>
#include <cstddef>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace reachgrasp::testing {

inline Eigen::Vector3d vector_at(const nlohmann::json& list, std::size_t k) {
  return Eigen::Vector3d(list[k][0].get<double>(), list[k][1].get<double>(), list[k][2].get<double>());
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
