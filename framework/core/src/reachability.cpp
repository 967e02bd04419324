#include "reachgrasp/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/format.hpp"
#include "reachgrasp/prism.hpp"
#include "reachgrasp/shape_distance.hpp"
#include "reachgrasp/support_plane.hpp"

namespace reachgrasp {

namespace {

using Eigen::Index;
using Eigen::Vector3d;
constexpr double kDegree = std::numbers::pi / 180.0;
// A row of a column-major Jacobian.
using JacobianRow = Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;

double fmin_nan(double current, double value) { return std::isnan(current) ? value : std::min(current, value); }

CheckStatus status_of(bool on, bool applies, bool passed) {
  if (!on) return CheckStatus::off;
  if (!applies) return CheckStatus::not_applicable;
  return passed ? CheckStatus::pass : CheckStatus::fail;
}

// The closest point of a body's core (its centre, axis or box) to the solid, searched only
// nearer than `cutoff` (farther: the solid may answer +inf).
Solid::Distance solid_distance(const Solid& solid, const CollisionBody& body, const BodyPose& pose,
                               double cutoff = std::numeric_limits<double>::infinity()) {
  switch (body.shape) {
    case BodyShape::sphere: return solid.point(pose.a);
    case BodyShape::capsule: return solid.segment(pose.a, pose.b, cutoff);
    case BodyShape::box: return solid.box(pose.a, pose.rotation, body.half_extents, cutoff);
    case BodyShape::convex: return solid.convex(*body.convex, pose, cutoff);
  }
  throw std::logic_error("unknown body shape");
}

// The distance of two bodies' cores (a sphere's centre, a capsule's axis, a box), signed
// as segment_box and box_box sign them; their clearance is distance − radii. Moving the
// bodies changes it by slope · direction · (v_first(at_first) − v_second(at_second)):
// round cores, at their closest points; with a box, both at the attaining point (apart,
// any point on the closest pair's line gives the same; meeting, only that point does).
struct CorePair {
  double distance;
  Vector3d at_first, at_second;
  Vector3d direction;  // translating the first body along it increases distance, at rate slope
  double slope;        // 0: coincident round cores, no direction to separate them along
};
CorePair core_distance(const CollisionBody& first, const BodyPose& a, const CollisionBody& second, const BodyPose& b) {
  // A polytope pair (box_box's signs, the first body first), and a round core's segment
  // against a polytope (segment_box's: translating the segment; sign −1 when the segment
  // is the second body's core, which moves it the other way).
  const auto from_pair = [](const BoxPair& r, double sign) -> CorePair {
    return {r.distance, r.at, r.at, sign * r.direction, r.slope};
  };
  const auto from_segment = [](const SegmentBox& r, double sign) -> CorePair {
    return {r.distance, r.on_segment, r.on_segment, sign * r.direction, r.slope};
  };
  const BodyShape one = first.shape, other = second.shape;
  if (one == BodyShape::convex) {
    if (other == BodyShape::convex) return from_pair(first.convex->convex(a, *second.convex, b), 1.0);
    if (other == BodyShape::box) return from_pair(first.convex->box(a, b.a, b.rotation, second.half_extents), 1.0);
    return from_segment(first.convex->segment(a, b.a, b.b), -1.0);
  }
  if (other == BodyShape::convex) {
    if (one == BodyShape::box) return from_pair(second.convex->box(b, a.a, a.rotation, first.half_extents), -1.0);
    return from_segment(second.convex->segment(b, a.a, a.b), 1.0);
  }
  if (one == BodyShape::box && other == BodyShape::box)
    return from_pair(box_box(a.a, a.rotation, first.half_extents, b.a, b.rotation, second.half_extents), 1.0);
  if (other == BodyShape::box) return from_segment(segment_box(a.a, a.b, b.a, b.rotation, second.half_extents), 1.0);
  if (one == BodyShape::box) return from_segment(segment_box(b.a, b.b, a.a, a.rotation, first.half_extents), -1.0);
  const SegmentPair r = segment_segment(a.a, a.b, b.a, b.b);
  if (!(r.distance > 0.0)) return {r.distance, r.on_first, r.on_second, Vector3d::Zero(), 0.0};
  return {r.distance, r.on_first, r.on_second, (r.on_first - r.on_second) / r.distance, 1.0};
}

// A sphere that contains a body: its centre and radius (object units).
struct BoundingSphere {
  Vector3d centre;
  double radius;
};
BoundingSphere bounding_sphere(const CollisionBody& body, const BodyPose& pose) {
  switch (body.shape) {
    case BodyShape::sphere: return {pose.a, body.radius};
    case BodyShape::capsule: return {0.5 * (pose.a + pose.b), 0.5 * (pose.b - pose.a).norm() + body.radius};
    case BodyShape::box: return {pose.a, body.half_extents.norm()};
    case BodyShape::convex: return {pose.a, body.convex->radius()};
  }
  return {pose.a, std::numeric_limits<double>::infinity()};
}

// Each body's bounding sphere (centre, radius) into `spheres`: the pruning of residuals
// and evaluate, which ask for every body many times.
void bounding_spheres(const std::vector<CollisionBody>& bodies, const std::vector<BodyPose>& poses,
                      std::vector<Eigen::Vector4d>& spheres) {
  spheres.resize(bodies.size());
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BoundingSphere sphere = bounding_sphere(bodies[k], poses[k]);
    spheres[k] << sphere.centre, sphere.radius;
  }
}

// Lower bounds of a clearance from bounding spheres. Two bodies: the gap of their spheres.
double sphere_gap(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return (a.head<3>() - b.head<3>()).norm() - a[3] - b[3];
}
// A body and the solid: whether its sphere is farther than `distance` from the solid's
// bounding box or else from the solid itself (a lower bound of the centre's sd: a point
// query is a fraction of a segment's or a box's).
bool sphere_clear_of(const Solid& solid, const Eigen::Vector4d& sphere, double distance) {
  const Vector3d centre = sphere.head<3>();
  const Vector3d outside = (centre - solid.upper()).cwiseMax(solid.lower() - centre).cwiseMax(0.0);
  return outside.norm() - sphere[3] > distance || solid.point_bound(centre) - sphere[3] > distance;
}

// d/dq of dir · x for a point x of body k moving rigidly with it (one row).
void add_point_gradient(const BodyPoses& poses, std::size_t body, const Vector3d& point, const Vector3d& direction,
                        double scale, JacobianRow row) {
  const auto k = static_cast<Index>(6 * body);
  const Vector3d lever = (point - poses.poses[body].a).cross(direction);
  row.noalias() += scale * (direction.transpose() * poses.jacobian.middleRows<3>(k) +
                            lever.transpose() * poses.jacobian.middleRows<3>(k + 3));
}

}  // namespace

