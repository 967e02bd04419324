// The Schunk Anthropomorphic Hand (SAH) as modelled by the IOC-UPC group (the paper's
// authors). sah.md beside this file is the specification: geometry, joint order, limits
// and the contact model; tests/data/sah_fk_vectors.csv holds its FK test vectors.
//
// VARIABLE LAYOUT (q has 27 entries; what generic IK solvers work on):
//   q[0..2]   wrist translation t (mm, object frame), unbounded
//   q[3..5]   wrist rotation as Z-Y-X Euler angles (rad), unbounded:
//             R = Rz(q[3]) * Ry(q[4]) * Rx(q[5])
//             the wrist is the object-from-palm transform: x_object = R x_palm + t
//   q[6..18]  the 13 joints (rad) in sah.md's reference order:
//              6 thumb_rot   7 thumb_abd   8 thumb_f1   9 thumb_f2
//             10 index_abd  11 index_f1   12 index_f2
//             13 middle_abd 14 middle_f1  15 middle_f2
//             16 ring_abd   17 ring_f1    18 ring_f2
//             (flexion 3 = flexion 2 by the 1:1 coupling; it is not a variable)
//   q[19..26] the virtual tip angles (rad), tip1 then tip2 per finger in finger order:
//             19 thumb_tip1  20 thumb_tip2  21 index_tip1 22 index_tip2
//             23 middle_tip1 24 middle_tip2 25 ring_tip1  26 ring_tip2
//   Limits (sah.md, degrees): thumb_rot 0..90, abduction -15..15, flexion 1 -4..75,
//   flexion 2 4..75, tip1 -35..35, tip2 -15..80.
//
// Fingers (finger order): 0 thumb, 1 index, 2 middle, 3 ring. forward_kinematics gives,
// per finger, the contact point on the fingertip sphere (radius 10 mm, placed by the tip
// angles) and the outward fingertip normal (unit vector from the sphere centre to the
// contact point), both in the object frame, and on request their analytic Jacobians with
// respect to all 27 variables. There is no closed-form IK.
//
// Collision bodies (collision_bodies / body_poses, sizes below): per finger the
// proximal, middle and distal phalanx as capsules and the fingertip sphere (the thumb
// also its base link from the opposition pivot), and the palm as a box, with analytic
// Jacobians of their poses.
//
// The thumb base frame uses sah.md's numbers as printed (0.57358, 0.81915 for sin/cos
// 35°), as the FK vectors do; that frame is orthonormal only to ~4e-7, so the normal is
// normalised explicitly (it differs from (contact - centre)/10 by less than 1e-6). With
// rigid_thumb = true it is the exact rotation, as the SAH written as a URDF
// (hands/sah/sah.urdf) has it.
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reachgrasp/free_wrist.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using Eigen::Index;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr Index kFingers = 4;
constexpr Index kVariables = 27;
constexpr Index kFirstJoint = 6;  // q[6..18]: the 13 joints
constexpr Index kFirstTip = 19;   // q[19..26]: tip1, tip2 per finger
constexpr double kDeg = std::numbers::pi / 180.0;

// Link lengths (mm) from the flexion-1 axis, and the fingertip sphere radius.
constexpr double kProximal = 67.8;
constexpr double kMiddle = 30.0;
constexpr double kDistal = 29.5;
constexpr double kTipRadius = 10.0;

// The thumb's opposition rotation turns its base about the palm z axis through this point.
const Vector3d kThumbPivot(-3.0, 27.1, 97.0);

