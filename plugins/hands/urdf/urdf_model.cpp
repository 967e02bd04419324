#include "urdf_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "reachgrasp/did_you_mean.hpp"
#include "reachgrasp/fcl_convex.hpp"
#include "reachgrasp/format.hpp"
#include "reachgrasp/free_wrist.hpp"
#include "reachgrasp/mesh_file.hpp"
#include "spec_error.hpp"

namespace reachgrasp::urdf_hand {

namespace {

namespace fs = std::filesystem;
using Eigen::Index;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// urdfdom reports through console_bridge's one global handler; a parse keeps what it says.
class CapturedLog final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    text_ += (text_.empty() ? "" : "; ") + text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// The files a hand reads: regular files (not a device or a pipe) of bounded size.
constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;
void check_file(const fs::path& file, std::uintmax_t limit, const std::string& what) {
  std::error_code error;
  if (!fs::is_regular_file(file, error)) throw SpecError("urdf", what + ": no such file, or not a regular file");
  if (const std::uintmax_t size = fs::file_size(file, error); error || size > limit)
    throw SpecError("urdf", what + ": more than the " + std::to_string(limit) + " bytes allowed");
}

// The corners of the prism of 32 sides round the z axis whose sides touch a cylinder of
// `radius` and half-length `half` (Spec::exact_cylinders): it holds the cylinder, and
// reaches at most 1 / cos(π / 32) - 1, 0.5 %, of its radius beyond it, between its sides.
Eigen::Matrix3Xd cylinder_prism(double radius, double half) {
  constexpr int kSides = 32;
  Eigen::Matrix3Xd corners(3, 2 * kSides);
  const double outer = radius / std::cos(std::numbers::pi / kSides);
  for (int k = 0; k < kSides; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / kSides;
    corners.col(2 * k) = Vector3d(outer * std::cos(phi), outer * std::sin(phi), -half);
    corners.col(2 * k + 1) = Vector3d(outer * std::cos(phi), outer * std::sin(phi), half);
  }
  return corners;
}

urdf::ModelInterfaceSharedPtr parse(const std::string& file) {
  check_file(file, kMaxUrdfBytes, file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SpecError("urdf", file + ": cannot be read");
  std::stringstream xml;
  xml << in.rdbuf();
  static std::mutex mutex;  // the handler is global
  const std::lock_guard lock(mutex);
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml.str());
  } catch (const std::exception& error) {
    console_bridge::restorePreviousOutputHandler();
    throw SpecError("urdf", file + ": not a valid URDF: " + error.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) throw SpecError("urdf", file + ": not a valid URDF: " + (log.text().empty() ? "urdfdom refused it" : log.text()));
  return model;
}

Eigen::Isometry3d isometry(const urdf::Pose& pose, double scale) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const urdf::Rotation& r = pose.rotation;
  t.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  t.translation() = scale * Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

std::string in_quotes(const std::string& name) { return "'" + name + "'"; }

// Joint j follows joints_[master] (value = multiplier · master's + offset), or master -1.
struct Coupling {
  int master = -1;
  double multiplier = 1.0, offset = 0.0;
  bool from_spec = false;
};

// Every joint's coupling: the URDF's <mimic>s, then the spec's, which replace them (its
// offsets in degrees for a revolute joint). Names that are no joint, fixed joints and
// cycles are refused naming the key and the joint.
std::vector<Coupling> coupling_table(const urdf::ModelInterface& model, const std::vector<Spec::Couple>& couple,
                                     const std::vector<std::string>& names, const std::vector<bool>& fixed,
                                     const std::vector<bool>& angle, const std::string& where) {
  std::map<std::string, int> index;
  for (std::size_t j = 0; j < names.size(); ++j) index[names[j]] = static_cast<int>(j);
  const auto joint_named = [&](const std::string& name, const std::string& key, const std::string& element) {
    const auto found = index.find(name);
    if (found == index.end())
      throw SpecError(key, element + "no such joint " + in_quotes(name) + did_you_mean(name, names));
    if (fixed[static_cast<std::size_t>(found->second)])
      throw SpecError(key, element + "joint " + in_quotes(name) + " is fixed");
    return found->second;
  };
  std::vector<Coupling> table(names.size());
  for (std::size_t j = 0; j < names.size(); ++j)
    if (const auto& mimic = model.joints_.at(names[j])->mimic)
      table[j] = {joint_named(mimic->joint_name, "urdf",
                              where + "joint " + in_quotes(names[j]) + ": <mimic joint=\"" + mimic->joint_name + "\">: "),
                  mimic->multiplier, mimic->offset, false};
  for (const Spec::Couple& c : couple) {
    const std::string element = where + "couple " + in_quotes(c.joint) + ": ";
    const auto j = static_cast<std::size_t>(joint_named(c.joint, "couple", element));
    table[j] = {joint_named(c.master, "couple", element), c.multiplier,
                angle[j] ? c.offset * std::numbers::pi / 180.0 : c.offset, true};
  }
  for (std::size_t j = 0; j < names.size(); ++j) {
    std::set<int> seen = {static_cast<int>(j)};
    for (int k = table[j].master; k >= 0; k = table[static_cast<std::size_t>(k)].master)
      if (!seen.insert(k).second)
        throw SpecError(table[j].from_spec ? "couple" : "urdf",
                        where + "joint " + in_quotes(names[j]) + ": its couplings form a cycle");
  }
  return table;
}


// The vertices (3 x N, in the mesh file's units) of a collision mesh, named as the URDF
// names it (relative to the URDF's directory); throws SpecError naming `element`.
Eigen::Matrix3Xd read_mesh(const std::string& name, const fs::path& directory, const std::string& element) {
  if (name.rfind("package://", 0) == 0)
    throw SpecError("urdf", element + ": mesh '" + name +
                                "': package:// names are not resolved; give the file relative to the URDF");
  const std::string prefix = "file://";
  const fs::path file = name.rfind(prefix, 0) == 0 ? fs::path(name.substr(prefix.size())) : directory / name;
  try {
    return read_mesh_file(file).vertices;
  } catch (const std::runtime_error& error) {
    throw SpecError("urdf", element + ": collision mesh '" + name + "': " + error.what());
  }
}

}  // namespace

Model::Model(const Spec& spec)
    : file_(spec.urdf),
      finger_names_(spec.fingers),
      fixed_wrist_(spec.wrist),
      contact_angles_(std::any_of(spec.tips.begin(), spec.tips.end(), [](const Spec::Tip& t) { return t.contact_angles; })),
      scale_(spec.scale) {
  const double scale = spec.scale;
  const urdf::ModelInterfaceSharedPtr model = parse(file_);
  const std::string where = file_ + ": ";

  // Every joint's limits, whether or not a finger uses it.
  for (const auto& [name, joint] : model->joints_)
    if (joint->limits && joint->type != urdf::Joint::CONTINUOUS && joint->limits->lower > joint->limits->upper)
      throw SpecError("urdf", where + "joint " + in_quotes(name) + ": <limit lower=\"" +
                                  std::to_string(joint->limits->lower) + "\" upper=\"" +
                                  std::to_string(joint->limits->upper) + "\">: lower is above upper");

  // The tree, parents before children.
  std::map<std::string, int> link_index;
  std::vector<urdf::LinkConstSharedPtr> stack = {model->getRoot()};
  std::vector<urdf::LinkConstSharedPtr> urdf_links;
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(links_.size());
    link_index[link->name] = index;
    Link out;
    out.name = link->name;
    if (const urdf::JointConstSharedPtr& parent = link->parent_joint) {
      Joint joint;
      joint.name = parent->name;
      joint.parent = link_index.at(parent->parent_link_name);
      joint.child = index;
      joint.origin = isometry(parent->parent_to_joint_origin_transform, scale);
      joint.axis = Vector3d(parent->axis.x, parent->axis.y, parent->axis.z);
      switch (parent->type) {
        case urdf::Joint::FIXED: joint.type = JointType::fixed; break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: joint.type = JointType::revolute; break;
        case urdf::Joint::PRISMATIC: joint.type = JointType::prismatic; break;
        default:
          throw SpecError("urdf", where + "joint " + in_quotes(parent->name) +
                                      ": type not supported (revolute, continuous, prismatic and fixed are)");
      }
      const bool bounded = parent->type != urdf::Joint::CONTINUOUS && parent->limits;
      joint.lower = bounded ? parent->limits->lower : -std::numeric_limits<double>::infinity();
      joint.upper = bounded ? parent->limits->upper : std::numeric_limits<double>::infinity();
      if (parent->limits && parent->limits->effort > 0.0) joint.effort = parent->limits->effort;
      if (joint.type != JointType::fixed) {
        if (!(joint.axis.norm() > 1e-12) || !joint.axis.allFinite())
          throw SpecError("urdf", where + "joint " + in_quotes(parent->name) + ": <axis> is zero");
        joint.axis.normalize();
      }
      out.parent_joint = static_cast<int>(joints_.size());
      out.movable = links_[static_cast<std::size_t>(joint.parent)].movable;
      if (joint.type != JointType::fixed) out.movable.push_back(out.parent_joint);
      joints_.push_back(std::move(joint));
    }
    links_.push_back(std::move(out));
    urdf_links.push_back(link);
    // Children in reverse, so that they come out in the file's (urdfdom's) order.
    for (auto child = link->child_links.rbegin(); child != link->child_links.rend(); ++child) stack.push_back(*child);
  }