const char* to_string(CheckStatus status) {
  switch (status) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "fail";
    case CheckStatus::not_applicable: return "not_applicable";
    case CheckStatus::off: return "off";
  }
  return "unknown";
}

std::optional<OptionProblem> ReachCriterion::problem() const {
  if (!(std::isfinite(reach_tolerance) && reach_tolerance >= 0.0))
    return OptionProblem{"reach_tolerance", "expected a finite number >= 0"};
  if (!(finger_tolerance > 0.0)) return OptionProblem{"finger_tolerance", "expected a number > 0 (inf: no per-finger bound)"};
  if (!(normal_tolerance_deg > 0.0 && normal_tolerance_deg <= 180.0))
    return OptionProblem{"normal_tolerance", "expected an angle in degrees in (0, 180]"};
  if (!(std::isfinite(penetration_tolerance) && penetration_tolerance >= 0.0))
    return OptionProblem{"penetration_tolerance", "expected a finite number >= 0"};
  return std::nullopt;
}

bool ReachReport::feasible() const {
  for (CheckStatus check : {normal, penetration, fingertip_collision, hand_object, hand_self, environment})
    if (check == CheckStatus::fail) return false;
  return true;
}

double ReachReport::max_distance() const {
  double worst = 0.0;
  for (std::size_t i = 0; i < finger_count; ++i) worst = std::max(worst, fingers[i].distance);
  return worst;
}

