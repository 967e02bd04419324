#include "mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>

#include "reachgrasp/convex_body.hpp"

namespace reachgrasp::mujoco_validator {
namespace {

constexpr double kMetre = 1e-3;  // metres per object unit (mm)
// Every link: a light body (20 g, 2·10⁻⁶ kg·m²) whose servo's reflected inertia (armature)
// dominates, as a geared hand's does; joints damped near critically for their servo.
constexpr double kLinkMass = 0.02, kLinkInertia = 2e-6;
constexpr double kHingeArmature = 1e-3, kHingeDamping = 0.1;  // kg·m², N·m·s/rad
constexpr double kSlideArmature = 0.1, kSlideDamping = 50.0;  // kg, N·s/m

std::string numbers(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::ostringstream out;
  out.precision(10);
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

// pos and quat attributes of a frame (translation in mm).
std::string frame(const Eigen::Vector3d& translation, const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  return "pos=\"" + numbers(kMetre * translation) + "\" quat=\"" + numbers(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())) +
         "\"";
}

class Scene {
 public:
  Scene(const HoldCase& grasp, double timestep, double contact_time, double reach) : grasp_(grasp), reach_(reach) {
    const bool soft = grasp.torsion > 0.0;
    xml_ << "<mujoco model=\"reachgrasp hold\">\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
         << "<option timestep=\"" << timestep
         << "\" gravity=\"0 0 0\" cone=\"elliptic\" integrator=\"implicit\" impratio=\"10\"/>\n"
         << "<size nconmax=\"1000\" njmax=\"5000\"/>\n"
         << "<default><geom condim=\"" << (soft ? 4 : 3) << "\" friction=\"" << grasp.friction << " "
         << (soft ? kMetre * grasp.torsion : 0.0) << " 0\" solref=\"" << contact_time << " 1\"/></default>\n";
    hand_geoms();
    object_geoms();
    xml_ << "<asset>\n" << assets_.str() << "</asset>\n<worldbody>\n";
    const HandConfiguration at = grasp.hand->describe(grasp.grasp);
    const Eigen::Matrix4d wrist = at.wrist.value_or(Eigen::Matrix4d::Identity());
    link(0, wrist.topRightCorner<3, 1>(), wrist.topLeftCorner<3, 3>());
    xml_ << object_.str() << "</worldbody>\n<equality>\n" << equality_.str() << "</equality>\n<actuator>\n"
         << actuators_.str() << "</actuator>\n</mujoco>\n";
  }
  std::string text() const { return xml_.str(); }

 private:
  // A hand geom: collides with the object only.
  static constexpr const char* kHandContact = "contype=\"1\" conaffinity=\"2\"";