  std::vector<std::string> link_names;  // for suggestions
  for (const Link& link : links_) link_names.push_back(link.name);
  // Fingers: their tip links and spheres.
  if (spec.fingers.empty() || spec.fingers.size() != spec.tip_links.size())
    throw SpecError("tip_links", "expected one tip link per finger (" + std::to_string(spec.fingers.size()) +
                                     " fingers, " + std::to_string(spec.tip_links.size()) + " tip links)");
  std::set<int> tips, tip_sphere_link;
  for (std::size_t f = 0; f < spec.fingers.size(); ++f) {
    const std::string& tip = spec.tip_links[f];
    const auto found = link_index.find(tip);
    if (found == link_index.end())
      throw SpecError("tip_links", "finger " + in_quotes(spec.fingers[f]) + ": tip link " + in_quotes(tip) + ": " + file_ +
                                       " has no such link" + did_you_mean(tip, link_names));
    if (!tips.insert(found->second).second)
      throw SpecError("tip_links", "finger " + in_quotes(spec.fingers[f]) + ": tip link " + in_quotes(tip) +
                                       " is another finger's tip too");
    if (links_[static_cast<std::size_t>(found->second)].movable.empty())
      throw SpecError("tip_links", "finger " + in_quotes(spec.fingers[f]) + ": tip link " + in_quotes(tip) +
                                       ": no movable joint between the root link " + in_quotes(links_[0].name) +
                                       " and it (the chain does not reach the tip)");
    if (spec.tips.size() != 1 && spec.tips.size() != spec.fingers.size())
      throw SpecError("tip_offset", "expected one fingertip for every finger or one per finger (" +
                                        std::to_string(spec.fingers.size()) + "), got " + std::to_string(spec.tips.size()));
    Fingertip fingertip;
    fingertip.link = found->second;
    fingertip.tip = spec.tips[spec.tips.size() == 1 ? 0 : f];
    if (fingertip.tip.radius <= 0.0) tip_sphere_link.insert(found->second);
    if (fingertip.tip.radius > 0.0) {
      fingertip.centre = scale * fingertip.tip.offset;
      fingertip.radius = scale * fingertip.tip.radius;
    } else {
      const urdf::LinkConstSharedPtr& link = urdf_links[static_cast<std::size_t>(found->second)];
      int spheres = 0;
      for (const urdf::CollisionSharedPtr& collision : link->collision_array)
        if (collision && collision->geometry && collision->geometry->type == urdf::Geometry::SPHERE) {
          ++spheres;
          fingertip.centre = isometry(collision->origin, scale).translation();
          fingertip.radius = scale * static_cast<const urdf::Sphere&>(*collision->geometry).radius;
        }
      if (spheres != 1)
        throw SpecError("tip_radius", "finger " + in_quotes(spec.fingers[f]) + ": tip link " + in_quotes(tip) + " has " +
                                          std::to_string(spheres) +
                                          " collision spheres; give tip_radius (and tip_offset) for its fingertip");
      if (!(fingertip.radius > 0.0))
        throw SpecError("urdf", where + "link " + in_quotes(tip) + ": its collision sphere has radius 0");
    }
    fingers_.push_back(fingertip);
  }

