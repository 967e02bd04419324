// A hand read from a URDF: any tree of revolute, continuous, prismatic and fixed joints
// (with <mimic> couplings), its fingertips named in the experiment's [hand] section. The
// kinematics, variables and bodies are urdf_model.hpp's; this file reads the keys.
//
// [hand] keys (lengths of the spec in the URDF's units, like the file; angles in degrees):
//   urdf            the file, relative to the experiment file (or to the include file
//                   that sets it: hands/<hand>/hand.ini beside the URDF holds these keys)
//   scale           object units per URDF length unit (1000: a URDF in metres, objects in mm)
//   fingers         finger names, space-separated, in finger order
//   tip_links       one link per finger: the link its fingertip sphere is fixed to
//   tip_radius      the fingertip sphere's radius; 0: the tip link's own collision sphere
//   tip_offset      the sphere centre in the tip link ("x y z")
//   tip_normal      the contact direction at zero contact angles in the tip link: an axis
//                   (x, -y, ...) or "x y z"
//                   (tip_radius, tip_offset, tip_normal, contact_angles: one value for
//                   every finger, or one per finger, '|'-separated: a thumb's tip is its own)
//   contact_angles  "" (none: the contact is the sphere point along tip_normal), or two
//                   virtual angles per finger placing the contact on the sphere:
//                   "AXIS lower upper, AXIS lower upper" (the SAH: "y -35 35, z -15 80")
//   cylinders       exact (a <cylinder> as the 32-sided prism that holds it) or capsule
//                   (the capsule over its axis)
//   hull_vertices   a collision mesh is its convex hull; one of more vertices than this is
//                   a polytope of at most this many holding it (0: the hull whatever its size)
//   ignore_collision  links whose collision geometry is left out, or "LINK:k" its k-th
//                   <collision> element alone, from 1 (the fingertip sphere
//                   stands for a tip link's own, say)
//   wrist           "free" (6 variables), or the fixed object-from-root pose
//                   "x y z yaw pitch roll" (object units; Z-Y-X Euler angles)
//   postures        "" (derived from the joint ranges), or starting joint values,
//                   ','-separated postures of space-separated values in variable order
//   couple          couplings the URDF does not state (or in place of its <mimic>), ','-
//                   separated: "JOINT = a * MASTER + b" (a and b optional; b in degrees
//                   for a revolute joint): JOINT is no variable but follows MASTER
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "reachgrasp/axis_text.hpp"
#include "reachgrasp/free_wrist.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"
#include "spec_error.hpp"
#include "urdf_model.hpp"

namespace {

using reachgrasp::OptionProblem;
using reachgrasp::urdf_hand::SpecError;
constexpr double kDeg = std::numbers::pi / 180.0;

// The numbers of a space-separated list (throws SpecError for `key` on anything else).
std::vector<double> numbers(const std::string& key, const std::string& text) {
  std::istringstream in(text);
  std::vector<double> values;
  for (std::string word; in >> word;) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !std::isfinite(value))
      throw SpecError(key, "expected numbers, got '" + word + "' in '" + text + "'");
    values.push_back(value);
  }
  return values;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);) parts.push_back(part);
  return parts;
}

// One coupling "JOINT = a * MASTER + b" (a * and + b optional, b may be - b).
reachgrasp::urdf_hand::Spec::Couple coupling(const std::string& text) {
  const auto bad = [&] {
    return SpecError("couple", "expected 'JOINT = a * MASTER + b' (a * and + b optional), got '" + text + "'");
  };
  const auto number = [&](std::string word) {
    word = words(word).size() == 1 ? words(word)[0] : "?";
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      throw bad();
    }
    if (used != word.size() || !std::isfinite(value)) throw bad();
    return value;
  };
  reachgrasp::urdf_hand::Spec::Couple c;
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || words(text.substr(0, equals)).size() != 1) throw bad();
  c.joint = words(text.substr(0, equals))[0];
  std::string rest = text.substr(equals + 1);
  if (const std::size_t times = rest.find('*'); times != std::string::npos) {
    c.multiplier = number(rest.substr(0, times));
    rest = rest.substr(times + 1);
  }
  // The offset: after the last + or - that follows the master's name.
  const std::vector<std::string> w = words(rest);
  if (w.empty()) throw bad();
  c.master = w[0];
  const std::string tail = rest.substr(rest.find(w[0]) + w[0].size());
  if (!words(tail).empty()) {
    const std::string sign = words(tail)[0].substr(0, 1);
    if (sign != "+" && sign != "-") throw bad();
    c.offset = (sign == "-" ? -1.0 : 1.0) * number(tail.substr(tail.find(sign) + 1));
  }
  return c;
}