// Collision geometry (mm). sah.md fixes the joint positions and the 10 mm fingertip
// sphere; the other sizes are this project's estimates, not the SAH datasheet's (which
// is not among the project's references):
// - each phalanx a capsule of radius 8 along its link (a finger 16 mm thick); the distal
//   one ends 10 mm (a tip radius) short of the sphere centre, where the fingertip sphere
//   takes over, so that the sphere alone is the finger's extreme around its contact;
// - the thumb's base link a capsule of radius 10 from the opposition pivot to the thumb
//   base (it turns with thumb_rot);
// - the palm a box spanning the finger bases (y = ±40.2 ± 8, sah.md) from the wrist
//   (z = 0) to just below them (z = 135), 30 mm thick: x from −25 (back) to +5 (palm
//   side, where the fingers flex), the finger joint axes at x = −4.3 inside it.
constexpr double kPhalanxRadius = 8.0;
constexpr double kThumbBaseRadius = 10.0;
const Vector3d kPalmCentre(-10.0, 0.0, 67.5);
const Vector3d kPalmHalfExtents(15.0, 50.0, 67.5);
constexpr const char* kFingerNames[kFingers] = {"thumb", "index", "middle", "ring"};

// Index of the abduction joint of finger i in q (flexion 1 and 2 follow it).
constexpr Index abduction_index(Index finger) { return 7 + 3 * finger; }

// A finger base frame in the palm frame and its derivative with respect to thumb_rot
// (zero for the other fingers).
struct BaseFrame {
  Matrix3d rotation;  // columns x (finger direction), y, z (abduction axis)
  Vector3d origin;
  Matrix3d d_rotation = Matrix3d::Zero();
  Vector3d d_origin = Vector3d::Zero();
};

BaseFrame fixed_base(const Vector3d& origin, const Vector3d& direction, const Vector3d& axis) {
  BaseFrame base;
  const Vector3d x = direction.normalized();
  const Vector3d z = axis.normalized();
  base.rotation.col(0) = x;
  base.rotation.col(1) = z.cross(x);
  base.rotation.col(2) = z;
  base.origin = origin;
  return base;
}

const std::array<BaseFrame, 3>& finger_bases() {  // index, middle, ring
  static const std::array<BaseFrame, 3> bases = {
      fixed_base({-4.3, 40.165, 145.43}, {0.0, 0.035485, 0.99937}, {1.0, 0.0, 0.0}),
      fixed_base({-4.3, 0.0, 150.15}, {0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}),
      fixed_base({-4.3, -40.165, 145.43}, {0.0, -0.034301, 0.99941}, {1.0, 0.0, 0.0}),
  };
  return bases;
}

// sin and cos of the thumb base's 35° tilt: as printed in sah.md (the FK vectors use
// these), or exact (option rigid_thumb).
constexpr double kPrintedSin35 = 0.57358, kPrintedCos35 = 0.81915;

BaseFrame thumb_base(double theta, double s35, double c35) {
  const double c = std::cos(theta), s = std::sin(theta);
  BaseFrame base;
  base.rotation.col(0) << s35 * s, s35 * c, c35;
  base.rotation.col(1) << -c, s, 0.0;
  base.rotation.col(2) << -c35 * s, -c35 * c, s35;
  base.origin << -3.0 - 6.0 * c + 86.9 * s, 27.1 + 6.0 * s + 86.9 * c, 97.0;
  base.d_rotation.col(0) << s35 * c, -s35 * s, 0.0;
  base.d_rotation.col(1) << s, c, 0.0;
  base.d_rotation.col(2) << -c35 * c, c35 * s, 0.0;
  base.d_origin << 6.0 * s + 86.9 * c, 6.0 * c - 86.9 * s, 0.0;
  return base;
}

BaseFrame base_of(Index finger, double thumb_rot, bool rigid_thumb) {
  if (finger != 0) return finger_bases()[static_cast<std::size_t>(finger - 1)];
  if (rigid_thumb) return thumb_base(thumb_rot, std::sin(35.0 * kDeg), std::cos(35.0 * kDeg));
  return thumb_base(thumb_rot, kPrintedSin35, kPrintedCos35);
}

Matrix3d rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

// One finger in the palm frame. Derivative columns: 0 thumb_rot (thumb only, else zero),
// 1 abduction, 2 flexion 1, 3 flexion 2 (driving flexion 3 too), 4 tip1, 5 tip2.
struct FingerState {
  Vector3d contact, centre, normal;    // normal: unit, outward
  Vector3d base, second, third;        // joint positions: base (abduction, flexion 1), flexion 2, flexion 3
  Vector3d abduction_axis, flexion_axis;  // unit joint axes (flexion 1, 2 and 3 are parallel)
  Eigen::Matrix<double, 3, 6> d_contact, d_normal;
};

