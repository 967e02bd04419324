#include "reachgrasp/fcl_convex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/hand.hpp"
#include "fcl_shapes.hpp"

namespace reachgrasp {

using Eigen::Vector3d;

// A convex polytope in the object frame, for the depth of two that meet: its vertices, its
// facets (outward unit normal, and the largest value of normal · x over the polytope), its
// edges (from `from` to from + direction, and the normals of its two facets; a segment's
// one edge has none: every direction orthogonal to it is a normal there) and a ball that
// holds it.
struct FclPolytope {
  struct Facet {
    Vector3d normal;
    double support;
  };
  struct Edge {
    Vector3d from, direction, normal, other_normal;
  };
  std::vector<Vector3d> vertices;
  std::vector<Facet> facets;
  std::vector<Edge> edges;
  bool segment = false;
  Vector3d centre = Vector3d::Zero();
  double radius = 0.0;

  // Sets the ball from the vertices.
  FclPolytope& bound() {
    centre.setZero();
    for (const Vector3d& v : vertices) centre += v;
    centre /= static_cast<double>(vertices.size());
    radius = 0.0;
    for (const Vector3d& v : vertices) radius = std::max(radius, (v - centre).norm());
    return *this;
  }
  double support(const Vector3d& u) const {
    double top = -std::numeric_limits<double>::infinity();
    for (const Vector3d& v : vertices) top = std::max(top, v.dot(u));
    return top;
  }
  // The same polytope moved to `pose` (its frame's origin at pose.a, turned by pose.rotation).
  FclPolytope placed(const BodyPose& pose) const {
    FclPolytope out{{}, {}, {}, segment, pose.a + pose.rotation * centre, radius};
    out.vertices.reserve(vertices.size());
    for (const Vector3d& v : vertices) out.vertices.push_back(pose.a + pose.rotation * v);
    out.facets.reserve(facets.size());
    for (const Facet& f : facets) {
      const Vector3d n = pose.rotation * f.normal;
      out.facets.push_back({n, f.support + n.dot(pose.a)});
    }
    out.edges.reserve(edges.size());
    for (const Edge& e : edges)
      out.edges.push_back({pose.a + pose.rotation * e.from, pose.rotation * e.direction, pose.rotation * e.normal,
                           pose.rotation * e.other_normal});
    return out;
  }
};

namespace {

using Polytope = FclPolytope;

using detail::with_segment;
using detail::fcl_transform;

Polytope segment_polytope(const Vector3d& a, const Vector3d& b) {
  Polytope segment{{a, b}, {}, {{a, b - a, Vector3d::Zero(), Vector3d::Zero()}}, true};
  return segment.bound();
}

Polytope box_polytope(const Vector3d& centre, const Eigen::Matrix3d& rotation, const Vector3d& half_extents) {
  Polytope box;
  for (int k = 0; k < 8; ++k)
    box.vertices.push_back(centre + rotation * half_extents.cwiseProduct(Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
  for (int axis = 0; axis < 3; ++axis) {
    const Vector3d r = rotation.col(axis);
    for (const double sign : {1.0, -1.0}) box.facets.push_back({sign * r, sign * r.dot(centre) + half_extents[axis]});
    // The 4 edges along this axis, between the facets of the other two.
    const int next = (axis + 1) % 3, last = (axis + 2) % 3;
    const Vector3d p = rotation.col(next), q = rotation.col(last);
    for (const double i : {1.0, -1.0})
      for (const double j : {1.0, -1.0})
        box.edges.push_back({centre + i * half_extents[next] * p + j * half_extents[last] * q - half_extents[axis] * r,
                             2.0 * half_extents[axis] * r, i * p, j * q});
  }
  return box.bound();
}

// Whether an edge of A and an edge of B make a facet of A ⊕ (−B): the arcs of their
// facets' normals on the unit sphere (B's negated) cross (Gregorius' test); a segment's
// edge is the whole great circle orthogonal to it (at most one of them a segment's).
bool minkowski_face(const Polytope::Edge& a, bool a_segment, const Polytope::Edge& b, bool b_segment) {
  if (a_segment) return b.normal.dot(a.direction) * b.other_normal.dot(a.direction) < 0.0;
  if (b_segment) return a.normal.dot(b.direction) * a.other_normal.dot(b.direction) < 0.0;
  const Vector3d c = -b.normal, d = -b.other_normal;
  const Vector3d bxa = a.other_normal.cross(a.normal), dxc = d.cross(c);
  const double cba = c.dot(bxa), dba = d.dot(bxa), adc = a.normal.dot(dxc), bdc = a.other_normal.dot(dxc);
  return cba * dba < 0.0 && adc * bdc < 0.0 && cba * bdc > 0.0;
}

// The penetration depth of two convex polytopes that meet (the shortest translation of the
// second that separates them) by separating axes: the smallest overlap h_A(u) + h_B(−u)
// over the facet normals u of A ⊕ (−B), which are those of A, those of B negated and the
// cross products of the edge pairs that make a facet of it; no direction overlaps less than
// the nearest facet. Exact, with no iteration to fail; the candidates that cannot attain
// the smallest overlap are skipped (below). `along`: the translation's direction;
// `deepest`: B's vertex deepest in A along it.
struct Depth {
  double depth;
  Vector3d along, deepest;
};
Depth penetration(const Polytope& a, const Polytope& b) {
  double depth = std::numeric_limits<double>::infinity();
  Vector3d along = Vector3d::UnitZ();
  const auto consider = [&](const Vector3d& u, double a_support, double b_support) {  // h_A(u), h_B(−u)
    if (const double overlap = a_support + b_support; overlap < depth) depth = overlap, along = u;
  };
  // The facets of one against the other's vertices, the cheaper first; then the other's,
  // each only if the first's ball comes within the best overlap yet of its plane (at the
  // shortest translation that plane touches the translated polytope).
  const auto a_facets = [&](bool prune) {
    for (const Polytope::Facet& f : a.facets)
      if (!prune || std::abs(f.normal.dot(b.centre) - f.support) <= b.radius + depth)
        consider(f.normal, f.support, b.support(-f.normal));
  };
  const auto b_facets = [&](bool prune) {
    for (const Polytope::Facet& f : b.facets)
      if (!prune || std::abs(f.normal.dot(a.centre) - f.support) <= a.radius + depth)
        consider(-f.normal, a.support(-f.normal), f.support);
  };
  if (a.facets.size() * b.vertices.size() <= b.facets.size() * a.vertices.size()) {
    a_facets(false);
    b_facets(true);
  } else {
    b_facets(false);
    a_facets(true);
  }
  // The edge pairs, each edge only if it comes within the best overlap yet of the other's
  // ball (at the shortest translation the two edges touch).
  const auto near = [&](const Polytope& polytope, const Polytope& other) {
    std::vector<const Polytope::Edge*> out;
    for (const Polytope::Edge& e : polytope.edges)
      if (point_segment(other.centre, e.from, e.from + e.direction).distance <= other.radius + depth) out.push_back(&e);
    return out;
  };
  const std::vector<const Polytope::Edge*> a_edges = near(a, b), b_edges = near(b, a);
  for (const Polytope::Edge* e : a_edges)
    for (const Polytope::Edge* g : b_edges) {
      const Vector3d cross = e->direction.cross(g->direction);
      if (!minkowski_face(*e, a.segment, *g, b.segment) ||
          !(cross.squaredNorm() > 1e-24 * e->direction.squaredNorm() * g->direction.squaredNorm()))
        continue;
      const Vector3d u = cross.normalized();
      consider(u, a.support(u), b.support(-u));
      consider(-u, a.support(-u), b.support(u));
    }
  const Vector3d* deepest = &b.vertices.front();
  for (const Vector3d& v : b.vertices)
    if (v.dot(along) < deepest->dot(along)) deepest = &v;
  return {depth, along, *deepest};
}

// The signed distance and nearest points (object frame) of two convex shapes: FCL's shapes
// for their distance apart, and `depth()`, their penetration as polytopes, asked only when
// they meet.
//
// Apart, FCL's distance (libccd's GJK). Meeting, not FCL's signed distance: its EPA
// (libccd_extension) asserts on degenerate polytopes and Debian's libfcl keeps its asserts,
// so a pair such as the L-block's hull against the Barrett's palm box aborted the process
// (`BoxHulls.MeetTheirDepthWhereFclsEpaAborted`). Nor fcl::collide's depth (libccd's MPR:
// not the smallest, so its slope along its direction is not 1), libccd's own EPA (depths too
// small) or FCL's GST_INDEP (wrong depths for its Convex shapes): the depth is
// `penetration`'s.
struct Nearest {
  double distance;
  Vector3d on_first, on_second;
  // Unit: translating the first shape along it increases the distance. Separated, the
  // nearest points are apart along it; meeting, on_second is the second's vertex deepest in
  // the first and on_first that vertex moved out of it, apart along minus it.
  Vector3d direction;
};
template <class DepthOf>
Nearest nearest(const fcl::CollisionGeometryd& first, const fcl::Transform3d& first_pose,
                const fcl::CollisionGeometryd& second, const fcl::Transform3d& second_pose, const DepthOf& depth) {
  fcl::DistanceRequestd request(true);  // nearest points; a negative distance: they meet
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&first, first_pose, &second, second_pose, request, result);
  if (const Vector3d apart = result.nearest_points[0] - result.nearest_points[1];
      result.min_distance > 0.0 && apart.norm() > 0.0)
    return {result.min_distance, result.nearest_points[0], result.nearest_points[1], apart.normalized()};
  const Depth d = depth();
  return {-d.depth, d.deepest + d.depth * d.along, d.deepest, -d.along};
}

BoxPair pair_of(const Nearest& n) { return {n.distance, n.on_first, n.on_second, n.on_first, n.direction, 1.0}; }

const FclConvexBody& fcl_body_of(const ConvexBody& body) {
  const auto* fcl_body = dynamic_cast<const FclConvexBody*>(&body);
  if (fcl_body == nullptr) throw std::logic_error("FCL's distances need a convex body of FCL's (FclConvexBody)");
  return *fcl_body;
}

// f(the hull at `pose` as a Polytope): its own, at the identity pose (an object's solid).
template <class F>
auto with_polytope(const FclConvexBody& body, const BodyPose& pose, const F& f) {
  if (pose.a.isZero() && pose.rotation.isIdentity(0.0)) return f(body.polytope());
  return f(body.polytope().placed(pose));
}

}  // namespace

FclConvexBody::FclConvexBody(std::vector<Vector3d> vertices, std::vector<EdgeIndices> edges,
                             std::shared_ptr<const fcl::Convex<double>> shape, Eigen::Matrix4Xd planes,
                             std::vector<std::array<int, 2>> edge_facets)
    : ConvexBody(std::move(vertices), std::move(edges)),
      shape_(std::move(shape)),
      planes_(std::move(planes)) {
  if (edge_facets.size() != this->edges().size()) throw std::invalid_argument("one pair of facets per edge");
  for (const auto& pair : edge_facets)
    for (const int f : pair)
      if (f < 0 || f >= planes_.cols()) throw std::invalid_argument("an edge's facet is not a facet");
  auto polytope = std::make_shared<FclPolytope>();
  polytope->vertices = this->vertices();
  for (Eigen::Index f = 0; f < planes_.cols(); ++f) polytope->facets.push_back({planes_.col(f).head<3>(), -planes_(3, f)});
  for (std::size_t e = 0; e < edge_facets.size(); ++e) {
    const Vector3d& from = polytope->vertices[this->edges()[e][0]];
    polytope->edges.push_back({from, polytope->vertices[this->edges()[e][1]] - from,
                               polytope->facets[static_cast<std::size_t>(edge_facets[e][0])].normal,
                               polytope->facets[static_cast<std::size_t>(edge_facets[e][1])].normal});
  }
  polytope->bound();
  polytope_ = std::move(polytope);
}

std::shared_ptr<const FclConvexBody> FclConvexBody::hull_of(const Eigen::Matrix3Xd& points) {
  if (points.cols() < 4) throw std::invalid_argument("fewer than 4 points span no solid");
  const ConvexHull hull{points};
  if (!hull.full_dimensional()) throw std::invalid_argument("the points span no solid: " + hull.message());
  // The hull's vertices, renumbered; each facet's in counter-clockwise order seen from
  // outside (FCL's face encoding), by angle around the facet's centre.
  std::map<std::size_t, int> index;
  auto vertices = std::make_shared<std::vector<Vector3d>>();
  for (const std::size_t v : hull.vertices()) {
    index[v] = static_cast<int>(vertices->size());
    vertices->push_back(points.col(static_cast<Eigen::Index>(v)));
  }
  auto faces = std::make_shared<std::vector<int>>();
  std::vector<std::pair<EdgeIndices, int>> edge_of_facet;  // each edge once for each of its two facets
  Eigen::Matrix4Xd planes(4, static_cast<Eigen::Index>(hull.facets().size()));
  for (const HullFacet& facet : hull.facets()) {
    planes.col(static_cast<Eigen::Index>(&facet - hull.facets().data())) << facet.normal.head<3>(), facet.offset;
    const Vector3d normal = facet.normal.head<3>();
    Vector3d centre = Vector3d::Zero();
    for (const std::size_t v : facet.vertices) centre += points.col(static_cast<Eigen::Index>(v));
    centre /= static_cast<double>(facet.vertices.size());
    const Vector3d u = (points.col(static_cast<Eigen::Index>(facet.vertices.front())) - centre).normalized();
    const Vector3d w = normal.cross(u);
    std::vector<std::pair<double, int>> around;
    for (const std::size_t v : facet.vertices) {
      const Vector3d d = points.col(static_cast<Eigen::Index>(v)) - centre;
      around.emplace_back(std::atan2(d.dot(w), d.dot(u)), index.at(v));
    }
    std::sort(around.begin(), around.end());
    faces->push_back(static_cast<int>(around.size()));
    for (std::size_t k = 0; k < around.size(); ++k) {
      faces->push_back(around[k].second);
      const int next = around[(k + 1) % around.size()].second;
      edge_of_facet.push_back({{static_cast<std::uint32_t>(std::min(around[k].second, next)),
                                static_cast<std::uint32_t>(std::max(around[k].second, next))},
                               static_cast<int>(&facet - hull.facets().data())});
    }
  }
  std::sort(edge_of_facet.begin(), edge_of_facet.end());
  std::vector<EdgeIndices> edges;
  std::vector<std::array<int, 2>> edge_facets;
  for (std::size_t k = 0; k < edge_of_facet.size(); ++k) {
    if (k > 0 && edge_of_facet[k].first == edge_of_facet[k - 1].first) {
      edge_facets.back()[1] = edge_of_facet[k].second;
      continue;
    }
    edges.push_back(edge_of_facet[k].first);
    edge_facets.push_back({edge_of_facet[k].second, edge_of_facet[k].second});
  }
  auto shape = std::make_shared<const fcl::Convex<double>>(vertices, static_cast<int>(hull.facets().size()), faces);
  return std::make_shared<const FclConvexBody>(*vertices, std::move(edges), std::move(shape), std::move(planes),
                                               std::move(edge_facets));
}

SegmentBox FclConvexBody::segment(const BodyPose& pose, const Vector3d& a, const Vector3d& b) const {
  if (a == b) {  // a point: inside, its facet planes
    const Vector3d local = pose.rotation.transpose() * (a - pose.a);
    Eigen::Index facet = 0;
    const double height = (planes_.topRows<3>().transpose() * local + planes_.row(3).transpose()).maxCoeff(&facet);
    if (height <= 0.0) {
      const Vector3d normal = pose.rotation * planes_.col(facet).head<3>();
      return {height, 0.0, a, a - height * normal, normal, 1.0};
    }
  }
  const Nearest n = with_segment(a, b, [&](const auto& segment, const fcl::Transform3d& at) {
    return nearest(segment, at, *shape_, fcl_transform(pose.rotation, pose.a),
                   [&] { return with_polytope(*this, pose, [&](const Polytope& hull) { return penetration(segment_polytope(a, b), hull); }); });
  });
  const Vector3d axis = b - a;
  const double squared = axis.squaredNorm();
  const double t = squared > 0.0 ? std::clamp((n.on_first - a).dot(axis) / squared, 0.0, 1.0) : 0.0;
  return {n.distance, t, n.on_first, n.on_second, n.direction, 1.0};
}

BoxPair FclConvexBody::box(const BodyPose& pose, const Vector3d& centre, const Eigen::Matrix3d& rotation,
                           const Vector3d& half_extents) const {
  return pair_of(nearest(*shape_, fcl_transform(pose.rotation, pose.a), fcl::Boxd(2.0 * half_extents),
                         fcl_transform(rotation, centre),
                         [&] {
                           return with_polytope(*this, pose, [&](const Polytope& hull) {
                             return penetration(hull, box_polytope(centre, rotation, half_extents));
                           });
                         }));
}

BoxPair FclConvexBody::convex(const BodyPose& pose, const ConvexBody& other, const BodyPose& other_pose) const {
  return pair_of(nearest(*shape_, fcl_transform(pose.rotation, pose.a), fcl_body_of(other).shape(),
                         fcl_transform(other_pose.rotation, other_pose.a),
                         [&] {
                           return with_polytope(*this, pose, [&](const Polytope& hull) {
                             return with_polytope(fcl_body_of(other), other_pose,
                                                  [&](const Polytope& other_hull) { return penetration(hull, other_hull); });
                           });
                         }));
}

std::shared_ptr<const FclConvexBody> FclConvexBody::holding_polytope_of(const Eigen::Matrix3Xd& points,
                                                                       std::size_t max_vertices,
                                                                       std::size_t* hull_vertices) {
  if (max_vertices < 8) throw std::invalid_argument("a holding polytope needs at least 8 vertices");
  std::shared_ptr<const FclConvexBody> hull = hull_of(points);
  if (hull_vertices) *hull_vertices = hull->vertices().size();
  if (hull->vertices().size() <= max_vertices) return hull;
  // K planes {x : (x − c) · d_k <= h_k} through the hull's support points in K directions
  // (a Fibonacci lattice), c inside it. Their polytope's vertices are, by polar duality
  // about c, the facets of the hull of the points d_k / h_k: a facet u · z + b = 0 (b < 0)
  // is the vertex c + u / (−b). A simple polytope of K facets has at most 2K − 4 vertices.
  Vector3d c = Vector3d::Zero();
  for (const Vector3d& v : hull->vertices()) c += v;
  c /= static_cast<double>(hull->vertices().size());
  const std::size_t k_planes = max_vertices / 2 + 2;
  Eigen::Matrix3Xd dual(3, static_cast<Eigen::Index>(k_planes));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (std::size_t k = 0; k < k_planes; ++k) {
    const double z = 1.0 - 2.0 * (static_cast<double>(k) + 0.5) / static_cast<double>(k_planes);
    const double r = std::sqrt(1.0 - z * z), phi = golden * static_cast<double>(k);
    const Vector3d d(r * std::cos(phi), r * std::sin(phi), z);
    double h = 0.0;
    for (const Vector3d& v : hull->vertices()) h = std::max(h, (v - c).dot(d));
    dual.col(static_cast<Eigen::Index>(k)) = d / h;
  }
  const ConvexHull polar{dual};
  if (!polar.full_dimensional()) return hull;
  Eigen::Matrix3Xd corners(3, static_cast<Eigen::Index>(polar.facets().size()));
  for (std::size_t f = 0; f < polar.facets().size(); ++f) {
    const HullFacet& facet = polar.facets()[f];
    corners.col(static_cast<Eigen::Index>(f)) = c + facet.normal.head<3>() / -facet.offset;
  }
  return hull_of(corners);
}

FclSolid::FclSolid(const Eigen::Matrix3Xd& points) : hull_(FclConvexBody::hull_of(points)) {
  lower_ = hull_->box_centre() - hull_->box_half_extents();
  upper_ = hull_->box_centre() + hull_->box_half_extents();
}

// The hull's own answers (FclConvexBody's), turned to the query's side: a polytope pair has
// the hull first, so the query moves the other way.
Solid::Distance FclSolid::point(const Vector3d& x) const { return segment(x, x); }

Solid::Distance FclSolid::segment(const Vector3d& a, const Vector3d& b, double) const {
  const SegmentBox r = hull_->segment(BodyPose{}, a, b);
  return {r.distance, r.on_segment, r.direction, r.slope};
}

Solid::Distance FclSolid::box(const Vector3d& centre, const Eigen::Matrix3d& rotation, const Vector3d& half_extents,
                              double) const {
  const BoxPair r = hull_->box(BodyPose{}, centre, rotation, half_extents);
  return {r.distance, r.on_second, -r.direction, r.slope};
}

Solid::Distance FclSolid::convex(const ConvexBody& body, const BodyPose& pose, double) const {
  const BoxPair r = hull_->convex(BodyPose{}, body, pose);
  return {r.distance, r.on_second, -r.direction, r.slope};
}

}  // namespace reachgrasp