// An axis as a unit vector (parse_axis), or SpecError for `key`.
Eigen::Vector3d axis(const std::string& key, const std::string& text) {
  if (const std::optional<Eigen::Vector3d> unit = reachgrasp::parse_axis(text)) return *unit;
  throw SpecError(key, "expected an axis (x, -y, ...) or three finite numbers not all zero, got '" + text + "'");
}

class UrdfHand final : public reachgrasp::Hand {
 public:
  UrdfHand() {
    using reachgrasp::above;
    options_.add("urdf", &urdf_, "the hand's URDF file, relative to the experiment file (required)")
        .add("scale", &scale_, "object units per URDF length unit (1000: URDF in metres, objects in mm)", above(0.0))
        .add("fingers", &fingers_, "finger names, space-separated, in finger order (required)")
        .add("tip_links", &tip_links_, "per finger, the link its fingertip sphere is fixed to (required)")
        .add("tip_radius", &tip_radius_,
             "fingertip sphere radius (URDF units, >= 0; or one per finger, '|'-separated); 0: the tip link's own "
             "collision sphere")
        .add("tip_offset", &tip_offset_, "fingertip sphere centre in the tip link, 'x y z' (URDF units)")
        .add("tip_normal", &tip_normal_,
             "contact direction at zero contact angles, tip link frame: x, -y, ... or 'x y z' (or one per finger, "
             "'|'-separated)")
        .add("contact_angles", &contact_angles_,
             "'' (none), or 'AXIS lower upper, AXIS lower upper' (degrees): two virtual angles placing the contact "
             "on the fingertip sphere")
        .add("ignore_collision", &ignore_collision_,
             "links whose collision geometry is left out (space-separated; LINK:k: its k-th <collision> alone, from "
             "1), e.g. a tip link's mesh the fingertip sphere stands for")
        .add("cylinders", &cylinders_,
             "a <cylinder>: exact (the prism of 32 sides that holds it, 0.5 % of its radius beyond it) or capsule "
             "(the capsule over its axis)")
        .add("hull_vertices", &hull_vertices_,
             "a collision mesh whose convex hull has more vertices is a polytope of at most this many holding it "
             "(0: the hull whatever its size; else >= 8)")
        .add("wrist", &wrist_, "'free', or the fixed object-from-root pose 'x y z yaw pitch roll' (object units, degrees)")
        .add("postures", &postures_,
             "'' (derived from the joint ranges), or starting joint values: ','-separated postures of space-separated "
             "values in variable order (degrees; URDF units for prismatic joints)")
        .add("couple", &couple_,
             "'' (the URDF's couplings only), or ','-separated 'JOINT = a * MASTER + b' (b in degrees; URDF units "
             "for prismatic joints): couplings the URDF does not state, or in place of its <mimic>");
  }

  std::string capabilities() const override {
    if (!model_) return "any URDF hand: revolute, continuous, prismatic, fixed and mimic joints; sphere fingertips";
    return std::to_string(model_->finger_count()) + " fingertips with normals; q (" +
           std::to_string(model_->variable_count()) + ") from " + urdf_ + "; no closed form";
  }

  // The keys and the URDF together: a problem with either names its key.
  std::optional<OptionProblem> configure(const reachgrasp::PluginContext& context) override {
    try {
      model_.emplace(spec(context.directory_of("urdf")));
    } catch (const SpecError& error) {
      return OptionProblem{error.key, error.what()};
    }
    return std::nullopt;
  }