std::string ReachReport::failures() const {
  const std::pair<const char*, CheckStatus> checks[] = {
      {"distance", distance},       {"normal", normal},           {"penetration", penetration},
      {"fingertip_collision", fingertip_collision}, {"hand_object", hand_object}, {"hand_self", hand_self},
      {"environment", environment}};
  std::string names;
  for (const auto& [name, status] : checks)
    if (status == CheckStatus::fail) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

Reachability::Reachability(const Hand& hand, const Solid* solid, ReachCriterion criterion, const SupportPlane* support)
    : hand_(hand), solid_(solid), criterion_(criterion), support_(support), bodies_(hand.collision_bodies()),
      normals_(hand.has_fingertip_normals()) {
  validate_bodies();
  const auto fingers = static_cast<Index>(hand.finger_count());
  const bool has_bodies = !bodies_.empty();
  objective_count_ = residual_count_ = (normals_ ? 6 : 3) * fingers;
  if (normals_ && criterion_.check_normal) residual_count_ += 3 * fingers;
  if (has_bodies && solid_ && criterion_.check_penetration) residual_count_ += fingers;
  if (solid_ && criterion_.check_hand_object)
    residual_count_ += static_cast<Index>(bodies_.size()) - (has_bodies ? fingers : 0);
  if (criterion_.check_fingertip_collision) residual_count_ += static_cast<Index>(fingertip_pairs_.size());
  if (criterion_.check_hand_self) residual_count_ += static_cast<Index>(finger_pairs_.size());
  if (support_ && criterion_.check_environment) residual_count_ += static_cast<Index>(bodies_.size());
}

void Reachability::validate_bodies() {
  const std::size_t fingers = hand_.finger_count();
  fingertip_body_.assign(fingers, -1);
  if (bodies_.empty()) return;
  // Hand::collision_bodies() has checked the hand's contract (one fingertip sphere a
  // finger, sizes); what remains is where the fingertips are and which pairs to measure.
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    if (bodies_[k].fingertip) fingertip_body_[static_cast<std::size_t>(bodies_[k].finger)] = static_cast<std::ptrdiff_t>(k);
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    for (std::size_t l = k + 1; l < bodies_.size(); ++l) {
      const CollisionBody &a = bodies_[k], &b = bodies_[l];
      if (a.finger < 0 || b.finger < 0 || a.finger == b.finger) continue;
      (a.fingertip && b.fingertip ? fingertip_pairs_ : finger_pairs_).push_back({k, l});
    }
}

double Reachability::tip_lever(std::size_t finger) const {
  const double radius = fingertip_radius(finger);
  return radius > 0.0 ? radius : 1.0;
}

double Reachability::fingertip_radius(std::size_t finger) const {
  const std::ptrdiff_t body = finger < fingertip_body_.size() ? fingertip_body_[finger] : -1;
  return body < 0 ? 0.0 : bodies_[static_cast<std::size_t>(body)].radius;
}

ReachReport Reachability::evaluate(const ContactTargets& targets, const Eigen::VectorXd& q) const {
  ReachWorkspace workspace;
  return evaluate(targets, q, workspace);
}

ReachReport Reachability::evaluate(const ContactTargets& targets, const Eigen::VectorXd& q,
                                   ReachWorkspace& workspace) const {
  const Index n = targets.points.cols();
  const ReachCriterion& c = criterion_;
  ReachReport report;
  report.finger_count = static_cast<std::size_t>(n);
  FingertipKinematics& kinematics = workspace.kinematics;
  hand_.forward_kinematics(q, kinematics, false);
  bool finite = true;
  report.cost = 0.0;
  for (Index i = 0; i < n; ++i) {
    FingerReach& finger = report.fingers[static_cast<std::size_t>(i)];
    finger.distance = (kinematics.positions.col(i) - targets.points.col(i)).norm();
    finger.failed = finger.distance > c.finger_tolerance;
    report.cost += finger.distance;
    finite = finite && std::isfinite(finger.distance);
  }
  if (!finite) {
    report.cost = std::numeric_limits<double>::infinity();
    report.violation = std::numeric_limits<double>::infinity();
    return report;
  }
  report.distance = report.cost <= c.reach_tolerance && report.max_distance() <= c.finger_tolerance
                        ? CheckStatus::pass
                        : CheckStatus::fail;

  const bool has_bodies = !bodies_.empty();
  if (has_bodies) {
    hand_.body_poses(q, workspace.bodies, false);
    if (workspace.bodies.poses.size() != bodies_.size())
      throw std::logic_error("the hand gave the wrong number of body poses");
    bounding_spheres(bodies_, workspace.bodies.poses, workspace.bounding_spheres);
  }
  const std::vector<BodyPose>& poses = workspace.bodies.poses;
  const std::vector<Eigen::Vector4d>& spheres = workspace.bounding_spheres;

  // 2. Normals: the angle, and a sphere tip's centre against the authors' second target
  // p − r n.
  bool normal_ok = true;
  if (normals_) {
    if (targets.normals.cols() != n) throw std::logic_error("the targets give no normal per finger");
    for (Index i = 0; i < n; ++i) {
      FingerReach& finger = report.fingers[static_cast<std::size_t>(i)];
      const double cosine = std::clamp(kinematics.normals.col(i).dot(targets.normals.col(i)), -1.0, 1.0);
      finger.normal_angle_deg = std::acos(cosine) / kDegree;
      const double radius = fingertip_radius(static_cast<std::size_t>(i));
      double excess = std::max(0.0, finger.normal_angle_deg - c.normal_tolerance_deg) * kDegree * tip_lever(static_cast<std::size_t>(i));
      if (has_bodies) {
        const Vector3d target = targets.points.col(i) - radius * targets.normals.col(i);
        const auto body = static_cast<std::size_t>(fingertip_body_[static_cast<std::size_t>(i)]);
        finger.centre_distance = (poses[body].a - target).norm();
        excess += std::max(0.0, finger.centre_distance - c.finger_tolerance);
      }
      normal_ok = normal_ok && excess == 0.0;
      if (!c.check_normal) continue;
      report.violation += excess;
      finger.failed = finger.failed || excess > 0.0;
    }
  }
  report.normal = status_of(c.check_normal, normals_, normal_ok);

  // 3, 5. The solid: fingertip depths, clearances of the other bodies, by the solid's
  // guide; a configuration that passes every check is confirmed by the solid itself.
  ObjectChecks object;
  if (has_bodies && solid_) object = measure_object(solid_->guide(), poses, spheres, report);
  const auto object_statuses = [&] {
    report.penetration = status_of(c.check_penetration, has_bodies && solid_, object.depth_ok);
    report.hand_object = status_of(c.check_hand_object, solid_ && std::isfinite(report.hand_object_clearance), object.clear);
  };
  object_statuses();

  // 7. The support plane: every body's height above it, or without bodies each fingertip's.
  if (support_) {
    bool above = true;
    const auto height = [&](double clearance, std::ptrdiff_t finger) {
      report.environment_clearance = fmin_nan(report.environment_clearance, clearance);
      above = above && clearance >= 0.0;
      if (!c.check_environment) return;
      report.violation += std::max(0.0, -clearance);
      if (finger >= 0 && clearance < 0.0) report.fingers[static_cast<std::size_t>(finger)].failed = true;
    };
    if (has_bodies)
      for (std::size_t k = 0; k < bodies_.size(); ++k)
        height(solid_distance(*support_, bodies_[k], poses[k]).distance - bodies_[k].radius, bodies_[k].finger);
    else
      for (Index i = 0; i < n; ++i) height(support_->height(kinematics.positions.col(i)), i);
    report.environment = status_of(c.check_environment, true, above);
  }

  // 4, 6. Between fingers. The clearances are exact minima, but a pair is measured only
  // if the gap of its bounding spheres, a lower bound of its clearance, is not positive
  // (the pair may fail a check or add to the violation) or is below a minimum it could
  // lower (NaN, none yet: measured).
  const auto pair_clearances = [&](const std::vector<BodyPair>& pairs, bool on) {
    bool ok = true;
    for (const BodyPair& pair : pairs) {
      const CollisionBody &a = bodies_[pair.first], &b = bodies_[pair.second];
      const double bound = sphere_gap(spheres[pair.first], spheres[pair.second]);
      if (bound > 0.0 && bound >= report.fingers[static_cast<std::size_t>(a.finger)].finger_clearance &&
          bound >= report.fingers[static_cast<std::size_t>(b.finger)].finger_clearance)
        continue;
      const double clearance =
          core_distance(a, poses[pair.first], b, poses[pair.second]).distance - a.radius - b.radius;
      for (const CollisionBody* body : {&a, &b}) {
        FingerReach& finger = report.fingers[static_cast<std::size_t>(body->finger)];
        finger.finger_clearance = fmin_nan(finger.finger_clearance, clearance);
        if (on) finger.failed = finger.failed || clearance < 0.0;
      }
      report.hand_self_clearance = fmin_nan(report.hand_self_clearance, clearance);
      ok = ok && clearance >= 0.0;
      if (on) report.violation += std::max(0.0, -clearance);
    }
    return ok;
  };
  const bool tips_ok = pair_clearances(fingertip_pairs_, c.check_fingertip_collision);
  const bool fingers_ok = pair_clearances(finger_pairs_, c.check_hand_self);
  report.fingertip_collision = status_of(c.check_fingertip_collision, has_bodies, tips_ok);
  report.hand_self = status_of(c.check_hand_self, !finger_pairs_.empty(), fingers_ok);
  if (report.reachable() && has_bodies && solid_ && &solid_->guide() != solid_) {
    report.violation -= object.violation;
    object = measure_object(*solid_, poses, spheres, report);
    report.violation += object.violation;
    object_statuses();
  }
  return report;
}

Reachability::ObjectChecks Reachability::measure_object(const Solid& solid, const std::vector<BodyPose>& poses,
                                                        const std::vector<Eigen::Vector4d>& spheres,
                                                        ReachReport& report) const {
  const ReachCriterion& c = criterion_;
  const Solid& guide = solid.guide();
  ObjectChecks checks;
  report.palm_clearance = report.hand_object_clearance = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < report.finger_count; ++i)
    report.fingers[i].object_clearance = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const CollisionBody& body = bodies_[k];
    // Confirming a guide's verdict, a body whose sphere is clear of the solid itself keeps
    // the guide's measure: only those that might meet it are asked again.
    const bool clear = &guide != &solid && !body.fingertip && sphere_clear_of(solid, spheres[k], 0.0);
    const double core = solid_distance(clear ? guide : solid, body, poses[k]).distance;
    if (body.fingertip) {
      FingerReach& finger = report.fingers[static_cast<std::size_t>(body.finger)];
      finger.penetration = body.radius - core;
      const double excess = std::max(0.0, finger.penetration - c.penetration_tolerance);
      checks.depth_ok = checks.depth_ok && excess == 0.0;
      if (c.check_penetration) {
        checks.violation += excess;
        finger.failed = finger.failed || excess > 0.0;
      }
      continue;
    }
    const double clearance = core - body.radius;
    report.hand_object_clearance = fmin_nan(report.hand_object_clearance, clearance);
    if (body.finger < 0) {
      report.palm_clearance = fmin_nan(report.palm_clearance, clearance);
    } else {
      FingerReach& finger = report.fingers[static_cast<std::size_t>(body.finger)];
      finger.object_clearance = fmin_nan(finger.object_clearance, clearance);
      if (c.check_hand_object) finger.failed = finger.failed || clearance < 0.0;
    }
    checks.clear = checks.clear && clearance >= 0.0;
    if (c.check_hand_object) checks.violation += std::max(0.0, -clearance);
  }
  return checks;
}

