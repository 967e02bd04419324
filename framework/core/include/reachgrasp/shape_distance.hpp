#pragma once
// Closest points between small convex shapes: points, segments and oriented boxes, for
// the self-collision of a hand. A sphere is a capsule whose segment has zero length; the
// distance between capsules (a0, a1, r1) and (b0, b1, r2) is
// segment_segment(a0, a1, b0, b1).distance − r1 − r2 (negative when they overlap).
// All positions in one common frame, lengths in its unit.

#include <Eigen/Core>

namespace reachgrasp {

// The closest points of two segments.
struct SegmentPair {
  double distance;            // |on_first − on_second| >= 0
  double s;                   // on_first = a0 + s (a1 − a0), s in [0, 1]
  double t;                   // on_second = b0 + t (b1 − b0), t in [0, 1]
  Eigen::Vector3d on_first;
  Eigen::Vector3d on_second;
};

// Closest points of the segments [a0, a1] and [b0, b1]: the clamped solution of Ericson,
// Real-Time Collision Detection §5.1.9. Zero-length segments (points) are allowed. For
// parallel segments, whose closest pair is not unique, one of the closest pairs. Exact up
// to rounding; for segments at an angle θ that are nearly parallel the distance is within
// L·max(1e-16/θ, θ) of the true one at worst (L the longer length), i.e. <= 1e-8 L.
SegmentPair segment_segment(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                            const Eigen::Vector3d& b0, const Eigen::Vector3d& b1);

// The closest point of a segment to a point.
struct PointSegment {
  double distance;            // |point − on_segment| >= 0
  double t;                   // on_segment = a + t (b − a), t in [0, 1] (0 when a == b)
  Eigen::Vector3d on_segment;
};

// Closest point of the segment [a, b] (possibly of zero length) to `point`; exact.
PointSegment point_segment(const Eigen::Vector3d& point, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// The signed distance between a segment and a solid oriented box.
struct SegmentBox {
  // > 0: the exact Euclidean distance between segment and box. <= 0: the segment meets
  // the box and this is minus the largest depth of a segment point inside the box (depth
  // = distance to the box surface): the minimum along the segment of the box's signed
  // distance, exact (a one-dimensional linear program).
  double distance;
  double t;                   // on_segment = a + t (b − a), t in [0, 1]: the point attaining it
  Eigen::Vector3d on_segment;
  Eigen::Vector3d on_box;     // separated: the nearest box point; meeting: the nearest point of the box surface
  // Unit: translating the segment along it increases `distance` fastest. Separated:
  // (on_segment − on_box) / distance. Meeting: the outward normal of the face nearest to
  // on_segment — or, when the deepest point sits where two faces are equally near, one
  // receding and one approaching along the segment, the unit vector of the combination of
  // their normals orthogonal to the segment (Danskin's theorem), of norm `slope`.
  Eigen::Vector3d direction;
  // |gradient of distance| in the translation of the segment, in [0, 1]: translating it by
  // v changes distance by slope · direction·v to first order (1 but at such a kink).
  double slope = 1.0;
};

// The segment [a, b] (possibly of zero length) against the box centre + rotation·y,
// |y_k| <= half_extents(k). Requires: rotation orthonormal, half_extents >= 0 (a flat or
// degenerate box is allowed), all finite.
SegmentBox segment_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& centre,
                       const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half_extents);

// The signed distance between two solid oriented boxes (centre_k + rotation_k·y,
// |y_j| <= half_extents_k(j)), as segment_box gives it for one edge: the minimum of
// segment_box over the 12 edges of each box against the other. Separated boxes: the exact
// distance (a closest pair of two convex polytopes always has a point on an edge of one of
// them). Meeting boxes: minus the largest depth of a point of an edge of one box inside the
// other (intersecting convex polytopes always have such a point), 0 when they touch.
struct BoxPair {
  double distance;
  Eigen::Vector3d on_first;   // the attaining point of the first box (or of its surface)
  Eigen::Vector3d on_second;  // the same for the second
  // The point of the attaining edge (on_first or on_second): moving the boxes rigidly,
  // with velocities v_first(x) and v_second(x) at a point x, changes `distance` by
  // slope · direction · (v_first(at) − v_second(at)) to first order — both at `at`, which
  // is what matters when they turn and the boxes meet.
  Eigen::Vector3d at;
  // Unit: translating the first box along it (the second fixed) increases `distance`
  // fastest, at rate `slope` (segment_box's direction for the attaining edge).
  Eigen::Vector3d direction;
  double slope = 1.0;
};
BoxPair box_box(const Eigen::Vector3d& first_centre, const Eigen::Matrix3d& first_rotation,
                const Eigen::Vector3d& first_half_extents, const Eigen::Vector3d& second_centre,
                const Eigen::Matrix3d& second_rotation, const Eigen::Vector3d& second_half_extents);

}  // namespace reachgrasp
