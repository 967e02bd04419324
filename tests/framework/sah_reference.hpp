#pragma once
// An independent model of the Schunk hand for tests, written from sah.md alone: forward
// kinematics of a reported configuration (wrist, 13 joints, 8 tip angles) to the joints,
// sphere centres, contact points and normals, the collision sizes that
// plugins/hands/sah/sah.cpp documents, and brute-force geometry against a planar
// object's prism. It shares no code with the hand plugin or the framework's geometry:
// tests use it to check what the plugin and the framework report.
//
// Brute force: distances to the prism visit every contour edge; a segment or a box is
// sampled with a known spacing, and a sampled clearance is turned into a bound (the
// signed distance is 1-Lipschitz, so the true minimum is at least the sampled one minus
// half the spacing along a segment, or spacing / √2 on a box face grid).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reachgrasp::testing::sah {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kTipRadius = 10.0;       // sah.md
constexpr double kPhalanxRadius = 8.0;    // sah.cpp's collision geometry
constexpr double kThumbBaseRadius = 10.0;
inline const Vector3d kThumbPivot(-3.0, 27.1, 97.0);
inline const Vector3d kPalmMin(-25.0, -50.0, 0.0), kPalmMax(5.0, 50.0, 135.0);  // palm frame

// One finger of a configuration, object frame.
struct Finger {
  Vector3d base, second, third, distal_end, centre, contact, normal;
};

struct Configuration {
  Matrix4d wrist = Matrix4d::Identity();  // object from palm
  std::array<double, 13> joints{};        // sah.md's reference order, rad
  std::array<double, 8> tips{};           // tip1, tip2 per finger, rad
  // The thumb base's sin/cos 35°: sah.md's printed 0.57358, 0.81915 (false), or exact.
  bool rigid_thumb = false;
};