  assign_variables(*model, spec, where);

  // Collision bodies. A link belongs to the finger whose chain alone holds it (else, as
  // its parent; the root and links shared by several chains are the palm). Per finger,
  // its links' bodies from the root outwards (the tip link's too, but the collision
  // sphere that is its fingertip), its fingertip sphere last; then the palm's. Links in
  // ignore_collision have none.
  std::vector<int> finger_of(links_.size(), -1);
  {
    std::vector<std::set<int>> holders(links_.size());
    for (std::size_t f = 0; f < fingers_.size(); ++f)
      for (int l = fingers_[f].link; l >= 0;) {
        holders[static_cast<std::size_t>(l)].insert(static_cast<int>(f));
        const int pj = links_[static_cast<std::size_t>(l)].parent_joint;
        l = pj < 0 ? -1 : joints_[static_cast<std::size_t>(pj)].parent;
      }
    for (std::size_t l = 1; l < links_.size(); ++l) {
      const auto& h = holders[l];
      if (h.size() == 1) finger_of[l] = *h.begin();
      else if (h.empty()) finger_of[l] = finger_of[static_cast<std::size_t>(joints_[static_cast<std::size_t>(links_[l].parent_joint)].parent)];
    }
  }
  // A link's name leaves out all its collision elements, "LINK:k" its k-th (from 1).
  std::set<std::string> ignored;
  for (const std::string& name : spec.ignore_collision) {
    const std::string link_name = name.substr(0, name.find(':'));
    const auto found = link_index.find(link_name);
    if (found == link_index.end())
      throw SpecError("ignore_collision", "link " + in_quotes(link_name) + ": " + file_ + " has no such link" +
                                              did_you_mean(link_name, link_names));
    if (link_name != name) {
      const std::string number = name.substr(link_name.size() + 1);
      const std::size_t count = urdf_links[static_cast<std::size_t>(found->second)]->collision_array.size();
      if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos || number.size() > 6 ||
          std::stoul(number) < 1 || std::stoul(number) > count)
        throw SpecError("ignore_collision", in_quotes(name) + ": link " + in_quotes(link_name) + " has " +
                                                std::to_string(count) + " <collision> elements (numbered from 1)");
    }
    ignored.insert(name);
  }
  const auto add_bodies_of = [&](std::size_t l, int finger) {
    const urdf::LinkConstSharedPtr& link = urdf_links[l];
    if (ignored.count(link->name)) return;
    int number = 0;
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      ++number;
      if (!collision || !collision->geometry || ignored.count(link->name + ":" + std::to_string(number))) continue;
      // The tip link's sphere that is the fingertip body is not a body twice.
      if (tip_sphere_link.count(static_cast<int>(l)) && collision->geometry->type == urdf::Geometry::SPHERE) continue;
      const Eigen::Isometry3d origin = isometry(collision->origin, scale);
      const std::string element = where + "link " + in_quotes(link->name) + ", <collision> " + std::to_string(number);
      CollisionBody spec_body;
      spec_body.name = link->name + (link->collision_array.size() > 1 ? "#" + std::to_string(number) : "");
      spec_body.finger = finger;
      Body body;
      body.link = static_cast<int>(l);
      body.rotation = origin.linear();
      switch (collision->geometry->type) {
        case urdf::Geometry::SPHERE:
          spec_body.shape = BodyShape::sphere;
          spec_body.radius = scale * static_cast<const urdf::Sphere&>(*collision->geometry).radius;
          body.a = body.b = origin.translation();
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision->geometry);
          const double radius = scale * cylinder.radius, half = 0.5 * scale * cylinder.length;
          if (!spec.exact_cylinders) {  // the capsule over its axis: it holds the cylinder, and half-spheres beyond
            spec_body.shape = BodyShape::capsule;
            spec_body.radius = radius;
            body.a = origin * Vector3d(0.0, 0.0, -half);
            body.b = origin * Vector3d(0.0, 0.0, half);
            break;
          }
          spec_body.shape = BodyShape::convex;
          try {
            spec_body.convex = FclConvexBody::hull_of(cylinder_prism(radius, half));
          } catch (const std::invalid_argument& error) {
            throw SpecError("urdf", element + ": a cylinder that bounds no solid (" + error.what() + ")");
          }
          body.a = body.b = origin.translation();
          break;
        }
        case urdf::Geometry::BOX: {
          const urdf::Vector3& dim = static_cast<const urdf::Box&>(*collision->geometry).dim;
          spec_body.shape = BodyShape::box;
          spec_body.half_extents = 0.5 * scale * Vector3d(dim.x, dim.y, dim.z);
          body.a = body.b = origin.translation();
          break;
        }
        case urdf::Geometry::MESH: {
          // A mesh is taken as its convex hull, in the collision frame: exact for a convex
          // mesh, and for any other it holds the mesh.
          const auto& mesh = static_cast<const urdf::Mesh&>(*collision->geometry);
          const Eigen::Matrix3Xd vertices =
              read_mesh(mesh.filename, fs::path(file_).parent_path(), element).array().colwise() *
              (scale * Eigen::Array3d(mesh.scale.x, mesh.scale.y, mesh.scale.z));
          spec_body.shape = BodyShape::convex;
          try {
            std::size_t hull_vertices = 0;
            spec_body.convex = spec.hull_vertices
                                   ? FclConvexBody::holding_polytope_of(vertices, spec.hull_vertices, &hull_vertices)
                                   : FclConvexBody::hull_of(vertices);
            if (spec.hull_vertices && hull_vertices > spec.hull_vertices)
              held_.push_back("link " + in_quotes(link->name) + ", <collision> " + std::to_string(number) +
                              ": its mesh's hull of " + std::to_string(hull_vertices) +
                              " vertices is held by a polytope of " +
                              std::to_string(spec_body.convex->vertices().size()) + " (hull_vertices)");
          } catch (const std::invalid_argument& error) {
            throw SpecError("urdf", element + ": collision mesh '" + mesh.filename + "' bounds no solid (" +
                                        error.what() + ")");
          }
          body.a = body.b = origin.translation();
          break;
        }
        default: throw SpecError("urdf", element + ": unknown geometry");
      }
      body_specs_.push_back(std::move(spec_body));
      bodies_.push_back(body);
    }
  };
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    for (std::size_t l = 0; l < links_.size(); ++l)
      if (finger_of[l] == static_cast<int>(f)) add_bodies_of(l, static_cast<int>(f));
    CollisionBody tip;
    tip.name = spec.fingers[f] + "_tip";
    tip.shape = BodyShape::sphere;
    tip.finger = static_cast<int>(f);
    tip.fingertip = true;
    tip.radius = fingers_[f].radius;
    body_specs_.push_back(tip);
    bodies_.push_back({fingers_[f].link, fingers_[f].centre, fingers_[f].centre, Matrix3d::Identity()});
  }
  for (std::size_t l = 0; l < links_.size(); ++l)
    if (finger_of[l] < 0) add_bodies_of(l, -1);

  // Postures: the spec's, or mid-range and fractions of every range.
  postures_ = spec.postures;
  for (std::size_t p = 0; p < postures_.size(); ++p) {
    const std::string which = "posture " + std::to_string(p + 1);
    if (postures_[p].size() != static_cast<Index>(joint_count_))
      throw SpecError("postures", which + ": expected " + std::to_string(joint_count_) + " joint values, got " +
                                      std::to_string(postures_[p].size()));
    for (Index j = 0; j < postures_[p].size(); ++j) {
      if (variable_is_angle_[static_cast<std::size_t>(j)]) postures_[p][j] *= std::numbers::pi / 180.0;
      if (!(postures_[p][j] >= joint_lower_[j] && postures_[p][j] <= joint_upper_[j]))
        throw SpecError("postures", which + ": joint " + in_quotes(variable_names_[static_cast<std::size_t>(j)]) +
                                        " outside its limits");
    }
  }
  if (postures_.empty()) derive_postures();
}

