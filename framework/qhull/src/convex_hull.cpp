#include "reachgrasp/convex_hull.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullVertexSet.h>

namespace reachgrasp {

ConvexHull::ConvexHull(const Eigen::Ref<const Eigen::MatrixXd>& points, const char* options)
    : origin_depth_(-std::numeric_limits<double>::infinity()) {
  const int dimension = static_cast<int>(points.rows());
  const int count = static_cast<int>(points.cols());
  if (count < dimension + 1) {
    message_ = std::to_string(count) + " points cannot span a " + std::to_string(dimension) +
               "-dimensional hull";
    return;
  }
  if (!points.allFinite()) {
    message_ = "non-finite coordinates";
    return;
  }
  // qhull reads coordinates point by point; a column-major matrix with contiguous
  // columns is exactly that layout.
  const Eigen::MatrixXd coordinates = points;
  orgQhull::Qhull qhull;
  std::ostringstream qhull_messages;  // keep qhull silent; its text goes into message_
  qhull.setErrorStream(&qhull_messages);
  qhull.setOutputStream(&qhull_messages);
  try {
    qhull.runQhull("", dimension, count, coordinates.data(), options);
  } catch (const orgQhull::QhullError& error) {
    // qhull writes its diagnosis to the error stream; its first line says it all.
    const std::string text = qhull_messages.str();
    message_ = text.empty() ? std::string(error.what()) : text.substr(0, text.find('\n'));
    return;
  }
  full_dimensional_ = true;
  for (const orgQhull::QhullFacet& facet : qhull.facetList()) {
    if (!facet.isGood()) continue;
    HullFacet out;
    const orgQhull::QhullHyperplane plane = facet.hyperplane();
    out.normal = Eigen::Map<const Eigen::VectorXd>(plane.coordinates(), dimension);
    out.offset = plane.offset();
    for (const orgQhull::QhullVertex& vertex : facet.vertices())
      out.vertices.push_back(static_cast<std::size_t>(vertex.point().id()));
    std::sort(out.vertices.begin(), out.vertices.end());
    vertices_.insert(vertices_.end(), out.vertices.begin(), out.vertices.end());
    facets_.push_back(std::move(out));
  }
  std::sort(vertices_.begin(), vertices_.end());
  vertices_.erase(std::unique(vertices_.begin(), vertices_.end()), vertices_.end());
  origin_depth_ = std::numeric_limits<double>::infinity();
  for (const HullFacet& facet : facets_) origin_depth_ = std::min(origin_depth_, -facet.offset);
}

}  // namespace reachgrasp