inline Matrix3d rx(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
inline Matrix3d rz(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

// sah.md "Finger base frames" (palm frame): columns x = d, y = z × x, z = a.
inline void base_frame(int finger, double thumb_rot, bool rigid_thumb, Matrix3d& frame, Vector3d& origin) {
  if (finger == 0) {
    const double c = std::cos(thumb_rot), s = std::sin(thumb_rot);
    const double s35 = rigid_thumb ? std::sin(35.0 * M_PI / 180.0) : 0.57358;
    const double c35 = rigid_thumb ? std::cos(35.0 * M_PI / 180.0) : 0.81915;
    frame.col(0) << s35 * s, s35 * c, c35;
    frame.col(1) << -c, s, 0.0;
    frame.col(2) << -c35 * s, -c35 * c, s35;
    origin << -3.0 - 6.0 * c + 86.9 * s, 27.1 + 6.0 * s + 86.9 * c, 97.0;
    return;
  }
  const Vector3d origins[3] = {{-4.3, 40.165, 145.43}, {-4.3, 0.0, 150.15}, {-4.3, -40.165, 145.43}};
  const Vector3d directions[3] = {{0.0, 0.035485, 0.99937}, {0.0, 0.0, 1.0}, {0.0, -0.034301, 0.99941}};
  const Vector3d x = directions[finger - 1].normalized(), z = Vector3d::UnitX();
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  origin = origins[finger - 1];
}

// sah.md "Chain of one finger" and "Contact point on the fingertip", then the wrist.
inline std::array<Finger, 4> fingers(const Configuration& c) {
  const Matrix3d w = c.wrist.topLeftCorner<3, 3>();
  const Vector3d t = c.wrist.topRightCorner<3, 1>();
  const auto to_object = [&](const Matrix3d& frame, const Vector3d& origin, const Vector3d& p) -> Vector3d {
    return w * (origin + frame * p) + t;
  };
  std::array<Finger, 4> out;
  for (int i = 0; i < 4; ++i) {
    Matrix3d frame;
    Vector3d origin;
    base_frame(i, c.joints[0], c.rigid_thumb, frame, origin);
    const int j = i == 0 ? 1 : 1 + 3 * i;  // abduction joint of finger i (thumb: after thumb_rot)
    const double abduction = c.joints[j], f1 = c.joints[j + 1], f2 = c.joints[j + 2];
    const Matrix3d r1 = rz(abduction) * rx(M_PI / 2) * rz(f1);
    const Vector3d p2 = r1 * Vector3d(67.8, 0, 0);
    const Matrix3d r2 = r1 * rz(f2);
    const Vector3d p3 = p2 + r2 * Vector3d(30.0, 0, 0);
    const Matrix3d r3 = r2 * rz(f2);  // flexion 3 = flexion 2
    const Vector3d centre = p3 + r3 * Vector3d(29.5, 0, 0);
    const Vector3d distal_end = p3 + r3 * Vector3d(19.5, 0, 0);
    const Matrix3d tip = r3 * rx(-M_PI / 2) * rz(c.tips[2 * i]) * rx(M_PI / 2) * rz(c.tips[2 * i + 1]);
    const Vector3d m = tip.col(0);
    out[i].base = to_object(frame, origin, Vector3d::Zero());
    out[i].second = to_object(frame, origin, p2);
    out[i].third = to_object(frame, origin, p3);
    out[i].distal_end = to_object(frame, origin, distal_end);
    out[i].centre = to_object(frame, origin, centre);
    out[i].contact = to_object(frame, origin, centre + kTipRadius * m);
    out[i].normal = w * frame * m;
  }
  return out;
}

// The palm box's corners, object frame.
inline std::array<Vector3d, 8> palm_corners(const Configuration& c) {
  std::array<Vector3d, 8> corners;
  for (int bits = 0; bits < 8; ++bits) {
    const Vector3d p((bits & 1 ? kPalmMax : kPalmMin).x(), (bits & 2 ? kPalmMax : kPalmMin).y(),
                     (bits & 4 ? kPalmMax : kPalmMin).z());
    corners[static_cast<std::size_t>(bits)] = c.wrist.topLeftCorner<3, 3>() * p + c.wrist.topRightCorner<3, 1>();
  }
  return corners;
}

// The object as a prism: contour (either orientation) × [−h, h]; or a 3-D object about the
// origin: with a ball_radius the ball of that radius, with a box_half the axis-aligned box
// of those half extents, with a cylinder_radius the cylinder of that radius and
// half-length along z; or, with a mesh_distance, any solid of that signed distance whose
// vertices are mesh_vertices (a mesh, not convex ones included).
struct Solid {
  std::vector<Vector2d> contour;
  double half_thickness = 10.0;
  double ball_radius = 0.0;
  Vector3d box_half = Vector3d::Zero();
  double cylinder_radius = 0.0, cylinder_half_length = 0.0;
  std::function<double(const Vector3d&)> mesh_distance;
  std::vector<Vector3d> mesh_vertices;

  // Points of a 3-D object's solid that a box holding none of them, with no face meeting
  // the solid, cannot meet: the ball's centre, the box's corners, the cylinder's rims, the
  // mesh's vertices.
  std::vector<Vector3d> corners() const {
    std::vector<Vector3d> points = mesh_vertices;
    if (ball_radius > 0.0) points.push_back(Vector3d::Zero());
    if (box_half.minCoeff() > 0.0)
      for (int k = 0; k < 8; ++k) points.push_back(box_half.cwiseProduct(Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
    if (cylinder_radius > 0.0)
      for (int k = 0; k < 64; ++k)
        for (const double z : {-cylinder_half_length, cylinder_half_length})
          points.emplace_back(cylinder_radius * std::cos(k * M_PI / 32), cylinder_radius * std::sin(k * M_PI / 32), z);
    return points;
  }

  bool inside_contour(const Vector2d& p) const {  // crossing number
    bool inside = false;
    for (std::size_t k = 0, l = contour.size() - 1; k < contour.size(); l = k++) {
      const Vector2d &a = contour[k], &b = contour[l];
      if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
        inside = !inside;
    }
    return inside;
  }
  double contour_distance(const Vector2d& p) const {  // to the boundary, every edge
    double best = INFINITY;
    for (std::size_t k = 0, l = contour.size() - 1; k < contour.size(); l = k++) {
      const Vector2d e = contour[k] - contour[l];
      const double s = std::clamp((p - contour[l]).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - contour[l] - s * e).norm());
    }
    return best;
  }
  // Signed distance of a point (negative inside).
  double signed_distance(const Vector3d& x) const {
    if (mesh_distance) return mesh_distance(x);
    if (ball_radius > 0.0) return x.norm() - ball_radius;
    if (box_half.minCoeff() > 0.0) {
      const Vector3d q = x.cwiseAbs() - box_half;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    if (cylinder_radius > 0.0) {
      const Vector2d d(x.head<2>().norm() - cylinder_radius, std::abs(x.z()) - cylinder_half_length);
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    const double planar = contour_distance(x.head<2>()) * (inside_contour(x.head<2>()) ? -1.0 : 1.0);
    const double vertical = std::abs(x.z()) - half_thickness;
    if (planar > 0.0 && vertical > 0.0) return std::hypot(planar, vertical);
    return std::max(planar, vertical);
  }
  // A lower bound on the smallest signed distance along segment a-b (sampled every
  // `spacing` at most).
  double segment_lower_bound(const Vector3d& a, const Vector3d& b, double spacing = 0.25) const {
    const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    double best = INFINITY;
    for (int s = 0; s <= samples; ++s) best = std::min(best, signed_distance(a + (b - a) * (double(s) / samples)));
    return best - 0.5 * (b - a).norm() / samples;
  }
};

// A lower bound on the distance between segments a0-a1 and b0-b1 (the first sampled,
// the second exact per sample).
inline double segment_segment_lower_bound(const Vector3d& a0, const Vector3d& a1, const Vector3d& b0,
                                          const Vector3d& b1, double spacing = 0.25) {
  const int samples = std::max(1, static_cast<int>(std::ceil((a1 - a0).norm() / spacing)));
  double best = INFINITY;
  const Vector3d e = b1 - b0;
  for (int s = 0; s <= samples; ++s) {
    const Vector3d p = a0 + (a1 - a0) * (double(s) / samples);
    const double u = e.squaredNorm() > 0 ? std::clamp((p - b0).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - b0 - u * e).norm());
  }
  return best - 0.5 * (a1 - a0).norm() / samples;
}

// A lower bound on the distance from the palm box to the solid: its faces sampled on a
// grid of `spacing`, and no contour vertex of the prism (corner of a 3-D solid) inside
// the box. Negative when the box meets the solid.
inline double palm_lower_bound(const Configuration& c, const Solid& solid, double spacing = 1.0) {
  const Matrix3d w = c.wrist.topLeftCorner<3, 3>();
  const Vector3d t = c.wrist.topRightCorner<3, 1>();
  const Vector3d size = kPalmMax - kPalmMin;
  for (const Vector3d& corner : solid.corners()) {  // a 3-D solid's corners in the box
    const Vector3d local = w.transpose() * (corner - t);
    if ((local.array() >= kPalmMin.array()).all() && (local.array() <= kPalmMax.array()).all()) return -1.0;
  }
  for (const Vector2d& v : solid.contour)
    for (const double z : {-solid.half_thickness, solid.half_thickness}) {
      const Vector3d local = w.transpose() * (Vector3d(v.x(), v.y(), z) - t);
      if ((local.array() >= kPalmMin.array()).all() && (local.array() <= kPalmMax.array()).all()) return -1.0;
    }
  double best = INFINITY, step = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::ceil(size[u] / spacing)));
    const int nv = std::max(1, static_cast<int>(std::ceil(size[v] / spacing)));
    step = std::max({step, size[u] / nu, size[v] / nv});
    for (const double side : {kPalmMin[axis], kPalmMax[axis]})
      for (int a = 0; a <= nu; ++a)
        for (int b = 0; b <= nv; ++b) {
          Vector3d local;
          local[axis] = side;
          local[u] = kPalmMin[u] + size[u] * a / nu;
          local[v] = kPalmMin[v] + size[v] * b / nv;
          best = std::min(best, solid.signed_distance(w * local + t));
        }
  }
  return best - step / std::sqrt(2.0);
}

// The worst value of each quantity the reachability criterion checks, for a
// configuration against per-finger targets (contact points, inward normals) and, where
// given, a solid (depths and clearances to it are then measured; otherwise they stay
// at their neutral values). Clearances are lower bounds (brute force above).
// The height above the plane {x : up·x + offset = 0} (up unit) of each body's lowest
// point: the fingertip spheres, the phalanx and thumb-base capsules, the palm box.
inline std::vector<double> body_heights(const Configuration& c, const Vector3d& up, double offset) {
  const auto height = [&](const Vector3d& x) { return up.dot(x) + offset; };
  std::vector<double> heights;
  const auto capsule = [&](const Vector3d& a, const Vector3d& b, double radius) {
    heights.push_back(std::min(height(a), height(b)) - radius);
  };
  const auto all = fingers(c);
  for (const Finger& f : all) {
    capsule(f.centre, f.centre, kTipRadius);
    capsule(f.base, f.second, kPhalanxRadius);
    capsule(f.second, f.third, kPhalanxRadius);
    capsule(f.third, f.distal_end, kPhalanxRadius);
  }
  capsule(c.wrist.topLeftCorner<3, 3>() * kThumbPivot + c.wrist.topRightCorner<3, 1>(), all[0].base, kThumbBaseRadius);
  double palm = INFINITY;
  for (const Vector3d& corner : palm_corners(c)) palm = std::min(palm, height(corner));
  heights.push_back(palm);
  return heights;
}

struct Measures {
  double cost = 0;                       // Σ fingertip-to-contact distances
  double worst_distance = 0;             // fingertip to contact
  double worst_centre = 0;               // sphere centre to p − r n
  double worst_angle_deg = 0;            // fingertip normal to inward normal
  double deepest_tip = -INFINITY;        // tip sphere depth in the solid
  double link_clearance = INFINITY;      // phalanges and thumb base to the solid
  double palm_clearance = INFINITY;      // palm box to the solid
  double tip_gap = INFINITY;             // between fingertip spheres
  double finger_clearance = INFINITY;    // between bodies of different fingers (not tip-tip)
};

inline Measures measure(const Configuration& c, const std::array<Vector3d, 4>& points,
                        const std::array<Vector3d, 4>& normals, const Solid* solid) {
  const auto fingers = sah::fingers(c);
  const auto links = [&](const Finger& f) {
    return std::array<std::pair<Vector3d, Vector3d>, 3>{{{f.base, f.second}, {f.second, f.third}, {f.third, f.distal_end}}};
  };
  Measures m;
  for (std::size_t i = 0; i < 4; ++i) {
    const Finger& f = fingers[i];
    const double distance = (f.contact - points[i]).norm();
    m.cost += distance;
    m.worst_distance = std::max(m.worst_distance, distance);
    m.worst_centre = std::max(m.worst_centre, (f.centre - (points[i] - kTipRadius * normals[i])).norm());
    m.worst_angle_deg =
        std::max(m.worst_angle_deg, std::acos(std::clamp(f.normal.dot(normals[i]), -1.0, 1.0)) * 180.0 / M_PI);
    if (solid) {
      m.deepest_tip = std::max(m.deepest_tip, kTipRadius - solid->signed_distance(f.centre));
      for (const auto& [a, b] : links(f))
        m.link_clearance = std::min(m.link_clearance, solid->segment_lower_bound(a, b) - kPhalanxRadius);
    }
    for (std::size_t j = i + 1; j < 4; ++j) {
      const Finger& g = fingers[j];
      m.tip_gap = std::min(m.tip_gap, (f.centre - g.centre).norm() - 2 * kTipRadius);
      for (const auto& [a0, a1] : links(f)) {
        for (const auto& [b0, b1] : links(g))
          m.finger_clearance =
              std::min(m.finger_clearance, segment_segment_lower_bound(a0, a1, b0, b1) - 2 * kPhalanxRadius);
        m.finger_clearance = std::min(m.finger_clearance, segment_segment_lower_bound(g.centre, g.centre, a0, a1) -
                                                              kTipRadius - kPhalanxRadius);
      }
      for (const auto& [b0, b1] : links(g))
        m.finger_clearance = std::min(m.finger_clearance, segment_segment_lower_bound(f.centre, f.centre, b0, b1) -
                                                              kTipRadius - kPhalanxRadius);
    }
  }
  if (solid) {
    const Vector3d pivot = c.wrist.topLeftCorner<3, 3>() * kThumbPivot + c.wrist.topRightCorner<3, 1>();
    m.link_clearance = std::min(m.link_clearance, solid->segment_lower_bound(pivot, fingers[0].base) - kThumbBaseRadius);
    m.palm_clearance = palm_lower_bound(c, *solid);
  }
  return m;
}

}  // namespace reachgrasp::testing::sah