  void hand_geoms() {
    const std::vector<CollisionBody> bodies = grasp_.hand->collision_bodies();
    BodyPoses poses;
    grasp_.hand->body_poses(grasp_.grasp, poses, false);
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const CollisionBody& body = bodies[k];
      double extent = body.radius + body.half_extents.norm();
      if (body.convex)
        for (const Eigen::Vector3d& v : body.convex->vertices()) extent = std::max(extent, v.norm());
      hand_spheres_.emplace_back(poses.poses[k].a, extent);
      hand_spheres_.emplace_back(poses.poses[k].b, extent);
    }
    geoms_.resize(grasp_.tree.links.size());
    for (std::size_t l = 0; l < grasp_.tree.links.size(); ++l) {
      const ArticulatedLink& link = grasp_.tree.links[l];
      for (std::size_t k = 0; k < link.bodies.size(); ++k) {
        const CollisionBody& body = bodies[link.bodies[k]];
        const Eigen::Vector3d& a = link.body_a[k];
        const Eigen::Vector3d& b = link.body_b[k];
        std::ostringstream geom;
        geom << "<geom name=\"b" << link.bodies[k] << "\" " << kHandContact << " ";
        switch (body.shape) {
          case BodyShape::sphere:
            geom << "type=\"sphere\" size=\"" << kMetre * body.radius << "\" pos=\"" << numbers(kMetre * a) << "\"";
            break;
          case BodyShape::capsule:
            if ((b - a).norm() < 1e-9)
              geom << "type=\"sphere\" size=\"" << kMetre * body.radius << "\" pos=\"" << numbers(kMetre * a) << "\"";
            else
              geom << "type=\"capsule\" size=\"" << kMetre * body.radius << "\" fromto=\"" << numbers(kMetre * a) << " "
                   << numbers(kMetre * b) << "\"";
            break;
          case BodyShape::box:
            geom << "type=\"box\" size=\"" << numbers(kMetre * body.half_extents) << "\" "
                 << frame(a, link.body_rotation[k]);
            break;
          case BodyShape::convex: {
            Eigen::VectorXd vertices(3 * static_cast<Eigen::Index>(body.convex->vertices().size()));
            for (std::size_t v = 0; v < body.convex->vertices().size(); ++v)
              vertices.segment<3>(3 * static_cast<Eigen::Index>(v)) = kMetre * body.convex->vertices()[v];
            assets_ << "<mesh name=\"m" << link.bodies[k] << "\" vertex=\"" << numbers(vertices) << "\"/>\n";
            geom << "type=\"mesh\" mesh=\"m" << link.bodies[k] << "\" " << frame(a, link.body_rotation[k]);
            break;
          }
        }
        geom << "/>\n";
        geoms_[l] += geom.str();
      }
    }
  }

  // Whether a vertex of the patch is within reach_ of a hand body.
  bool near_hand(const TriangleMesh& mesh, const std::vector<std::uint32_t>& patch) const {
    for (const std::uint32_t f : patch)
      for (const std::uint32_t v : mesh.faces[f])
        for (const auto& [centre, extent] : hand_spheres_)
          if ((mesh.vertices.col(v) - centre).norm() <= reach_ + extent) return true;
    return false;
  }