// The variables (VARIABLE LAYOUT): the wrist, then the independent joints in the order the
// chains meet them, then the contact angles; joints' couplings, frozen joints and bounds,
// and whether each joint variable is an angle (postures give those in degrees).
void Model::assign_variables(const urdf::ModelInterface& model, const Spec& spec, const std::string& where) {
  // Variables: the wrist, then the independent joints in the order the chains meet
  // them, then the contact angles. A coupled joint (the URDF's <mimic>, or the spec's
  // couplings, which take precedence) follows its master, through chains of couplings.
  wrist_count_ = fixed_wrist_ ? 0 : 6;
  std::vector<Coupling> couplings;
  {
    std::vector<std::string> names;
    std::vector<bool> fixed, angle;
    for (const Joint& joint : joints_) {
      names.push_back(joint.name);
      fixed.push_back(joint.type == JointType::fixed);
      angle.push_back(joint.type == JointType::revolute);
    }
    couplings = coupling_table(model, spec.couplings, names, fixed, angle, where);
  }
  std::vector<double> lower, upper;
  const auto variable_of = [&](int master) {
    Joint& joint = joints_[static_cast<std::size_t>(master)];
    if (joint.variable < 0) {
      joint.variable = static_cast<int>(wrist_count_ + variable_names_.size());
      variable_names_.push_back(joint.name);
      variable_is_angle_.push_back(joint.type == JointType::revolute);
      lower.push_back(joint.lower);
      upper.push_back(joint.upper);
    }
    return joint.variable;
  };
  // Joint j driven by its master's variable (value = multiplier · q + offset).
  const auto drive = [&](std::size_t j) {
    Joint& joint = joints_[j];
    double multiplier = 1.0, offset = 0.0;
    int current = static_cast<int>(j);
    for (const Coupling* c = &couplings[j]; c->master >= 0; c = &couplings[static_cast<std::size_t>(current)]) {
      offset += multiplier * c->offset;
      multiplier *= c->multiplier;
      current = c->master;
    }
    const int variable = variable_of(current);
    if (current != static_cast<int>(j)) {
      joint.variable = variable;
      joint.multiplier = multiplier;
      joint.offset = offset;
      coupled_.push_back(j);
    }
  };
  for (const Fingertip& finger : fingers_)
    for (const int j : links_[static_cast<std::size_t>(finger.link)].movable)
      if (joints_[static_cast<std::size_t>(j)].variable < 0) drive(static_cast<std::size_t>(j));
  // Joints on no finger's chain: coupled to a variable, they follow it; else they are
  // frozen at 0, or the limit nearest it, and become part of the link they hang from.
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    Joint& joint = joints_[j];
    if (joint.type == JointType::fixed || joint.variable >= 0) continue;
    int master = static_cast<int>(j);
    while (couplings[static_cast<std::size_t>(master)].master >= 0) master = couplings[static_cast<std::size_t>(master)].master;
    if (master != static_cast<int>(j) && joints_[static_cast<std::size_t>(master)].variable >= 0) {
      drive(j);
      continue;
    }
    const double value = std::clamp(0.0, joint.lower, joint.upper);
    frozen_.emplace_back(joint.name, value);
    joint.origin = joint.origin * (joint.type == JointType::revolute
                                       ? Eigen::Isometry3d(Eigen::AngleAxisd(value, joint.axis))
                                       : Eigen::Isometry3d(Eigen::Translation3d(spec.scale * value * joint.axis)));
    joint.type = JointType::fixed;
  }
  for (Link& link : links_)
    std::erase_if(link.movable, [&](int j) { return joints_[static_cast<std::size_t>(j)].type == JointType::fixed; });
  // A coupled joint's own limits bound its master's variable: every joint within its
  // limits whatever the solver does within the variables' bounds.
  for (const std::size_t j : coupled_) {
    const Joint& joint = joints_[j];
    const double low = joint.lower, high = joint.upper;
    const auto v = static_cast<std::size_t>(joint.variable) - wrist_count_;
    if (joint.multiplier != 0.0) {
      double a = (low - joint.offset) / joint.multiplier, b = (high - joint.offset) / joint.multiplier;
      if (a > b) std::swap(a, b);
      lower[v] = std::max(lower[v], a);
      upper[v] = std::min(upper[v], b);
    }
    if (!(lower[v] <= upper[v]) || (joint.multiplier == 0.0 && !(joint.offset >= low && joint.offset <= high)))
      throw SpecError(couplings[j].from_spec ? "couple" : "urdf",
                      where + "joint " + in_quotes(joint.name) + " follows " + in_quotes(variable_names_[v]) +
                          ": no value of it keeps both within their limits");
  }
  joint_count_ = variable_names_.size();
  joint_lower_ = Eigen::Map<const Eigen::VectorXd>(lower.data(), static_cast<Index>(lower.size()));
  joint_upper_ = Eigen::Map<const Eigen::VectorXd>(upper.data(), static_cast<Index>(upper.size()));
  variable_count_ = wrist_count_ + joint_count_ + (contact_angles_ ? 2 * fingers_.size() : 0);
}