 protected:
  std::size_t do_finger_count() const override { return model().finger_count(); }
  std::vector<std::string> do_finger_names() const override { return model().finger_names(); }
  std::size_t do_variable_count() const override { return model().variable_count(); }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    model().variable_bounds(lower, upper);
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const reachgrasp::ContactTargets& targets) const override {
    return model().starting_postures(targets);
  }
  bool do_has_fingertip_normals() const override { return true; }
  void do_forward_kinematics(const Eigen::VectorXd& q, reachgrasp::FingertipKinematics& out,
                             bool with_jacobian) const override {
    model().forward_kinematics(q, out, with_jacobian);
  }
  reachgrasp::HandConfiguration do_describe(const Eigen::VectorXd& q) const override { return model().describe(q); }
  std::vector<std::string> do_variable_names() const override { return model().variable_names(); }
  std::vector<std::string> do_model_notes() const override { return model().notes(); }
  std::vector<std::string> do_warnings() const override {
    if (!words(contact_angles_).empty()) return {};
    return {"no contact_angles: each fingertip touches only at the point of its sphere along tip_normal, so a "
            "contact's surface normal must meet that link direction within normal_tolerance; give contact_angles "
            "('AXIS lower upper, AXIS lower upper', degrees) to let the contact slide over the sphere"};
  }
  std::vector<reachgrasp::CollisionBody> do_collision_bodies() const override { return model().collision_bodies(); }
  void do_body_poses(const Eigen::VectorXd& q, reachgrasp::BodyPoses& out, bool with_jacobian) const override {
    model().body_poses(q, out, with_jacobian);
  }
  std::optional<reachgrasp::Articulation> do_articulation() const override { return model().articulation(); }

 private:
  const reachgrasp::urdf_hand::Model& model() const {
    if (!model_) throw std::logic_error("urdf: the hand is not configured (no URDF read)");
    return *model_;
  }

  // The keys as a Spec, the URDF's path resolved against `directory`; throws SpecError.
  reachgrasp::urdf_hand::Spec spec(const std::string& directory) const {
    reachgrasp::urdf_hand::Spec s;
    if (urdf_.empty()) throw SpecError("urdf", "required: the hand's URDF file");
    const std::filesystem::path file(urdf_);
    s.urdf = (file.is_absolute() || directory.empty() ? file : std::filesystem::path(directory) / file).string();
    s.scale = scale_;
    s.fingers = words(fingers_);
    if (s.fingers.empty()) throw SpecError("fingers", "required: the finger names, space-separated");
    s.tip_links = words(tip_links_);
    if (s.tip_links.size() != s.fingers.size())
      throw SpecError("tip_links", "expected one tip link per finger (" + std::to_string(s.fingers.size()) +
                                       " fingers), got " + std::to_string(s.tip_links.size()));
    // tip_radius, tip_offset, tip_normal and contact_angles: one value for every finger, or
    // one per finger, '|'-separated ('#' and ';' start comments in an experiment file).
    const std::vector<std::string> radii = split(tip_radius_, '|'), offsets = split(tip_offset_, '|'),
                                   normals = split(tip_normal_, '|');
    const std::vector<std::string> angles = words(contact_angles_).empty() ? std::vector<std::string>{""}
                                                                           : split(contact_angles_, '|');
    const std::size_t n = s.fingers.size();
    const auto per_finger = [&](const char* key, const std::vector<std::string>& values) {
      if (values.size() != 1 && values.size() != n)
        throw SpecError(key, "expected one value for every finger or one per finger (" + std::to_string(n) +
                                 "), '|'-separated, got " + std::to_string(values.size()));
    };
    per_finger("tip_radius", radii);
    per_finger("tip_offset", offsets);
    per_finger("tip_normal", normals);
    per_finger("contact_angles", angles);
    const std::size_t tips = std::max({radii.size(), offsets.size(), normals.size(), angles.size()});
    s.tips.assign(tips, {});
    for (std::size_t f = 0; f < tips; ++f) {
      reachgrasp::urdf_hand::Spec::Tip& tip = s.tips[f];
      const auto of = [&](const std::vector<std::string>& values) { return values[values.size() == 1 ? 0 : f]; };
      const std::vector<double> radius = numbers("tip_radius", of(radii));
      if (radius.size() != 1 || radius[0] < 0.0)
        throw SpecError("tip_radius", "expected a radius >= 0, got '" + of(radii) + "'");
      tip.radius = radius[0];
      const std::vector<double> offset = numbers("tip_offset", of(offsets));
      if (offset.size() != 3) throw SpecError("tip_offset", "expected 'x y z', got '" + of(offsets) + "'");
      tip.offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
      tip.normal = axis("tip_normal", of(normals));
      const std::string& range = of(angles);
      if (words(range).empty()) continue;
      const std::vector<std::string> both = split(range, ',');
      if (both.size() != 2)
        throw SpecError("contact_angles", "expected 'AXIS lower upper, AXIS lower upper', got '" + range + "'");
      tip.contact_angles = true;
      for (std::size_t k = 0; k < 2; ++k) {
        std::vector<std::string> w = words(both[k]);
        if (w.size() != 3 && w.size() != 5)
          throw SpecError("contact_angles", "expected 'AXIS lower upper', got '" + both[k] + "'");
        const std::vector<double> limits = numbers("contact_angles", w[w.size() - 2] + " " + w.back());
        w.resize(w.size() - 2);
        std::string axis_text;
        for (const std::string& word : w) axis_text += word + " ";
        tip.angle_axes[k] = axis("contact_angles", axis_text);
        if (!(limits[0] <= limits[1]))
          throw SpecError("contact_angles", "angle " + std::to_string(k + 1) + ": lower above upper in '" + both[k] + "'");
        tip.angle_limits[k][0] = limits[0] * kDeg;
        tip.angle_limits[k][1] = limits[1] * kDeg;
      }
    }
    s.ignore_collision = words(ignore_collision_);
    if (hull_vertices_ != 0 && hull_vertices_ < 8)
      throw SpecError("hull_vertices", "expected 0 (a mesh's hull whatever its size) or at least 8");
    s.hull_vertices = hull_vertices_;
    if (cylinders_ != "exact" && cylinders_ != "capsule")
      throw SpecError("cylinders", "expected exact or capsule, got '" + cylinders_ + "'");
    s.exact_cylinders = cylinders_ == "exact";
    if (wrist_ != "free") {
      const std::vector<double> pose = numbers("wrist", wrist_);
      if (pose.size() != 6) throw SpecError("wrist", "expected 'free' or 'x y z yaw pitch roll', got '" + wrist_ + "'");
      Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
      w.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
      w.linear() = reachgrasp::euler_zyx(pose[3] * kDeg, pose[4] * kDeg, pose[5] * kDeg);
      s.wrist = w;
    }
    if (!words(couple_).empty())
      for (const std::string& item : split(couple_, ',')) s.couplings.push_back(coupling(item));
    if (!words(postures_).empty())
      for (const std::string& posture : split(postures_, ',')) {
        const std::vector<double> values = numbers("postures", posture);
        s.postures.push_back(Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())));
      }
    return s;
  }

  std::size_t hull_vertices_ = 256;
  std::string cylinders_ = "exact";
  std::string urdf_, fingers_, tip_links_, tip_radius_ = "0", tip_offset_ = "0 0 0", tip_normal_ = "z", contact_angles_,
      ignore_collision_, wrist_ = "free", postures_, couple_;
  double scale_ = 1.0;
  std::optional<reachgrasp::urdf_hand::Model> model_;
};

}  // namespace

REACHGRASP_PLUGIN(hand, urdf, "a hand read from a URDF (urdfdom): any revolute, prismatic and mimic joints; sphere "
                              "fingertips named in [hand]", UrdfHand)