bool Reachability::contacts_compatible(const ContactTargets& targets, std::string* why) const {
  const Index n = targets.points.cols();
  for (Index i = 0; i < n; ++i)
    for (Index j = i + 1; j < n; ++j) {
      const double ri = fingertip_radius(static_cast<std::size_t>(i)), rj = fingertip_radius(static_cast<std::size_t>(j));
      const Vector3d ci = targets.points.col(i) - ri * targets.normals.col(i);
      const Vector3d cj = targets.points.col(j) - rj * targets.normals.col(j);
      const double gap = (ci - cj).norm() - ri - rj;
      if (ri + rj > 0.0 ? gap >= 0.0 : gap > 0.0) continue;  // tangent spheres touch, points must differ
      if (why)
        *why = "fingers " + std::to_string(i) + " and " + std::to_string(j) +
               (ri + rj == 0.0 ? " share a contact point" : " cannot touch their contacts without intersecting");
      return false;
    }
  for (Index i = 0; i < n; ++i) {
    const double margin = support_margin(static_cast<std::size_t>(i), targets.points.col(i), targets.normals.col(i));
    if (margin >= 0.0) continue;
    if (why)
      *why = "finger " + std::to_string(i) + "'s fingertip touching its contact is " +
             format_number(margin + support_->clearance()) + " above the support plane, less than its clearance " +
             format_number(support_->clearance());
    return false;
  }
  return true;
}