Articulation Model::articulation() const {
  Articulation tree;
  for (std::size_t v = 0; v < wrist_count_; ++v) tree.wrist_variables.push_back(v);
  for (std::size_t v = wrist_count_ + joint_count_; v < variable_count_; ++v) tree.wrist_variables.push_back(v);
  for (const Link& from : links_) {
    ArticulatedLink link;
    link.name = from.name;
    if (from.parent_joint >= 0) {
      const Joint& joint = joints_[static_cast<std::size_t>(from.parent_joint)];
      link.parent = joint.parent;
      link.origin = joint.origin;
      if (joint.type != JointType::fixed) {
        ArticulatedJoint out;
        out.name = joint.name;
        out.type = joint.type == JointType::revolute ? ArticulatedJoint::Type::revolute
                                                     : ArticulatedJoint::Type::prismatic;
        out.axis = joint.axis;
        out.unit = joint.type == JointType::revolute ? 1.0 : scale_;
        out.lower = joint.lower;
        out.upper = joint.upper;
        out.effort = joint.effort;
        out.variable = static_cast<std::size_t>(joint.variable);
        out.multiplier = joint.multiplier;
        out.offset = joint.offset;
        out.actuated = std::find(coupled_.begin(), coupled_.end(),
                                 static_cast<std::size_t>(from.parent_joint)) == coupled_.end();
        link.joint = static_cast<int>(tree.joints.size());
        tree.joints.push_back(std::move(out));
      }
    }
    tree.links.push_back(std::move(link));
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    ArticulatedLink& link = tree.links[static_cast<std::size_t>(bodies_[b].link)];
    link.bodies.push_back(b);
    link.body_a.push_back(bodies_[b].a);
    link.body_b.push_back(bodies_[b].b);
    link.body_rotation.push_back(bodies_[b].rotation);
  }
  return tree;
}

std::vector<std::string> Model::variable_names() const {
  std::vector<std::string> names;
  if (wrist_count_) names.assign(std::begin(kFreeWristVariableNames), std::end(kFreeWristVariableNames));
  for (std::size_t v = 0; v < joint_count_; ++v)
    names.push_back(variable_names_[v] + (variable_is_angle_[v] ? " (rad)" : " (URDF units)"));
  if (contact_angles_)
    for (const std::string& finger : finger_names_)
      for (const char* k : {" 1", " 2"}) names.push_back(finger + " contact angle" + k + " (rad)");
  return names;
}

