#include "reachgrasp/convex_body.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace reachgrasp {

ConvexBody::ConvexBody(std::vector<Eigen::Vector3d> vertices, std::vector<EdgeIndices> edges)
    : vertices_(std::move(vertices)), edges_(std::move(edges)) {
  if (vertices_.size() < 4)
    throw std::invalid_argument("a convex body needs at least 4 vertices, got " + std::to_string(vertices_.size()));
  if (edges_.size() < 6)
    throw std::invalid_argument("a convex body needs at least 6 edges, got " + std::to_string(edges_.size()));
  Eigen::Vector3d lower = vertices_.front(), upper = vertices_.front();
  for (const Eigen::Vector3d& v : vertices_) {
    if (!v.allFinite()) throw std::invalid_argument("a convex body has a non-finite vertex");
    lower = lower.cwiseMin(v), upper = upper.cwiseMax(v);
    radius_ = std::max(radius_, v.norm());
  }
  for (const EdgeIndices& edge : edges_)
    if (edge[0] >= vertices_.size() || edge[1] >= vertices_.size() || edge[0] == edge[1])
      throw std::invalid_argument("a convex body has an edge (" + std::to_string(edge[0]) + ", " +
                                  std::to_string(edge[1]) + ") that does not join two of its " +
                                  std::to_string(vertices_.size()) + " vertices");
  box_centre_ = 0.5 * (lower + upper);
  box_half_extents_ = 0.5 * (upper - lower);
}

ConvexBody::~ConvexBody() = default;

}  // namespace reachgrasp