double Reachability::support_margin(std::size_t finger, const Vector3d& point, const Vector3d& normal) const {
  if (!support_) return std::numeric_limits<double>::infinity();
  const double r = fingertip_radius(finger);
  return support_->height(point - r * normal) - r - support_->clearance();
}

double Reachability::squared_residual_goal(std::size_t fingers) const {
  const double n = static_cast<double>(std::max<std::size_t>(fingers, 1));
  return std::min(criterion_.reach_tolerance * criterion_.reach_tolerance / (4.0 * n),
                  0.25 * criterion_.finger_tolerance * criterion_.finger_tolerance);
}

void Reachability::check_kinematics() const {
  Eigen::VectorXd lower, upper;
  hand_.variable_bounds(lower, upper);
  const Eigen::VectorXd origin = Eigen::VectorXd::Zero(lower.size()).cwiseMax(lower).cwiseMin(upper);
  ReachWorkspace workspace;
  hand_.forward_kinematics(origin, workspace.kinematics, true);
  if (!bodies_.empty()) hand_.body_poses(origin, workspace.bodies, true);
}

bool Reachability::residuals_meet_distances(const Eigen::VectorXd& residuals) const {
  double cost = 0.0, largest = 0.0;
  for (Index i = 0; i < static_cast<Index>(hand_.finger_count()); ++i) {
    const double distance = residuals.segment<3>(3 * i).norm();
    cost += distance;
    largest = std::max(largest, distance);
  }
  return cost <= criterion_.reach_tolerance && largest <= criterion_.finger_tolerance;
}