std::vector<std::string> Model::notes() const {
  const auto vector_text = [](const Vector3d& v) {
    std::ostringstream out;
    out << "(" << v.x() + 0.0 << " " << v.y() + 0.0 << " " << v.z() + 0.0 << ")";  // + 0: no "-0"
    return out.str();
  };
  const auto degrees = [](double rad) {
    return std::to_string(static_cast<long>(std::lround(rad * 180.0 / std::numbers::pi)));
  };
  std::vector<std::string> notes;
  notes.push_back(file_ + ": " + std::to_string(links_.size()) + " links, " + std::to_string(joint_count_) +
                  " joint variables" + (wrist_count_ ? ", a free wrist" : ", the wrist fixed") +
                  "; lengths below in object units (" + format_number(scale_) + " per URDF unit)");
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    const Fingertip& tip = fingers_[f];
    std::string note = "finger " + finger_names_[f] + ": tip link " +
                       in_quotes(links_[static_cast<std::size_t>(tip.link)].name) + ", its fingertip a sphere of radius " +
                       format_number(tip.radius) + " centred at " + vector_text(tip.centre) +
                       " in the link's frame, the contact along " + vector_text(tip.tip.normal);
    if (tip.tip.contact_angles)
      for (int k = 0; k < 2; ++k)
        note += std::string(k ? " and" : ", turned") + " about " + vector_text(tip.tip.angle_axes[k]) + " by [" +
                degrees(tip.tip.angle_limits[k][0]) + ", " + degrees(tip.tip.angle_limits[k][1]) + "] degrees";
    else
      note += ", no contact angles";
    notes.push_back(note);
  }
  for (const std::size_t j : coupled_) {
    const Joint& joint = joints_[j];
    const std::string& master = variable_names_[static_cast<std::size_t>(joint.variable) - wrist_count_];
    notes.push_back("coupled: " + joint.name + " = " + format_number(joint.multiplier) + " * " + master + " + " +
                    format_number(joint.offset) + (joint.type == JointType::revolute ? " rad" : " URDF units"));
  }
  notes.insert(notes.end(), held_.begin(), held_.end());
  for (const auto& [name, value] : frozen_)
    notes.push_back("frozen: " + name + " at " + format_number(value) + " (on no used finger's chain)");
  return notes;
}

// Mid-range, then the 15 configurations farthest apart (each the farthest, in range-
// normalised joint space, from those chosen) among 256 drawn uniformly within the ranges
// with a fixed seed: starts that cover the joint space, the same for every run.
void Model::derive_postures() {
  const auto n = static_cast<Index>(joint_count_);
  Eigen::VectorXd low(n), span(n);
  for (Index j = 0; j < n; ++j) {
    const bool bounded = std::isfinite(joint_lower_[j]) && std::isfinite(joint_upper_[j]);
    low[j] = bounded ? joint_lower_[j] : -std::numbers::pi;
    span[j] = bounded ? joint_upper_[j] - joint_lower_[j] : 2.0 * std::numbers::pi;
  }
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> candidates(256, Eigen::VectorXd(n));  // range fractions
  for (Eigen::VectorXd& c : candidates)
    for (Index j = 0; j < n; ++j) c[j] = unit(random);
  std::vector<Eigen::VectorXd> chosen = {Eigen::VectorXd::Constant(n, 0.5)};
  std::vector<double> nearest(candidates.size(), std::numeric_limits<double>::infinity());
  while (chosen.size() < 16) {
    std::size_t farthest = 0;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      nearest[c] = std::min(nearest[c], (candidates[c] - chosen.back()).squaredNorm());
      if (nearest[c] > nearest[farthest]) farthest = c;
    }
    chosen.push_back(candidates[farthest]);
  }
  for (const Eigen::VectorXd& fraction : chosen) postures_.push_back(low + span.cwiseProduct(fraction));
}

void Model::variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const double inf = std::numeric_limits<double>::infinity();
  lower.setConstant(static_cast<Index>(variable_count_), -inf);
  upper.setConstant(static_cast<Index>(variable_count_), inf);
  const auto w = static_cast<Index>(wrist_count_), n = static_cast<Index>(joint_count_);
  lower.segment(w, n) = joint_lower_;
  upper.segment(w, n) = joint_upper_;
  if (contact_angles_)
    for (Index f = 0; f < static_cast<Index>(fingers_.size()); ++f)
      for (Index k = 0; k < 2; ++k) {
        lower[w + n + 2 * f + k] = fingers_[static_cast<std::size_t>(f)].tip.angle_limits[k][0];
        upper[w + n + 2 * f + k] = fingers_[static_cast<std::size_t>(f)].tip.angle_limits[k][1];
      }
}

