#pragma once
// The object as a solid for the hand's collision checks (DESIGN §1.5, checks 3 and 5):
// signed distances from it to points, segments, boxes and convex bodies. A planar object's
// solid is its Prism (prism.hpp); a 3-D object's a BallSolid or a BoxSolid (below, exact
// and closed form), an FclSolid (reachgrasp_spatial's fcl_convex.hpp: a mesh's convex
// hull, with FCL's distances) or a MeshSolid (mesh_solid.hpp: the mesh itself).

#include <limits>

#include <Eigen/Core>

namespace reachgrasp {

class ConvexBody;  // convex_body.hpp
struct BodyPose;   // hand.hpp

// Queries are const, thread-safe and take finite coordinates in the object frame.
class Solid {
 public:
  // The result of a query, in the object frame.
  struct Distance {
    // Signed, object units. > 0: the query is separated from the solid and this is the
    // exact Euclidean distance between them. <= 0: the query meets the solid; see each
    // solid's queries for the magnitude (a depth: 0 at contact, continuous in the query).
    double distance;
    // The point of the query that attains `distance`.
    Eigen::Vector3d witness;
    // Unit: translating the query along it increases `distance` fastest. For a point, the
    // gradient of sd (on the measure-zero sets where sd has none — the medial axis, the
    // solid's edges — one valid subgradient). Separated queries: (witness − nearest solid
    // point) / distance. Meeting segments and boxes: where the deepest point sits on a
    // kink of sd, by Danskin's theorem the gradient of `distance` in the translation is the
    // combination of the one-sided gradients orthogonal to the kink, of norm `slope` <= 1,
    // and direction is its unit vector. Never NaN.
    Eigen::Vector3d direction;
    // |gradient of distance| in the translation of the query, in [0, 1]: translating it by
    // v changes distance by slope · direction·v to first order. 1 except at such a kink.
    // For a segment, moving only the end a (b) by v changes distance by (1 − t) (t) times
    // that, t the witness's parameter.
    double slope = 1.0;
  };

  virtual ~Solid();

  // sd(x): the signed distance of a point.
  virtual Distance point(const Eigen::Vector3d& x) const = 0;
  // The segment [a, b] (a == b allowed). With a cutoff, a segment separated from the solid
  // by cutoff or more may give +inf (witness and direction then say nothing).
  virtual Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           double cutoff = std::numeric_limits<double>::infinity()) const = 0;
  // The solid box centre + rotation·y, |y_k| <= half_extents(k) (rotation orthonormal).
  // The cutoff of box and convex as segment's.
  virtual Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
                       const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const = 0;
  // A convex body at `pose`.
  virtual Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const = 0;

  // A lower bound of sd(x), cheaper than point(x) where the solid has one: what pruning
  // needs. The exact value by default.
  virtual double point_bound(const Eigen::Vector3d& x) const { return point(x).distance; }
  // The solid a local solver should query: this one, or a faster stand-in whose distances
  // are close to this one's near its surface and continuous in the query (MeshSolid: its
  // distance grid). Its verdicts are only a guide: a configuration it finds clear is
  // confirmed with this solid's own queries (Reachability).
  virtual const Solid& guide() const { return *this; }

  // An axis-aligned box that holds the solid.
  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }

 protected:
  Solid() = default;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero(), upper_ = Eigen::Vector3d::Zero();
};

// The ball of `radius` about the origin. Every query is the query's signed distance to the
// centre less the radius, exact (meeting: minus the penetration depth): a segment's by
// point_segment, a box's by segment_box, a convex body's by its own segment query.
class BallSolid final : public Solid {
 public:
  explicit BallSolid(double radius);  // finite, > 0 (std::invalid_argument else)
  Distance point(const Eigen::Vector3d& x) const override;
  Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const override;

 private:
  double radius_;
};

// The box of edge lengths `size` about the origin, axis-aligned: segment_box and box_box's
// distances (separated: exact; meeting: as they say), a convex body's by its own box query.
class BoxSolid final : public Solid {
 public:
  explicit BoxSolid(const Eigen::Vector3d& size);  // finite, > 0 (std::invalid_argument else)
  Distance point(const Eigen::Vector3d& x) const override;
  Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const override;

 private:
  Eigen::Vector3d half_;
};

}  // namespace reachgrasp