void Reachability::residuals(const ContactTargets& targets, const Eigen::VectorXd& q,
                             Eigen::Ref<Eigen::VectorXd> residuals, Eigen::MatrixXd* jacobian,
                             ReachWorkspace& workspace) const {
  const Index n = targets.points.cols();
  const auto variables = static_cast<Index>(hand_.variable_count());
  const ReachCriterion& c = criterion_;
  const bool with_jacobian = jacobian != nullptr;
  if (residuals.size() != residual_count_) throw std::logic_error("residuals of the wrong size");
  FingertipKinematics& kinematics = workspace.kinematics;
  hand_.forward_kinematics(q, kinematics, with_jacobian);  // sizes checked there
  if (with_jacobian) {
    jacobian->setZero(residual_count_, variables);
    jacobian->topRows(3 * n) = kinematics.position_jacobian;
  }
  Eigen::Map<Eigen::Matrix3Xd>(residuals.data(), 3, n) = kinematics.positions - targets.points;
  Index row = 3 * n;
  if (normals_) {
    if (targets.normals.cols() != n) throw std::logic_error("the targets give no normal per finger");
    // The second targets: (q_i − r ν_i) − (p_i − r n_i), the sphere centre's error.
    for (Index i = 0; i < n; ++i, row += 3) {
      const double lever = tip_lever(static_cast<std::size_t>(i));
      residuals.segment<3>(row) =
          residuals.segment<3>(3 * i) - lever * (kinematics.normals.col(i) - targets.normals.col(i));
      if (with_jacobian)
        jacobian->middleRows<3>(row) =
            kinematics.position_jacobian.middleRows<3>(3 * i) - lever * kinematics.normal_jacobian.middleRows<3>(3 * i);
    }
  }
  const double weight = kConstraintWeight;

  // A hinge weight · max(0, excess); `gradient` adds d excess / dq to a row when active.
  const auto hinge = [&](double excess, auto&& gradient) {
    residuals[row] = excess > 0.0 ? weight * excess : 0.0;
    if (with_jacobian && excess > 0.0) gradient(jacobian->row(row));
    ++row;
  };

  if (normals_ && c.check_normal) {
    // e = ν − n, ‖e‖ = 2 sin(angle / 2). Outside the ball ‖e‖ <= chord (half the angle
    // tolerance) the residual is the part of e beyond it, e (1 − chord / ‖e‖), times the
    // tip radius (a length) and the weight: a vector, so that Gauss–Newton models the
    // rotation it asks for, and ‖r‖² is continuously differentiable at the ball.
    const double chord = 2.0 * std::sin(0.25 * c.normal_tolerance_deg * kDegree);
    for (Index i = 0; i < n; ++i) {
      const double scale = weight * tip_lever(static_cast<std::size_t>(i));
      const Vector3d e = kinematics.normals.col(i) - targets.normals.col(i);
      const double norm = e.norm();
      auto r = residuals.segment<3>(row);
      if (norm <= chord) {
        r.setZero();
      } else {
        r = scale * (1.0 - chord / norm) * e;
        if (with_jacobian) {
          const Eigen::Matrix3d de = scale * ((1.0 - chord / norm) * Eigen::Matrix3d::Identity() +
                                              (chord / (norm * norm * norm)) * e * e.transpose());
          jacobian->middleRows<3>(row).noalias() = de * kinematics.normal_jacobian.middleRows<3>(3 * i);
        }
      }
      row += 3;
    }
  }
  if (bodies_.empty()) {
    if (!residuals.allFinite()) throw std::domain_error("the forward kinematics gave a non-finite fingertip");
    return;
  }
  BodyPoses& bodies = workspace.bodies;
  hand_.body_poses(q, bodies, with_jacobian);
  if (bodies.poses.size() != bodies_.size()) throw std::logic_error("the hand gave the wrong number of body poses");
  if (with_jacobian && (bodies.jacobian.rows() != 6 * static_cast<Index>(bodies_.size()) || bodies.jacobian.cols() != variables))
    throw std::logic_error("the hand's body Jacobian has the wrong size");
  const double margin = 0.5 * c.penetration_tolerance;
  const Solid* solid = solid_ ? &solid_->guide() : nullptr;  // the IK's stand-in (solid.hpp)

  if (solid && c.check_penetration)
    for (Index i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(fingertip_body_[static_cast<std::size_t>(i)]);
      const Solid::Distance core = solid->point(bodies.poses[k].a);
      hinge(bodies_[k].radius - core.distance - margin, [&](JacobianRow out) {
        add_point_gradient(bodies, k, core.witness, core.slope * core.direction, -weight, out);
      });
    }
  // A body or a pair whose bounding spheres are farther than the margin from the solid or
  // apart has a zero hinge: no exact distance is needed.
  std::vector<Eigen::Vector4d>& spheres = workspace.bounding_spheres;
  bounding_spheres(bodies_, bodies.poses, spheres);
  if (solid && c.check_hand_object)
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      if (bodies_[k].fingertip) continue;
      if (sphere_clear_of(*solid, spheres[k], margin)) {
        residuals[row++] = 0.0;
        continue;
      }
      // The hinge is zero once the core is margin + radius away.
      const Solid::Distance core = solid_distance(*solid, bodies_[k], bodies.poses[k], margin + bodies_[k].radius);
      hinge(margin - (core.distance - bodies_[k].radius), [&](JacobianRow out) {
        add_point_gradient(bodies, k, core.witness, core.slope * core.direction, -weight, out);
      });
    }
  const auto pair_hinges = [&](const std::vector<BodyPair>& pairs) {
    for (const BodyPair& pair : pairs) {
      if (sphere_gap(spheres[pair.first], spheres[pair.second]) > margin) {
        residuals[row++] = 0.0;
        continue;
      }
      const CorePair closest = core_distance(bodies_[pair.first], bodies.poses[pair.first], bodies_[pair.second],
                                             bodies.poses[pair.second]);
      const double clearance = closest.distance - bodies_[pair.first].radius - bodies_[pair.second].radius;
      hinge(margin - clearance, [&](JacobianRow out) {
        const Vector3d direction = closest.slope * closest.direction;
        add_point_gradient(bodies, pair.first, closest.at_first, direction, -weight, out);
        add_point_gradient(bodies, pair.second, closest.at_second, direction, weight, out);
      });
    }
  };
  if (c.check_fingertip_collision) pair_hinges(fingertip_pairs_);
  if (c.check_hand_self) pair_hinges(finger_pairs_);
  if (support_ && c.check_environment)
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const Solid::Distance lowest = solid_distance(*support_, bodies_[k], bodies.poses[k]);
      hinge(margin - (lowest.distance - bodies_[k].radius), [&](JacobianRow out) {
        add_point_gradient(bodies, k, lowest.witness, lowest.direction, -weight, out);
      });
    }
  if (!residuals.allFinite()) throw std::domain_error("the kinematics gave a non-finite residual");
}

}  // namespace reachgrasp