void Model::compute_frames(const Eigen::VectorXd& q, Frames& frames) const {
  if (q.size() != static_cast<Index>(variable_count_))
    throw std::invalid_argument("urdf: expected " + std::to_string(variable_count_) + " variables, got " +
                                std::to_string(q.size()));
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  if (fixed_wrist_) {
    root = *fixed_wrist_;
  } else {
    root.linear() = euler_zyx(q[3], q[4], q[5]);
    root.translation() = q.head<3>();
    frames.wrist_axes = euler_zyx_axes(q[3], q[4]);
  }
  frames.wrist_rotation = root.linear();
  frames.wrist_translation = root.translation();
  frames.links.resize(links_.size());
  frames.axes.resize(joints_.size());
  frames.points.resize(joints_.size());
  frames.links[0] = root;
  for (std::size_t l = 1; l < links_.size(); ++l) {
    const auto j = static_cast<std::size_t>(links_[l].parent_joint);
    const Joint& joint = joints_[j];
    const Eigen::Isometry3d at = frames.links[static_cast<std::size_t>(joint.parent)] * joint.origin;
    frames.axes[j] = at.linear() * joint.axis;
    frames.points[j] = at.translation();
    if (joint.type == JointType::fixed) {
      frames.links[l] = at;
      continue;
    }
    const double value = joint.multiplier * q[joint.variable] + joint.offset;
    if (joint.type == JointType::revolute) {
      frames.links[l] = at * Eigen::AngleAxisd(value, joint.axis);
    } else {
      frames.links[l] = at * Eigen::Translation3d(scale_ * value * joint.axis);
    }
  }
}

template <class Rows>
void Model::add_point_jacobian(const Frames& frames, int link, const Vector3d& x, Rows&& rows) const {
  if (!fixed_wrist_) {
    rows.template leftCols<3>() += Matrix3d::Identity();
    for (Index k = 0; k < 3; ++k) rows.col(3 + k) += frames.wrist_axes.w[k].cross(x - frames.wrist_translation);
  }
  for (const int j : links_[static_cast<std::size_t>(link)].movable) {
    const Joint& joint = joints_[static_cast<std::size_t>(j)];
    const Vector3d& u = frames.axes[static_cast<std::size_t>(j)];
    if (joint.type == JointType::revolute)
      rows.col(joint.variable) += joint.multiplier * u.cross(x - frames.points[static_cast<std::size_t>(j)]);
    else
      rows.col(joint.variable) += joint.multiplier * scale_ * u;
  }
}

template <class Rows>
void Model::add_angular_jacobian(const Frames& frames, int link, Rows&& rows) const {
  if (!fixed_wrist_)
    for (Index k = 0; k < 3; ++k) rows.col(3 + k) += frames.wrist_axes.w[k];
  for (const int j : links_[static_cast<std::size_t>(link)].movable) {
    const Joint& joint = joints_[static_cast<std::size_t>(j)];
    if (joint.type == JointType::revolute)
      rows.col(joint.variable) += joint.multiplier * frames.axes[static_cast<std::size_t>(j)];
  }
}

void Model::contact_direction(const Spec::Tip& tip, double a, double b, Vector3d& u, Vector3d* du_da,
                              Vector3d* du_db) {
  const Eigen::AngleAxisd first(a, tip.angle_axes[0]), second(b, tip.angle_axes[1]);
  const Vector3d inner = second * tip.normal;
  u = first * inner;
  if (du_da) *du_da = tip.angle_axes[0].cross(u);
  if (du_db) *du_db = first * tip.angle_axes[1].cross(inner);
}

void Model::forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out, bool with_jacobian) const {
  Frames frames;
  compute_frames(q, frames);
  fingertips(q, frames, out, with_jacobian);
}

void Model::fingertips(const Eigen::VectorXd& q, const Frames& frames, FingertipKinematics& out,
                       bool with_jacobian) const {
  const auto n = static_cast<Index>(fingers_.size());
  const auto m = static_cast<Index>(variable_count_);
  out.positions.resize(3, n);
  out.normals.resize(3, n);
  if (with_jacobian) {
    out.position_jacobian.setZero(3 * n, m);
    out.normal_jacobian.setZero(3 * n, m);
  }
  const Index first_angle = static_cast<Index>(wrist_count_ + joint_count_);
  Eigen::Matrix3Xd angular;  // a tip link's angular velocity per unit of each variable
  for (Index f = 0; f < n; ++f) {
    const Fingertip& tip = fingers_[static_cast<std::size_t>(f)];
    const Eigen::Isometry3d& frame = frames.links[static_cast<std::size_t>(tip.link)];
    Vector3d u, du_da, du_db;
    if (contact_angles_)
      contact_direction(tip.tip, q[first_angle + 2 * f], q[first_angle + 2 * f + 1], u, &du_da, &du_db);
    else
      u = tip.tip.normal;
    const Vector3d normal = frame.linear() * u;
    const Vector3d contact = frame * tip.centre + tip.radius * normal;
    out.positions.col(f) = contact;
    out.normals.col(f) = normal;
    if (!with_jacobian) continue;
    auto jp = out.position_jacobian.middleRows<3>(3 * f);
    auto jn = out.normal_jacobian.middleRows<3>(3 * f);
    add_point_jacobian(frames, tip.link, contact, jp);
    // The normal turns with the link: d n = ω × n, ω the link's angular velocity.
    angular.setZero(3, m);
    add_angular_jacobian(frames, tip.link, angular);
    for (Index k = 0; k < m; ++k) jn.col(k) = angular.col(k).cross(normal);
    if (contact_angles_) {
      jn.col(first_angle + 2 * f) = frame.linear() * du_da;
      jn.col(first_angle + 2 * f + 1) = frame.linear() * du_db;
      jp.col(first_angle + 2 * f) = tip.radius * jn.col(first_angle + 2 * f);
      jp.col(first_angle + 2 * f + 1) = tip.radius * jn.col(first_angle + 2 * f + 1);
    }
  }
}

void Model::body_poses(const Eigen::VectorXd& q, BodyPoses& out, bool with_jacobian) const {
  Frames frames;
  compute_frames(q, frames);
  bodies(frames, out, with_jacobian);
}