  void object_geoms() {
    const TriangleMesh& mesh = *grasp_.mesh;
    const std::string contact = "contype=\"2\" conaffinity=\"1\"";
    std::ostringstream geoms;
    if (is_convex(mesh)) {
      Eigen::Map<const Eigen::VectorXd> all(mesh.vertices.data(), mesh.vertices.size());
      assets_ << "<mesh name=\"object\" vertex=\"" << numbers(kMetre * all) << "\"/>\n";
      geoms << "<geom type=\"mesh\" mesh=\"object\" " << contact << "/>\n";
    } else {
      std::size_t piece = 0;
      for (const std::vector<std::uint32_t>& patch : flat_patches(mesh)) {
        if (!near_hand(mesh, patch)) continue;
        // The patch's vertices and their copies kShellThickness inside along its mean normal.
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        std::vector<std::uint32_t> corners;
        for (const std::uint32_t f : patch) {
          const auto& face = mesh.faces[f];
          normal += (mesh.vertices.col(face[1]) - mesh.vertices.col(face[0]))
                        .cross(mesh.vertices.col(face[2]) - mesh.vertices.col(face[0]));
          corners.insert(corners.end(), face.begin(), face.end());
        }
        std::sort(corners.begin(), corners.end());
        corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
        const Eigen::Vector3d in = -kShellThickness * normal.normalized();
        Eigen::VectorXd vertices(6 * static_cast<Eigen::Index>(corners.size()));
        for (std::size_t k = 0; k < corners.size(); ++k) {
          vertices.segment<3>(6 * static_cast<Eigen::Index>(k)) = mesh.vertices.col(corners[k]);
          vertices.segment<3>(6 * static_cast<Eigen::Index>(k) + 3) = mesh.vertices.col(corners[k]) + in;
        }
        assets_ << "<mesh name=\"o" << piece << "\" vertex=\"" << numbers(kMetre * vertices) << "\"/>\n";
        geoms << "<geom type=\"mesh\" mesh=\"o" << piece++ << "\" " << contact << "/>\n";
      }
    }
    // The solid's own inertia (closed mesh: tetrahedra from the origin), scaled to the mass.
    double volume = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // ∫ x xᵀ dV
    for (const auto& face : mesh.faces) {
      const Eigen::Vector3d a = kMetre * mesh.vertices.col(face[0]), b = kMetre * mesh.vertices.col(face[1]),
                            c = kMetre * mesh.vertices.col(face[2]);
      const double v = a.dot(b.cross(c)) / 6.0;
      volume += v;
      moment += v * (a + b + c) / 4.0;
      const Eigen::Vector3d s = a + b + c;
      second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    const Eigen::Vector3d centre = moment / volume;
    const Eigen::Matrix3d about_centre = second / volume - centre * centre.transpose();  // per unit mass
    const Eigen::Matrix3d inertia =
        grasp_.mass * (about_centre.trace() * Eigen::Matrix3d::Identity() - about_centre);
    object_ << "<body name=\"" << kObjectBody << "\"><freejoint/>\n<inertial pos=\"" << numbers(centre)
            << "\" mass=\"" << grasp_.mass << "\" fullinertia=\"" << inertia(0, 0) << " " << inertia(1, 1) << " "
            << inertia(2, 2) << " " << inertia(0, 1) << " " << inertia(0, 2) << " " << inertia(1, 2) << "\"/>\n"
            << geoms.str() << "</body>\n";
  }

  void link(std::size_t l, const Eigen::Vector3d& translation, const Eigen::Matrix3d& rotation) {
    const Articulation& tree = grasp_.tree;
    xml_ << "<body name=\"l" << l << "\" " << frame(translation, rotation) << ">\n<inertial pos=\"0 0 0\" mass=\""
         << kLinkMass << "\" diaginertia=\"" << kLinkInertia << " " << kLinkInertia << " " << kLinkInertia << "\"/>\n";
    if (const int j = tree.links[l].joint; j >= 0) joint(static_cast<std::size_t>(j));
    xml_ << geoms_[l];
    for (std::size_t child = l + 1; child < tree.links.size(); ++child)
      if (tree.links[child].parent == static_cast<int>(l))
        link(child, tree.links[child].origin.translation(), tree.links[child].origin.linear());
    xml_ << "</body>\n";
  }

  void joint(std::size_t j) {
    const ArticulatedJoint& joint = grasp_.tree.joints[j];
    const bool hinge = joint.type == ArticulatedJoint::Type::revolute;
    const double unit = sim_unit(joint);
    const bool limited = std::isfinite(joint.lower) && std::isfinite(joint.upper);
    const std::string range = limited ? numbers(Eigen::Vector2d(unit * joint.lower, unit * joint.upper)) : "";
    xml_ << "<joint name=\"" << joint_name(j) << "\" type=\"" << (hinge ? "hinge" : "slide") << "\" axis=\""
         << numbers(joint.axis) << "\" armature=\"" << (hinge ? kHingeArmature : kSlideArmature) << "\" damping=\""
         << (hinge ? kHingeDamping : kSlideDamping) << "\"";
    if (limited) xml_ << " limited=\"true\" range=\"" << range << "\"";
    xml_ << "/>\n";
    if (joint.actuated) {
      actuators_ << "<position name=\"" << joint_name(j) << "\" joint=\"" << joint_name(j) << "\" kp=\""
                 << (hinge ? grasp_.stiffness : grasp_.slide_stiffness) << "\"";
      if (limited) actuators_ << " ctrllimited=\"true\" ctrlrange=\"" << range << "\"";
      if (std::isfinite(joint.effort))
        actuators_ << " forcelimited=\"true\" forcerange=\"" << -joint.effort << " " << joint.effort << "\"";
      actuators_ << "/>\n";
      return;
    }
    // A follower: value_sim = u (m q + o) while its master's is u_m q.
    for (std::size_t m = 0; m < grasp_.tree.joints.size(); ++m) {
      const ArticulatedJoint& master = grasp_.tree.joints[m];
      if (!master.actuated || master.variable != joint.variable) continue;
      const double scale = unit * joint.multiplier / sim_unit(master);
      equality_ << "<joint joint1=\"" << joint_name(j) << "\" joint2=\"" << joint_name(m) << "\" polycoef=\""
                << unit * joint.offset << " " << scale << " 0 0 0\"/>\n";
      return;
    }
  }

  const HoldCase& grasp_;
  double reach_;
  // Each hand body's centre(s) at the grasp (object frame, mm) and how far it extends from them.
  std::vector<std::pair<Eigen::Vector3d, double>> hand_spheres_;
  std::ostringstream xml_, assets_, object_, equality_, actuators_;
  std::vector<std::string> geoms_;  // by link
};

}  // namespace

std::vector<std::vector<std::uint32_t>> flat_patches(const TriangleMesh& mesh) {
  const double size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  const double outside = 0.1;  // TOL
  std::vector<Eigen::Vector3d> normals;
  for (const auto& face : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices.col(face[0]);
    const Eigen::Vector3d cross = (mesh.vertices.col(face[1]) - a).cross(mesh.vertices.col(face[2]) - a);
    normals.push_back(cross.norm() > 0.0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::Zero());
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edge_faces;
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.faces[f][e], b = mesh.faces[f][(e + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  // Whether vertex v is within the slab of face f: at most `outside` beyond its plane and
  // kShellThickness behind it.
  const auto within = [&](std::uint32_t f, std::uint32_t v) {
    const double height = normals[f].dot(mesh.vertices.col(v) - mesh.vertices.col(mesh.faces[f][0]));
    return height <= outside && height >= -kShellThickness;
  };
  std::vector<bool> taken(mesh.faces.size(), false);
  std::vector<std::vector<std::uint32_t>> patches;
  for (std::uint32_t seed = 0; seed < mesh.faces.size(); ++seed) {
    if (taken[seed] || normals[seed].isZero()) continue;
    std::vector<std::uint32_t> patch = {seed}, vertices(mesh.faces[seed].begin(), mesh.faces[seed].end());
    taken[seed] = true;
    for (std::size_t next = 0; next < patch.size() && patch.size() < kMaxPatchFaces; ++next) {
      const auto& face = mesh.faces[patch[next]];
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = face[e], b = face[(e + 1) % 3];
        for (const std::uint32_t f : edge_faces[{std::min(a, b), std::max(a, b)}]) {
          if (taken[f] || normals[f].isZero() || normals[f].dot(normals[seed]) <= 0.0 || patch.size() >= kMaxPatchFaces)
            continue;
          bool fits = true;
          for (const std::uint32_t v : vertices) fits = fits && within(f, v);
          for (const std::uint32_t g : patch)
            for (const std::uint32_t v : mesh.faces[f]) fits = fits && within(g, v);
          if (!fits) continue;
          taken[f] = true;
          patch.push_back(f);
          vertices.insert(vertices.end(), mesh.faces[f].begin(), mesh.faces[f].end());
        }
      }
    }
    patches.push_back(std::move(patch));
  }
  return patches;
}

std::string joint_name(std::size_t j) { return "j" + std::to_string(j); }

double sim_unit(const ArticulatedJoint& joint) {
  return joint.type == ArticulatedJoint::Type::revolute ? 1.0 : kMetre * joint.unit;
}

bool is_convex(const TriangleMesh& mesh) {
  const double size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  for (const auto& face : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices.col(face[0]);
    const Eigen::Vector3d cross = (mesh.vertices.col(face[1]) - a).cross(mesh.vertices.col(face[2]) - a);
    if (!(cross.norm() > 0.0)) continue;
    const Eigen::Vector3d n = cross.normalized();
    if (((n.transpose() * mesh.vertices).array() - n.dot(a)).maxCoeff() > 1e-6 * size) return false;
  }
  return true;
}

std::string scene_xml(const HoldCase& grasp, double timestep, double contact_time, double reach) {
  return Scene(grasp, timestep, contact_time, reach).text();
}

}  // namespace reachgrasp::mujoco_validator