void finger_state(const BaseFrame& base, double abd, double f1, double f2, double tip1, double tip2,
                  bool with_jacobian, FingerState& out) {
  // Base-frame chain: abduction about z, +90° about x (the flexion axis becomes z), then
  // the planar flexion chain.
  static const Matrix3d kRx90 = (Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();
  const Matrix3d a = rot_z(abd) * kRx90;
  const Matrix3d frame1 = a * rot_z(f1);
  const Matrix3d frame2 = a * rot_z(f1 + f2);
  const Matrix3d frame3 = a * rot_z(f1 + 2.0 * f2);
  const Vector3d j2 = kProximal * frame1.col(0);
  const Vector3d j3 = j2 + kMiddle * frame2.col(0);
  const Vector3d centre = j3 + kDistal * frame3.col(0);
  // Contact direction in the distal frame: Rx(-90) Rz(tip1) Rx(90) = Ry(tip1), then Rz(tip2).
  const double c1 = std::cos(tip1), s1 = std::sin(tip1), c2 = std::cos(tip2), s2 = std::sin(tip2);
  const Vector3d m = frame3 * Vector3d(c1 * c2, s2, -s1 * c2);
  const Vector3d contact = centre + kTipRadius * m;

  const Matrix3d& rb = base.rotation;
  out.abduction_axis = rb.col(2);
  out.flexion_axis = rb * a.col(2);
  out.base = base.origin;
  out.second = base.origin + rb * j2;
  out.third = base.origin + rb * j3;
  out.centre = base.origin + rb * centre;
  out.contact = base.origin + rb * contact;
  const Vector3d m_palm = rb * m;
  const double m_norm = m_palm.norm();
  out.normal = m_palm / m_norm;
  if (!with_jacobian) return;

  // Derivatives in the base frame (revolute joints: w x (p - o)).
  const Vector3d ez = Vector3d::UnitZ();
  const Vector3d w = a.col(2);  // flexion axis, through the base origin
  Eigen::Matrix<double, 3, 6> dp, dm;
  dp.col(0).setZero();
  dm.col(0).setZero();
  dp.col(1) = ez.cross(contact);
  dm.col(1) = ez.cross(m);
  dp.col(2) = w.cross(contact);
  dm.col(2) = w.cross(m);
  dp.col(3) = w.cross(contact - j2) + w.cross(contact - j3);
  dm.col(3) = 2.0 * w.cross(m);
  dm.col(4) = frame3 * Vector3d(-s1 * c2, 0.0, -c1 * c2);
  dm.col(5) = frame3 * Vector3d(-c1 * s2, c2, s1 * s2);
  dp.col(4) = kTipRadius * dm.col(4);
  dp.col(5) = kTipRadius * dm.col(5);
  // To the palm frame; thumb_rot moves the base itself.
  out.d_contact = rb * dp;
  Eigen::Matrix<double, 3, 6> dm_palm = rb * dm;
  out.d_contact.col(0) = base.d_origin + base.d_rotation * contact;
  dm_palm.col(0) = base.d_rotation * m;
  // Normalisation: d(v/|v|) = (I - n n^T) dv / |v|.
  out.d_normal = (Matrix3d::Identity() - out.normal * out.normal.transpose()) * dm_palm / m_norm;
}

// Starting joint postures (degrees), in the reference joint order
//   thumb_rot, thumb_abd, thumb_f1, thumb_f2, index_abd, index_f1, index_f2,
//   middle_abd, middle_f1, middle_f2, ring_abd, ring_f1, ring_f2,
// with all tip angles 0. These are OUR OWN CHOICE: the authors start from ~13 postures
// of a principal-component model of hand postures, which they do not publish. The set
// spans thumb opposition (0..90°) and finger flexion (open .. closed), with pinch-like
// postures (fingertips brought towards the thumb) and a spread and a hook variant.
// Positive abduction turns a finger towards -y (index towards the middle finger, ring
// away from it). Every value is within sah.md's limits.
constexpr double kPostures[][13] = {
    {0, 0, 0, 4, 0, 0, 4, 0, 0, 4, 0, 0, 4},                    // flat open hand, thumb alongside
    {45, 0, 10, 10, 0, 10, 10, 0, 10, 10, 0, 10, 10},           // relaxed open, half opposition
    {90, 0, 10, 10, -10, 15, 10, 0, 15, 10, 10, 15, 10},        // opposed, open and spread (wide disc)
    {90, 0, 25, 20, 0, 30, 25, 0, 30, 25, 0, 30, 25},           // opposed, half closed (large wrap)
    {90, 0, 40, 35, 0, 50, 45, 0, 50, 45, 0, 50, 45},           // opposed, closed (small wrap)
    {60, 0, 30, 25, 0, 40, 35, 0, 40, 35, 0, 40, 35},           // partial opposition, half closed
    {75, 0, 40, 15, 0, 45, 15, 0, 45, 15, 0, 45, 15},           // pinch-like, distal links straight
    {90, 0, 30, 5, -8, 35, 5, 0, 35, 5, 8, 35, 5},              // precision, extended and spread fingers
    {75, 0, 20, 40, 0, 10, 55, 0, 10, 55, 0, 10, 55},           // tip pinch, distal links curled
    {20, 0, 20, 20, 0, 60, 50, 0, 60, 50, 0, 60, 50},           // lateral: thumb beside curled fingers
    {45, 0, 15, 15, 0, 5, 70, 0, 5, 70, 0, 5, 70},              // hook
};
constexpr std::size_t kPostureCount = sizeof(kPostures) / sizeof(kPostures[0]);

const char* const kJointNames[13] = {"thumb_rot",  "thumb_abd", "thumb_f1",  "thumb_f2", "index_abd",
                                     "index_f1",   "index_f2",  "middle_abd", "middle_f1", "middle_f2",
                                     "ring_abd",   "ring_f1",   "ring_f2"};

class SahHand final : public reachgrasp::Hand {
 public:
  SahHand() {
    options_.add("rigid_thumb", &rigid_thumb_,
                 "thumb base frame: false, sah.md's printed sin/cos 35° (0.57358, 0.81915), as its FK vectors; "
                 "true, the exact rotation (a rigid frame, as a URDF gives; fingertips move < 6e-4 mm)");
  }

  std::string capabilities() const override {
    return "4 fingertips with normals; q (27) = wrist translation (3, mm), Z-Y-X Euler angles (3, rad), "
           "13 joints, 8 tip angles; no closed form";
  }

  std::size_t do_finger_count() const override { return kFingers; }
  std::vector<std::string> do_finger_names() const override { return {std::begin(kFingerNames), std::end(kFingerNames)}; }

  std::size_t do_variable_count() const override { return kVariables; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    const double inf = std::numeric_limits<double>::infinity();
    lower.setConstant(kVariables, -inf);
    upper.setConstant(kVariables, inf);
    lower[kFirstJoint] = 0.0;
    upper[kFirstJoint] = 90.0 * kDeg;
    for (Index i = 0; i < kFingers; ++i) {
      const Index j = abduction_index(i);
      lower[j] = -15.0 * kDeg, upper[j] = 15.0 * kDeg;
      lower[j + 1] = -4.0 * kDeg, upper[j + 1] = 75.0 * kDeg;
      lower[j + 2] = 4.0 * kDeg, upper[j + 2] = 75.0 * kDeg;
      lower[kFirstTip + 2 * i] = -35.0 * kDeg, upper[kFirstTip + 2 * i] = 35.0 * kDeg;
      lower[kFirstTip + 2 * i + 1] = -15.0 * kDeg, upper[kFirstTip + 2 * i + 1] = 80.0 * kDeg;
    }
  }

  std::vector<std::string> do_variable_names() const override {
    std::vector<std::string> names(std::begin(reachgrasp::kFreeWristVariableNames),
                                   std::end(reachgrasp::kFreeWristVariableNames));
    for (const char* joint : kJointNames) names.push_back(std::string(joint) + " (rad)");
    for (const char* finger : kFingerNames)
      for (const char* k : {"tip1", "tip2"}) names.push_back(std::string(finger) + " " + k + " (rad)");
    return names;
  }

  bool do_has_fingertip_normals() const override { return true; }

  // Each fixed joint posture (kPostures, tip angles 0) with the wrist that best maps its
  // palm-frame contact points and sphere centres onto the targets and the authors' second
  // targets p − r n (finger i onto target i): the rigid least-squares fit of Umeyama,
  // without scaling, which turns the fingertip normals towards the surface normals as
  // far as the posture allows. Best fit first (smallest squared fit residual; ties in
  // kPostures' order), so that a solver trying only the first few tries the likeliest.
  std::vector<Eigen::VectorXd> do_starting_postures(const reachgrasp::ContactTargets& targets) const override {
    if (targets.points.cols() != kFingers) throw std::invalid_argument("sah: expected 4 contact targets");
    Eigen::Matrix<double, 3, 2 * kFingers> goal;
    goal.leftCols<kFingers>() = targets.points;
    goal.rightCols<kFingers>() = targets.points - kTipRadius * targets.normals;
    std::vector<std::pair<double, Eigen::VectorXd>> fitted;
    fitted.reserve(kPostureCount);
    for (const auto& degrees : kPostures) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(kVariables);
      for (Index j = 0; j < 13; ++j) q[kFirstJoint + j] = degrees[j] * kDeg;
      Eigen::Matrix<double, 3, 2 * kFingers> palm;
      FingerState state;
      for (Index i = 0; i < kFingers; ++i) {
        finger_state_of(q, i, false, state);
        palm.col(i) = state.contact;
        palm.col(kFingers + i) = state.centre;
      }
      const Eigen::Matrix4d fit = Eigen::umeyama(palm, goal, false);
      q.head<3>() = fit.topRightCorner<3, 1>();
      q.segment<3>(3) = reachgrasp::euler_zyx_of(fit.topLeftCorner<3, 3>());
      const double residual =
          ((fit.topLeftCorner<3, 3>() * palm).colwise() + fit.topRightCorner<3, 1>() - goal).squaredNorm();
      fitted.emplace_back(residual, std::move(q));
    }
    std::stable_sort(fitted.begin(), fitted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Eigen::VectorXd> postures;
    postures.reserve(kPostureCount);
    for (auto& [residual, q] : fitted) postures.push_back(std::move(q));
    return postures;
  }

  void do_forward_kinematics(const Eigen::VectorXd& q, reachgrasp::FingertipKinematics& out,
                          bool with_jacobian) const override {
    check_size(q);
    const Matrix3d r = reachgrasp::euler_zyx(q[3], q[4], q[5]);
    const Vector3d t = q.head<3>();
    out.positions.resize(3, kFingers);
    out.normals.resize(3, kFingers);
    if (with_jacobian) {
      out.position_jacobian.setZero(3 * kFingers, kVariables);
      out.normal_jacobian.setZero(3 * kFingers, kVariables);
    }
    // World axes of the Euler rotations: d R / d q[3+k] = [w_k]x R.
    const reachgrasp::EulerAxes wrist_axes = reachgrasp::euler_zyx_axes(q[3], q[4]);
    const Vector3d* const w_axes = wrist_axes.w;
    FingerState state;
    for (Index i = 0; i < kFingers; ++i) {
      finger_state_of(q, i, with_jacobian, state);
      const Vector3d rp = r * state.contact;
      const Vector3d rn = r * state.normal;
      out.positions.col(i) = rp + t;
      out.normals.col(i) = rn;
      if (!with_jacobian) continue;
      auto jp = out.position_jacobian.middleRows<3>(3 * i);
      auto jn = out.normal_jacobian.middleRows<3>(3 * i);
      jp.leftCols<3>().setIdentity();
      for (Index k = 0; k < 3; ++k) {
        jp.col(3 + k) = w_axes[k].cross(rp);
        jn.col(3 + k) = w_axes[k].cross(rn);
      }
      const Eigen::Matrix<double, 3, 6> dp = r * state.d_contact;
      const Eigen::Matrix<double, 3, 6> dn = r * state.d_normal;
      if (i == 0) {
        jp.col(kFirstJoint) = dp.col(0);
        jn.col(kFirstJoint) = dn.col(0);
      }
      jp.middleCols<3>(abduction_index(i)) = dp.middleCols<3>(1);
      jn.middleCols<3>(abduction_index(i)) = dn.middleCols<3>(1);
      jp.middleCols<2>(kFirstTip + 2 * i) = dp.rightCols<2>();
      jn.middleCols<2>(kFirstTip + 2 * i) = dn.rightCols<2>();
    }
  }

  // Per finger: (thumb only) the base link, then proximal, middle and distal phalanx
  // capsules and the fingertip sphere; then the palm box.
  std::vector<reachgrasp::CollisionBody> do_collision_bodies() const override {
    using reachgrasp::BodyShape;
    std::vector<reachgrasp::CollisionBody> bodies;
    for (int i = 0; i < static_cast<int>(kFingers); ++i) {
      const std::string finger = kFingerNames[i];
      if (i == 0) bodies.push_back({"thumb_base", BodyShape::capsule, i, false, kThumbBaseRadius, {}});
      for (const char* link : {"_proximal", "_middle", "_distal"})
        bodies.push_back({finger + link, BodyShape::capsule, i, false, kPhalanxRadius, {}});
      bodies.push_back({finger + "_tip", BodyShape::sphere, i, true, kTipRadius, {}});
    }
    bodies.push_back({"palm", BodyShape::box, -1, false, 0.0, kPalmHalfExtents});
    return bodies;
  }

  // Poses of collision_bodies(). Jacobian: a body's reference point a moves with the
  // wrist and with the joints up to its link (revolute: u × (a − o) for axis u through o,
  // object frame); flexion 2 turns both the middle and the distal joint (1:1 coupling).
  void do_body_poses(const Eigen::VectorXd& q, reachgrasp::BodyPoses& out, bool with_jacobian) const override {
    check_size(q);
    const Matrix3d r = reachgrasp::euler_zyx(q[3], q[4], q[5]);
    const Vector3d t = q.head<3>();
    const auto to_object = [&](const Vector3d& p) -> Vector3d { return r * p + t; };
    constexpr std::size_t kBodies = 18;
    out.poses.resize(kBodies);
    if (with_jacobian) out.jacobian.setZero(6 * static_cast<Index>(kBodies), kVariables);
    const reachgrasp::EulerAxes wrist_axes = reachgrasp::euler_zyx_axes(q[3], q[4]);
    const Vector3d* const w_axes = wrist_axes.w;

    std::size_t body = 0;
    // One body: a capsule a–b (a sphere when a = b) given in the palm frame, moved by the
    // joints (variable, palm-frame axis, palm-frame point on it).
    struct Joint {
      Index variable;
      Vector3d axis, point;
    };
    const auto add = [&](const Vector3d& a_palm, const Vector3d& b_palm, std::initializer_list<Joint> joints) {
      reachgrasp::BodyPose& pose = out.poses[body];
      pose.a = to_object(a_palm);
      pose.b = to_object(b_palm);
      pose.rotation = r;
      if (with_jacobian) {
        auto linear = out.jacobian.middleRows<3>(6 * static_cast<Index>(body));
        auto angular = out.jacobian.middleRows<3>(6 * static_cast<Index>(body) + 3);
        linear.leftCols<3>().setIdentity();
        for (Index k = 0; k < 3; ++k) {
          linear.col(3 + k) = w_axes[k].cross(pose.a - t);
          angular.col(3 + k) = w_axes[k];
        }
        for (const Joint& joint : joints) {
          linear.col(joint.variable) += r * joint.axis.cross(a_palm - joint.point);
          angular.col(joint.variable) += r * joint.axis;
        }
      }
      ++body;
    };
    FingerState state;
    for (Index i = 0; i < kFingers; ++i) {
      finger_state_of(q, i, false, state);
      const Index abd = abduction_index(i);
      const Joint rot{kFirstJoint, -Vector3d::UnitZ(), kThumbPivot};  // thumb_rot turns the thumb base
      const Joint abduction{abd, state.abduction_axis, state.base};
      const Joint flexion1{abd + 1, state.flexion_axis, state.base};
      const Joint flexion2{abd + 2, state.flexion_axis, state.second};
      const Joint flexion3{abd + 2, state.flexion_axis, state.third};
      const Vector3d distal_end = state.third + (kDistal - kTipRadius) / kDistal * (state.centre - state.third);
      if (i == 0) {
        add(kThumbPivot, state.base, {rot});
        add(state.base, state.second, {rot, abduction, flexion1});
        add(state.second, state.third, {rot, abduction, flexion1, flexion2});
        add(state.third, distal_end, {rot, abduction, flexion1, flexion2, flexion3});
        add(state.centre, state.centre, {rot, abduction, flexion1, flexion2, flexion3});
      } else {
        add(state.base, state.second, {abduction, flexion1});
        add(state.second, state.third, {abduction, flexion1, flexion2});
        add(state.third, distal_end, {abduction, flexion1, flexion2, flexion3});
        add(state.centre, state.centre, {abduction, flexion1, flexion2, flexion3});
      }
    }
    add(kPalmCentre, kPalmCentre, {});
  }

  reachgrasp::HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    check_size(q);
    reachgrasp::HandConfiguration hand;
    hand.joint_names.assign(std::begin(kJointNames), std::end(kJointNames));
    hand.joints.assign(q.data() + kFirstJoint, q.data() + kFirstJoint + 13);
    const Matrix3d r = reachgrasp::euler_zyx(q[3], q[4], q[5]);
    const Vector3d t = q.head<3>();
    Eigen::Matrix4d wrist = Eigen::Matrix4d::Identity();
    wrist.topLeftCorner<3, 3>() = r;
    wrist.topRightCorner<3, 1>() = t;
    hand.wrist = wrist;
    const auto to_object = [&](const Vector3d& p) -> Vector3d { return r * p + t; };

    std::vector<double> centres;
    std::vector<Eigen::Vector3d> palm_outline = {t};
    FingerState state;
    for (Index i = 0; i < kFingers; ++i) {
      finger_state_of(q, i, false, state);
      hand.fingertips.push_back(to_object(state.contact));
      const Vector3d centre = to_object(state.centre);
      centres.insert(centres.end(), centre.data(), centre.data() + 3);
      std::vector<Eigen::Vector3d> link = {t};
      if (i == 0) link.push_back(to_object(kThumbPivot));  // the thumb_rot axis
      for (const Vector3d* p : {&state.base, &state.second, &state.third, &state.centre}) link.push_back(to_object(*p));
      hand.links.push_back(std::move(link));
      palm_outline.push_back(to_object(state.base));
    }
    palm_outline.push_back(t);
    hand.links.push_back(std::move(palm_outline));
    hand.extras = {{"tip_angles", std::vector<double>(q.data() + kFirstTip, q.data() + kVariables)},
                   {"sphere_centres", std::move(centres)}};
    return hand;
  }

 private:
  static void check_size(const Eigen::VectorXd& q) {
    if (q.size() != kVariables)
      throw std::invalid_argument("sah: expected 27 variables, got " + std::to_string(q.size()));
  }
  void finger_state_of(const Eigen::VectorXd& q, Index finger, bool with_jacobian, FingerState& out) const {
    const Index j = abduction_index(finger);
    finger_state(base_of(finger, q[kFirstJoint], rigid_thumb_), q[j], q[j + 1], q[j + 2], q[kFirstTip + 2 * finger],
                 q[kFirstTip + 2 * finger + 1], with_jacobian, out);
  }

  bool rigid_thumb_ = false;
};

}  // namespace

REACHGRASP_PLUGIN(hand, sah, "Schunk Anthropomorphic Hand: 4 fingers, 13 joints, free wrist (IOC-UPC model)",
                  SahHand)