void Model::bodies(const Frames& frames, BodyPoses& out, bool with_jacobian) const {
  out.poses.resize(bodies_.size());
  if (with_jacobian) out.jacobian.setZero(6 * static_cast<Index>(bodies_.size()), static_cast<Index>(variable_count_));
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const Body& body = bodies_[k];
    const Eigen::Isometry3d& frame = frames.links[static_cast<std::size_t>(body.link)];
    BodyPose& pose = out.poses[k];
    pose.a = frame * body.a;
    pose.b = frame * body.b;
    pose.rotation = frame.linear() * body.rotation;
    if (!with_jacobian) continue;
    add_point_jacobian(frames, body.link, pose.a, out.jacobian.middleRows<3>(6 * static_cast<Index>(k)));
    add_angular_jacobian(frames, body.link, out.jacobian.middleRows<3>(6 * static_cast<Index>(k) + 3));
  }
}

HandConfiguration Model::describe(const Eigen::VectorXd& q) const {
  Frames frames;
  compute_frames(q, frames);
  FingertipKinematics kinematics;
  fingertips(q, frames, kinematics, false);
  HandConfiguration hand;
  hand.joint_names = variable_names_;
  hand.joints.assign(q.data() + wrist_count_, q.data() + wrist_count_ + joint_count_);
  for (const std::size_t j : coupled_) {
    const Joint& joint = joints_[j];
    hand.coupled_joint_names.push_back(joint.name);
    hand.coupled_joints.push_back(joint.multiplier * q[joint.variable] + joint.offset);
  }
  hand.wrist = frames.links[0].matrix();
  std::vector<double> centres;
  std::vector<Vector3d> palm = {frames.wrist_translation};
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    hand.fingertips.push_back(kinematics.positions.col(static_cast<Index>(f)));
    const Vector3d centre = frames.links[static_cast<std::size_t>(fingers_[f].link)] * fingers_[f].centre;
    centres.insert(centres.end(), centre.data(), centre.data() + 3);
    std::vector<Vector3d> polyline = {frames.wrist_translation};
    for (const int j : links_[static_cast<std::size_t>(fingers_[f].link)].movable)
      if (polyline.back() != frames.points[static_cast<std::size_t>(j)]) polyline.push_back(frames.points[static_cast<std::size_t>(j)]);
    polyline.push_back(centre);
    palm.push_back(polyline[1]);
    hand.links.push_back(std::move(polyline));
  }
  palm.push_back(frames.wrist_translation);
  hand.links.push_back(std::move(palm));
  if (contact_angles_)
    hand.extras.push_back({"tip_angles", std::vector<double>(q.data() + wrist_count_ + joint_count_,
                                                                 q.data() + variable_count_)});
  hand.extras.push_back({"sphere_centres", std::move(centres)});
  hand.bodies = body_specs_;
  BodyPoses poses;
  bodies(frames, poses, false);
  hand.body_poses = std::move(poses.poses);
  return hand;
}

Eigen::VectorXd Model::with_joints(const Eigen::VectorXd& joints) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Index>(variable_count_));
  q.segment(static_cast<Index>(wrist_count_), static_cast<Index>(joint_count_)) = joints;
  if (contact_angles_)
    for (Index f = 0; f < static_cast<Index>(fingers_.size()); ++f)
      for (Index k = 0; k < 2; ++k)
        q[static_cast<Index>(wrist_count_ + joint_count_) + 2 * f + k] =
            std::clamp(0.0, fingers_[static_cast<std::size_t>(f)].tip.angle_limits[k][0],
                       fingers_[static_cast<std::size_t>(f)].tip.angle_limits[k][1]);
  return q;
}

std::vector<Eigen::VectorXd> Model::starting_postures(const ContactTargets& targets) const {
  const auto n = static_cast<Index>(fingers_.size());
  if (targets.points.cols() != n) throw std::invalid_argument("urdf: expected " + std::to_string(n) + " contact targets");
  // Each posture's contact points and sphere centres (root frame, or object frame with a
  // fixed wrist) against the targets and the second targets p − r n.
  Eigen::Matrix3Xd goal(3, 2 * n);
  for (Index f = 0; f < n; ++f) {
    goal.col(f) = targets.points.col(f);
    goal.col(n + f) = targets.points.col(f) - fingers_[static_cast<std::size_t>(f)].radius * targets.normals.col(f);
  }
  std::vector<std::pair<double, Eigen::VectorXd>> fitted;
  FingertipKinematics kinematics;
  for (const Eigen::VectorXd& joints : postures_) {
    Eigen::VectorXd q = with_joints(joints);
    forward_kinematics(q, kinematics, false);
    Eigen::Matrix3Xd points(3, 2 * n);
    points.leftCols(n) = kinematics.positions;
    for (Index f = 0; f < n; ++f)
      points.col(n + f) = kinematics.positions.col(f) -
                          fingers_[static_cast<std::size_t>(f)].radius * kinematics.normals.col(f);
    double residual = 0.0;
    if (fixed_wrist_) {
      residual = (points - goal).squaredNorm();
    } else {
      const Eigen::Matrix4d fit = Eigen::umeyama(points, goal, false);
      q.head<3>() = fit.topRightCorner<3, 1>();
      q.segment<3>(3) = euler_zyx_of(fit.topLeftCorner<3, 3>());
      residual = ((fit.topLeftCorner<3, 3>() * points).colwise() + fit.topRightCorner<3, 1>() - goal).squaredNorm();
    }
    fitted.emplace_back(residual, std::move(q));
  }
  std::stable_sort(fitted.begin(), fitted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::VectorXd> postures;
  for (auto& [residual, q] : fitted) postures.push_back(std::move(q));
  return postures;
}

}  // namespace reachgrasp::urdf_hand
