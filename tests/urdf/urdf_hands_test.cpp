// The Allegro and the Barrett (hands/, URDFs read by the urdf plugin) on the paper's
// rectangle, ellipse and star (experiments/urdf/), and the Barrett on 3-D objects
// (experiments/3d/*_barrett.ini): each run is `found`, and the grasp it reports is checked
// with geometry of this test's own. The hand's kinematics come from KDL (kdl_parser builds
// its tree from the URDF), not from the plugin; the collision geometry from the URDF's
// <collision> elements as urdfdom reads them, sampled on their surfaces every millimetre
// at most; the object is the reported contour as a prism, a 3-D primitive of the
// experiment's own keys, or the reported mesh itself (a non-convex one included: the
// framework's solid is its hull, so links outside the hull are outside it).
// - each fingertip sphere centre (KDL, from the reported wrist and joints) within
//   finger_tolerance of p − r n (a sphere touching the contact with the surface's normal),
//   and no deeper in the object than penetration_tolerance;
// - no point of a link's collision geometry in the object (links the spec ignores, whose
//   geometry the fingertip sphere stands for, aside);
// - no point of one finger's geometry inside another finger's, and fingertip spheres apart;
// - the joints within the URDF's limits;
// - the contacts force closure by the brute-force oracle (6-D for a 3-D object).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <tuple>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <nlohmann/json.hpp>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "command.hpp"
#include "reachgrasp/grasp_motion.hpp"
#include "sah_reference.hpp"
#include "spatial_result.hpp"
#include "urdf_hands.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp::testing {
namespace {

using Eigen::Vector3d;
using nlohmann::json;

Eigen::Isometry3d to_eigen(const KDL::Frame& f, double scale) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = f.M(i, j);
    t.translation()[i] = scale * f.p[i];
  }
  return t;
}

// The object-from-link frame of `link` at `joints` (by name; a joint not given at 0, or its
// limit nearest 0: frozen), by KDL from the URDF's root, lengths times `scale`.
Eigen::Isometry3d kdl_link_frame(const KDL::Tree& tree, const urdf::ModelInterface& model, const std::string& link,
                                 const std::map<std::string, double>& joints, double scale) {
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(tree.getRootSegment()->first, link, chain)) << link;
  KDL::JntArray values(chain.getNrOfJoints());
  for (unsigned s = 0, k = 0; s < chain.getNrOfSegments(); ++s)
    if (chain.getSegment(s).getJoint().getType() != KDL::Joint::Fixed) {
      const std::string joint = chain.getSegment(s).getJoint().getName();
      const auto found = joints.find(joint);
      const auto& limits = model.getJoint(joint)->limits;
      values(k++) = found != joints.end() ? found->second : std::clamp(0.0, limits->lower, limits->upper);
    }
  KDL::Frame frame;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(values, frame);
  return to_eigen(frame, scale);
}

Vector3d words_to_vector(const std::string& text) {
  std::istringstream in(text);
  Vector3d v = Vector3d::Zero();
  in >> v.x() >> v.y() >> v.z();
  return v;
}

// A collision element, sampled: points on its surface (object frame) and whether a point
// is inside it.
struct Shape {
  std::vector<Vector3d> surface;
  std::function<bool(const Vector3d&)> inside;
};

// An OBJ file's triangles (faces fanned out from their first vertex; "v/vt/vn" indices).
std::vector<std::array<Vector3d, 3>> obj_triangles(const std::string& file) {
  std::ifstream in(file);
  std::vector<Vector3d> vertices;
  std::vector<std::array<Vector3d, 3>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) vertices.push_back(words_to_vector(line.substr(2)));
    if (line.rfind("f ", 0) != 0) continue;
    std::istringstream words(line.substr(2));
    std::vector<std::size_t> face;
    for (std::string word; words >> word;) face.push_back(std::stoul(word.substr(0, word.find('/'))) - 1);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      out.push_back({vertices.at(face[0]), vertices.at(face[k]), vertices.at(face[k + 1])});
  }
  return out;
}


// The shape of one <collision> at link frame `link` (object units), sampled every
// `spacing` at most.
Shape sample(const urdf::Collision& collision, const Eigen::Isometry3d& link, double scale, const std::string& directory,
             double spacing = 1.0) {
  const urdf::Pose& o = collision.origin;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).toRotationMatrix();
  frame.translation() = scale * Vector3d(o.position.x, o.position.y, o.position.z);
  const Eigen::Isometry3d to_object = link * frame;
  Shape shape;
  const auto steps = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / spacing))); };
  switch (collision.geometry->type) {
    case urdf::Geometry::BOX: {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(*collision.geometry).dim;
      const Vector3d e = 0.5 * scale * Vector3d(d.x, d.y, d.z);
      const int n[3] = {steps(2 * e.x()), steps(2 * e.y()), steps(2 * e.z())};
      for (int i = 0; i <= n[0]; ++i)
        for (int j = 0; j <= n[1]; ++j)
          for (int k = 0; k <= n[2]; ++k) {
            if (i % n[0] && j % n[1] && k % n[2]) continue;  // the surface only
            const Vector3d y(-e.x() + 2 * e.x() * i / n[0], -e.y() + 2 * e.y() * j / n[1], -e.z() + 2 * e.z() * k / n[2]);
            shape.surface.push_back(to_object * y);
          }
      shape.inside = [to_object, e](const Vector3d& x) {
        return ((to_object.inverse() * x).cwiseAbs() - e).maxCoeff() < -1e-9;
      };
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*collision.geometry);
      const double r = scale * c.radius, h = 0.5 * scale * c.length;
      const int around = steps(2 * M_PI * r), along = steps(2 * h);
      for (int i = 0; i < around; ++i)
        for (int j = 0; j <= along; ++j) {
          const double a = 2 * M_PI * i / around;
          for (const double rr : {r, 0.5 * r, 0.0})
            if (rr == r || j == 0 || j == along)
              shape.surface.push_back(to_object * Vector3d(rr * std::cos(a), rr * std::sin(a), -h + 2 * h * j / along));
        }
      shape.inside = [to_object, r, h](const Vector3d& x) {
        const Vector3d y = to_object.inverse() * x;
        return std::abs(y.z()) < h - 1e-9 && y.head<2>().norm() < r - 1e-9;
      };
      break;
    }
    case urdf::Geometry::SPHERE: {
      const double r = scale * static_cast<const urdf::Sphere&>(*collision.geometry).radius;
      const int n = steps(M_PI * r);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j < 2 * n; ++j) {
          const double t = M_PI * i / n, p = M_PI * j / n;
          shape.surface.push_back(to_object * Vector3d(r * std::sin(t) * std::cos(p), r * std::sin(t) * std::sin(p),
                                                       r * std::cos(t)));
        }
      const Vector3d centre = to_object.translation();
      shape.inside = [centre, r](const Vector3d& x) { return (x - centre).norm() < r - 1e-9; };
      break;
    }
    case urdf::Geometry::MESH: {
      // The mesh's own triangles (object frame), sampled on a barycentric grid; inside: an
      // odd number of crossings along a ray in a direction no face of these meshes holds.
      const auto& m = static_cast<const urdf::Mesh&>(*collision.geometry);
      std::vector<std::array<Vector3d, 3>> triangles = obj_triangles(directory + "/" + m.filename);
      for (auto& t : triangles)
        for (Vector3d& v : t) v = to_object * (scale * v.cwiseProduct(Vector3d(m.scale.x, m.scale.y, m.scale.z)));
      for (const auto& t : triangles) {
        const int n = steps(std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()}));
        for (int i = 0; i <= n; ++i)
          for (int j = 0; i + j <= n; ++j)
            shape.surface.push_back(t[0] + (t[1] - t[0]) * i / n + (t[2] - t[0]) * j / n);
      }
      shape.inside = [triangles](const Vector3d& x) {
        const Vector3d direction = Vector3d(0.5377, 0.3112, 0.7833).normalized();
        std::size_t crossings = 0;
        for (const auto& t : triangles) crossings += ray_crosses(x, direction, t);
        return crossings % 2 == 1;
      };
      break;
    }
    default: ADD_FAILURE() << "unexpected geometry";
  }
  return shape;
}

// The [hand] keys in effect (result.json's config.hand, as text).
std::map<std::string, std::string> hand_keys(const json& r) {
  std::map<std::string, std::string> keys;
  for (const auto& [key, value] : r["config"]["hand"].items()) keys[key] = value.is_string() ? value.get<std::string>() : value.dump();
  return keys;
}

// The spec's couplings "J = a * M + b, ..." (b in degrees), as this test reads them.
struct Coupled {
  std::string master;
  double multiplier, offset;  // offset in rad
};
std::map<std::string, Coupled> couplings_of(const std::string& text) {
  std::map<std::string, Coupled> out;
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    const std::size_t equals = item.find('=');
    std::istringstream left(item.substr(0, equals));
    std::string joint, right = item.substr(equals + 1);
    left >> joint;
    Coupled c{"", 1.0, 0.0};
    if (const std::size_t times = right.find('*'); times != std::string::npos) {
      c.multiplier = std::stod(right.substr(0, times));
      right = right.substr(times + 1);
    }
    std::istringstream in(right);
    std::string sign;
    double b = 0.0;
    in >> c.master;
    if (in >> sign >> b) c.offset = (sign == "-" ? -b : b) * M_PI / 180.0;
    out[joint] = c;
  }
  return out;
}

// A found grasp of a URDF hand, checked with this test's own geometry (the file's opening
// comment): the hand's keys in effect (config.hand; `directory`: where a relative urdf
// is), its URDF by KDL and urdfdom, the joints and coupled joints as reported. `sampled`:
// the surface samples checked.
void expect_executable_grasp(const json& r, const std::string& directory, bool spatial, int& sampled) {
  const json& grasp = r["grasp"];
  const json& reported = grasp["hand"];
  const std::map<std::string, std::string> keys = hand_keys(r);
  const std::string urdf_file = keys.at("urdf").front() == '/' ? keys.at("urdf") : directory + "/" + keys.at("urdf");
  const double scale = std::stod(keys.at("scale"));
  // tip_radius and tip_offset: one for every finger, or one per finger ('|'-separated).
  std::vector<double> radii;
  {
    std::stringstream list(keys.at("tip_radius"));
    for (std::string item; std::getline(list, item, '|');) radii.push_back(scale * std::stod(item));
  }
  const auto radius_of = [&](std::size_t finger) { return radii[radii.size() == 1 ? 0 : finger]; };
  std::vector<Vector3d> offsets;
  {
    std::stringstream list(keys.at("tip_offset"));
    for (std::string item; std::getline(list, item, '|');) offsets.push_back(words_to_vector(item));
  }
  const auto offset_of = [&](std::size_t finger) { return offsets[offsets.size() == 1 ? 0 : finger]; };
  std::vector<std::string> tips, ignored;
  {
    std::istringstream t(keys.at("tip_links")), g(keys.count("ignore_collision") ? keys.at("ignore_collision") : "");
    for (std::string w; t >> w;) tips.push_back(w);
    for (std::string w; g >> w;) ignored.push_back(w);
  }
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromFile(urdf_file, tree));
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_file);
  if (!model) {
    ADD_FAILURE() << "urdfdom cannot read " << urdf_file;
    return;
  }
  const std::string root = tree.getRootSegment()->first;

  // Every joint, variable or coupled, within the URDF's limits; a coupled joint at the
  // value its coupling gives (the URDF's <mimic>, or the spec's `couple`, which replaces it).
  std::map<std::string, double> joints;
  const auto take = [&](const json& names, const json& values) {
    for (std::size_t j = 0; j < names.size(); ++j) {
      const std::string joint = names[j];
      const double value = values[j];
      joints[joint] = value;
      const auto& limits = model->getJoint(joint)->limits;
      if (model->getJoint(joint)->type == urdf::Joint::CONTINUOUS || !limits) continue;
      EXPECT_GE(value, limits->lower - 1e-9) << joint;
      EXPECT_LE(value, limits->upper + 1e-9) << joint;
    }
  };
  take(reported["joint_names"], reported["joints"]);
  if (reported.contains("coupled_joints")) take(reported["coupled_joint_names"], reported["coupled_joints"]);
  std::map<std::string, Coupled> couplings;
  for (const auto& [name, joint] : model->joints_)
    if (joint->mimic) couplings[name] = {joint->mimic->joint_name, joint->mimic->multiplier, joint->mimic->offset};
  for (const auto& [name, c] : couplings_of(keys.count("couple") ? keys.at("couple") : "")) couplings[name] = c;
  for (const auto& [name, c] : couplings)
    if (joints.count(name) && joints.count(c.master))
      EXPECT_NEAR(joints[name], c.multiplier * joints[c.master] + c.offset, 1e-9) << name << " does not follow " << c.master;
  Eigen::Isometry3d wrist;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) wrist.matrix()(i, j) = reported["wrist"][i][j];
  // A link's frame in the object (object units), by KDL; a joint of no used finger's chain
  // (not reported) at 0 or its limit nearest 0.
  const auto value_of = [&](const std::string& joint) {
    if (const auto found = joints.find(joint); found != joints.end()) return found->second;
    const auto& limits = model->getJoint(joint)->limits;
    return limits && model->getJoint(joint)->type != urdf::Joint::CONTINUOUS ? std::clamp(0.0, limits->lower, limits->upper)
                                                                              : 0.0;
  };
  const auto frame_of = [&](const std::string& link) {
    KDL::Chain chain;
    EXPECT_TRUE(tree.getChain(root, link, chain)) << link;
    KDL::JntArray q(chain.getNrOfJoints());
    for (unsigned s = 0, k = 0; s < chain.getNrOfSegments(); ++s)
      if (chain.getSegment(s).getJoint().getType() != KDL::Joint::Fixed) q(k++) = value_of(chain.getSegment(s).getJoint().getName());
    KDL::Frame f;
    KDL::ChainFkSolverPos_recursive(chain).JntToCart(q, f);
    return wrist * to_eigen(f, scale);
  };
  const ObjectModel object = object_model(r);
  // The model itself: inside just past a contact along its (inward) normal, outside before it.
  for (std::size_t k = 0; k < r["object"]["points"].size(); k += 97) {
    const Vector3d p = vector_at(r["object"]["points"], k), n = vector_at(r["object"]["normals"], k);
    ASSERT_TRUE(object.inside(p + 0.2 * n) && !object.inside(p - 0.2 * n)) << "the test's object model at point " << k;
  }
  const json& criterion = r["config"]["search"];
  const double finger_tolerance = criterion["finger_tolerance"].get<double>();
  const double penetration_tolerance = criterion["penetration_tolerance"].get<double>();

  // Fingertips.
  std::vector<Vector3d> centres;
  for (std::size_t i = 0; i < tips.size(); ++i) {
    const std::size_t k = grasp["contacts"][i];
    const Vector3d p = vector_at(r["object"]["points"], k), n = vector_at(r["object"]["normals"], k);
    const Vector3d centre = frame_of(tips[i]) * (scale * offset_of(i));
    EXPECT_LE((centre - (p - radius_of(i) * n)).norm(), finger_tolerance + 1e-6) << tips[i] << ": not touching its contact";
    EXPECT_GE(object.signed_distance(centre), radius_of(i) - penetration_tolerance - 1e-6) << tips[i] << ": too deep";
    centres.push_back(centre);
  }
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j)
      EXPECT_GE((centres[i] - centres[j]).norm(), radius_of(i) + radius_of(j) - 1e-9)
          << tips[i] << " and " << tips[j] << " intersect";

  // Links: which finger each belongs to (the one tip chain that holds it; else the palm).
  std::map<std::string, std::set<std::size_t>> holders;
  for (std::size_t f = 0; f < tips.size(); ++f)
    for (urdf::LinkConstSharedPtr link = model->getLink(tips[f]); link; link = link->getParent())
      holders[link->name].insert(f);
  std::map<std::string, std::vector<Shape>> shapes;  // by link
  std::map<std::string, int> finger_of;
  for (const auto& [link_name, link] : model->links_) {
    if (std::find(ignored.begin(), ignored.end(), link_name) != ignored.end()) continue;
    int finger = -1;
    for (urdf::LinkConstSharedPtr l = link; l; l = l->getParent())
      if (holders.count(l->name)) {
        finger = holders[l->name].size() == 1 ? static_cast<int>(*holders[l->name].begin()) : -1;
        break;
      }
    finger_of[link_name] = finger;
    for (std::size_t k = 0; k < link->collision_array.size(); ++k)  // "LINK:k" leaves out the k-th alone
      if (std::find(ignored.begin(), ignored.end(), link_name + ":" + std::to_string(k + 1)) == ignored.end())
        shapes[link_name].push_back(sample(*link->collision_array[k], frame_of(link_name), scale,
                                           std::filesystem::path(urdf_file).parent_path().string()));
  }
  for (const auto& [link, list] : shapes)
    for (const Shape& shape : list)
      for (const Vector3d& x : shape.surface) {
        ++sampled;
        ASSERT_FALSE(object.inside(x)) << "link " << link << " is in the object at " << x.transpose();
      }
  for (const auto& [a, list_a] : shapes)
    for (const auto& [b, list_b] : shapes) {
      if (finger_of[a] < 0 || finger_of[b] < 0 || finger_of[a] == finger_of[b]) continue;
      for (const Shape& sa : list_a)
        for (const Shape& sb : list_b)
          for (const Vector3d& x : sa.surface) ASSERT_FALSE(sb.inside(x)) << "link " << a << " is inside link " << b;
    }
  EXPECT_GT(sampled, 1000);

  // Force closure, by the oracle.
  if (spatial) {
    EXPECT_GT(brute_force_epsilon_6d(wrenches_of(r, grasp["contacts"])), 0.0) << "the contacts are not force closure";
    if (r["contact"]["torsion"].get<double>() > 0 && tips.size() == 2) {  // and the torsion is what closes them
      json point = r;
      point["contact"]["torsion"] = 0.0;
      EXPECT_LE(brute_force_epsilon_6d(wrenches_of(point, grasp["contacts"])), 1e-12) << "two point contacts closed";
    }
    return;
  }
  const double mu = r["contact"]["friction"];
  const double rho = r["object"]["torque_scale"];
  Eigen::Matrix3Xd wrenches(3, 2 * static_cast<Eigen::Index>(tips.size()));
  for (std::size_t i = 0; i < tips.size(); ++i) {
    const std::size_t k = grasp["contacts"][i];
    const Eigen::Vector2d p(r["object"]["points"][k][0], r["object"]["points"][k][1]);
    const Eigen::Vector2d n(r["object"]["normals"][k][0], r["object"]["normals"][k][1]);
    const Eigen::Vector2d t(n.y(), -n.x());
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d f = (n + (e == 0 ? mu : -mu) * t).normalized();
      wrenches.col(2 * static_cast<Eigen::Index>(i) + e) << f, (p.x() * f.y() - p.y() * f.x()) / rho;
    }
  }
  EXPECT_GT(brute_force_epsilon(wrenches), 0.0) << "the contacts are not force closure";
}

struct HandCase {
  std::string hand, shape;
  bool spatial = false;  // experiments/3d/<shape>_<hand>.ini
  bool walks = false;    // its start is one the hand does not reach (its file says so)
  int ycb_seed = 0;      // > 0: experiments/ycb/<shape>_<hand>.ini (a scan, only [object] and [hand]) at this seed
};
void PrintTo(const HandCase& c, std::ostream* os) { *os << c.hand << "_" << c.shape; }

class UrdfHand : public ::testing::TestWithParam<HandCase> {};

TEST_P(UrdfHand, FindsAGraspItsOwnGeometryConfirms) {
  const HandCase& c = GetParam();
  const std::string name = c.spatial ? c.shape + "_" + c.hand : c.hand + "_" + c.shape;
  const std::string folder = c.ycb_seed ? "/experiments/ycb/" : c.spatial ? "/experiments/3d/" : "/experiments/urdf/";
  std::vector<std::string> extra;
  if (c.ycb_seed) extra = {"--set", "search.seed=" + std::to_string(c.ycb_seed), "--set", "search.max_seconds=60"};
  const RunOutcome run = run_experiment(std::string(REACHGRASP_SOURCE_DIR) + folder + name + ".ini", extra, name);
  ASSERT_EQ(run.command.exit_code, 0) << run.command.err << run.command.out;
  const json& r = run.result;
  ASSERT_EQ(r["status"], "found");
  // An experiment that gives its start gives one the hand cannot reach: the walk must run.
  if ((r["config"]["search"]["start"] != "random" && r["config"]["search"]["start"] != "hand") || c.walks)
    EXPECT_GT(r["search"]["icrs"].size(), 1u) << "found at the start: the walk was not exercised";
  const std::string hand = c.hand.substr(0, c.hand.find('_'));  // allegro_three: hands/allegro
  int sampled = 0;
  expect_executable_grasp(r, hand_directory(hand), c.spatial, sampled);
  std::cout << "[ urdf ] " << name << ": " << r["search"]["icrs"].size() << " ICRS, search "
            << r["timing"]["search"].get<double>() << " s, " << sampled << " surface samples checked" << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Hands, UrdfHand,
                         ::testing::Values(HandCase{"allegro", "rectangle"}, HandCase{"allegro", "ellipse"},
                                           HandCase{"allegro", "star"}, HandCase{"barrett", "rectangle"},
                                           HandCase{"barrett", "ellipse"}, HandCase{"barrett", "star"},
                                           HandCase{"barrett", "sphere", true, true}, HandCase{"barrett", "box", true},
                                           HandCase{"barrett", "cylinder", true},
                                           HandCase{"barrett", "torus", true, true},
                                           HandCase{"barrett", "l_block", true, true},
                                           // The YCB scans with only [object] and [hand], against the mesh itself.
                                           HandCase{"allegro", "mustard", true, false, 1},
                                           HandCase{"allegro", "drill", true, false, 1},
                                           HandCase{"allegro", "banana", true, false, 1},
                                           HandCase{"barrett", "mustard", true, false, 1},
                                           HandCase{"barrett", "drill", true, false, 1},
                                           HandCase{"barrett", "banana", true, false, 1},
                                           // Three of the Allegro's four fingers; the Barrett coupled as the BH8.
                                           HandCase{"allegro_three", "box", true}, HandCase{"barrett_bh8", "box", true},
                                           // The hands of the field: a ball and a scan each, every key its default.
                                           HandCase{"shadow", "sphere", true}, HandCase{"leap", "sphere", true},
                                           HandCase{"dclaw", "sphere", true}, HandCase{"shadow", "mustard", true, false, 1},
                                           HandCase{"leap", "mustard", true, false, 1},
                                           HandCase{"dclaw", "mustard", true, false, 1},
                                           // Three of the Shadow's five fingers.
                                           HandCase{"shadow_three", "sphere", true},
                                           // A parallel gripper (mirrored jaws, soft fingers).
                                           HandCase{"gripper", "box", true}, HandCase{"gripper", "mustard", true, false, 1}),
                         [](const auto& info) { return info.param.hand + "_" + info.param.shape; });

// A found grasp's least grip against the task's weight (result.json grasp.grip), checked by
// this test's own sums: in each of ±x, ±y, ±z the reported contact forces and torsions
// balance the weight (forces, and torques p × f + τ n about the origin, the object's
// centre), each force lies in its exact friction cone and each torsion within γ f_n, their
// normal parts sum to the grip, and lifting needs at least W / μ (friction carries it all).
// The parallel gripper on the box, 100 g and 250 g: the grip scales with the weight.
TEST(UrdfGrip, TheGrippersContactForcesHoldTheWeightInEveryDirectionInsideTheirCones) {
  std::map<double, double> grips;
  for (const double mass : {0.1, 0.25}) {
    const RunOutcome run = run_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/box_gripper.ini",
                                          {"--set", "task.mass=" + std::to_string(mass)}, "grip");
    ASSERT_EQ(run.command.exit_code, 0) << run.command.err;
    const json& r = run.result;
    const json& grip = r["grasp"]["grip"];
    const double mu = r["contact"]["friction"], gamma = r["contact"]["torsion"], weight = mass * 9.81;
    EXPECT_NEAR(grip["weight"].get<double>(), weight, 1e-12);
    ASSERT_EQ(grip["directions"].size(), 6u);
    double worst = 0.0;
    for (const json& d : grip["directions"]) {
      ASSERT_TRUE(d["feasible"].get<bool>()) << d.dump();
      const Vector3d load = vector_at(json::array({d["load"]}), 0);
      Vector3d force = load, torque = Vector3d::Zero();
      double normals = 0.0, tangential = 0.0;
      for (std::size_t i = 0; i < 2; ++i) {
        const std::size_t k = r["grasp"]["contacts"][i];
        const Vector3d p = vector_at(r["object"]["points"], k), n = vector_at(r["object"]["normals"], k);
        const Vector3d f = vector_at(d["forces"], i);
        const double tau = d["torsion"][i], fn = f.dot(n);
        force += f;
        torque += p.cross(f) + tau * n;
        normals += fn;
        tangential += (f - fn * n).norm();
        EXPECT_LE((f - fn * n).norm(), mu * fn + 1e-9) << "outside its cone";
        EXPECT_LE(std::abs(tau), gamma * fn + 1e-9) << "twists beyond its torsion";
      }
      EXPECT_LT(force.norm(), 1e-8) << d.dump();
      EXPECT_LT(torque.norm(), 1e-6) << d.dump();
      EXPECT_NEAR(normals, d["grip"].get<double>(), 1e-8);
      if (std::abs(load.z()) > 0) EXPECT_GE(d["grip"].get<double>(), weight / mu - 1e-9) << "lifted by less than W / mu";
      EXPECT_GE(tangential + 1e-9, std::abs(load.z()) > 0 ? weight : 0.0);
      worst = std::max(worst, d["grip"].get<double>());
    }
    EXPECT_NEAR(grip["grip"].get<double>(), worst, 1e-12);
    grips[mass] = worst;
  }
  EXPECT_NEAR(grips[0.25], 2.5 * grips[0.1], 1e-6 * grips[0.25]) << "the least grip is linear in the weight";
}

// A hand with mimic joints whose coupled joints have tighter limits than their masters:
// the Barrett's URDF with each distal joint a <mimic> of its medial joint at a third of
// its rate (its limits -0.785..0 rad, the medial's -2.44..0). The plugin bounds each medial
// variable to 3 x 0.785 rad, so that no solve can break the distal limit, and the grasps it
// finds on the box (seeds 1..3) keep every joint, master and coupled, within the URDF's
// limits, with the coupled joints' values reported, by this test's own geometry.
TEST(UrdfMimic, ACoupledJointWithTighterLimitsThanItsMasterKeepsThemInEveryGrasp) {
  const std::filesystem::path dir = scratch_directory("mimic_barrett");
  std::string text = read_file(hand_directory("barrett") + "/bhand_model.urdf");
  for (int f = 1; f <= 3; ++f) {
    const std::string finger = "finger_" + std::to_string(f);
    const std::string joint = "<joint name=\"" + finger + "_dist_joint\" type=\"revolute\">";
    const auto at = text.find(joint);
    ASSERT_NE(at, std::string::npos) << joint;
    text.insert(at + joint.size(), "\n    <mimic joint=\"" + finger + "_med_joint\" multiplier=\"0.3333\" offset=\"0\"/>");
  }
  const std::filesystem::path urdf = dir / "bhand_mimic.urdf";
  std::ofstream(urdf) << text;
  std::filesystem::create_directory_symlink(hand_directory("barrett") + "/meshes", dir / "meshes");

  const PluginLoader loader{{REACHGRASP_PLUGIN_DIR}};
  const PluginPtr<Hand> hand = load_urdf_hand(loader, "barrett", {{"urdf", urdf.string()}});
  ASSERT_EQ(hand->variable_count(), 6u + 5u + 6u) << "three distal joints follow their medial joints";
  Eigen::VectorXd lower, upper;
  hand->variable_bounds(lower, upper);
  const HandConfiguration rest = hand->describe(lower.cwiseMax(-1e3).cwiseMin(upper));
  int medial = 0;
  for (std::size_t j = 0; j < rest.joint_names.size(); ++j)
    if (rest.joint_names[j].ends_with("_med_joint")) {
      ++medial;
      EXPECT_NEAR(lower[6 + static_cast<Eigen::Index>(j)], -0.785 / 0.3333, 1e-9) << rest.joint_names[j];
      EXPECT_EQ(upper[6 + static_cast<Eigen::Index>(j)], 0.0) << rest.joint_names[j];
    }
  EXPECT_EQ(medial, 3);
  EXPECT_EQ(rest.coupled_joint_names.size(), 3u);

  for (int seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // box_barrett_bh8.ini's defaults, with the URDF's mimics as the only couplings.
    const RunOutcome run = run_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/box_barrett_bh8.ini",
                                          {"--set", "hand.urdf=" + urdf.string(), "--set", "hand.couple=", "--set",
                                           "search.seed=" + std::to_string(seed)},
                                          "mimic_barrett_" + std::to_string(seed));
    ASSERT_EQ(run.command.exit_code, 0) << run.command.err << run.command.out;
    ASSERT_EQ(run.result["status"], "found");
    ASSERT_EQ(run.result["grasp"]["hand"]["coupled_joint_names"].size(), 3u);
    int sampled = 0;
    expect_executable_grasp(run.result, hand_directory("barrett"), true, sampled);
  }
  std::filesystem::remove_all(dir);
}

// The urdf plugin's kinematics against KDL's (kdl_parser's tree of the same URDF): at 100
// random configurations within the bounds of each hand of hands/ (the coupled BH8 and the
// three-fingered Allegro too), every fingertip sphere centre the plugin reports is KDL's
// tip link frame, at the reported wrist, joints and coupled joints, times the tip offset;
// and every coupled joint is its coupling of its master.
class UrdfKinematics : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  // The hand of the parameter (a hand of hands/, and its variant), and its keys.
  PluginPtr<Hand> load(std::map<std::string, std::string>* keys = nullptr) const {
    const auto& [name, variant] = GetParam();
    const std::map<std::string, std::string> extra = variant == "bh8"     ? kBh8Coupling
                                                     : variant == "three" ? kAllegroThreeFingers
                                                                          : std::map<std::string, std::string>{};
    if (keys) *keys = urdf_hand_keys(name, extra);
    return load_urdf_hand(loader_, name, extra);
  }
  // A configuration drawn uniformly within the hand's bounds, `inset` of each range from
  // its ends (an unbounded wrist translation within ±100 mm, a rotation within ±π).
  static Eigen::VectorXd random_configuration(const Hand& hand, std::mt19937_64& random, double inset = 0.0) {
    Eigen::VectorXd lower, upper;
    hand.variable_bounds(lower, upper);
    std::uniform_real_distribution<double> unit(inset, 1.0 - inset);
    Eigen::VectorXd q(lower.size());
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      const double lo = std::isfinite(lower[k]) ? lower[k] : (k < 3 ? -100.0 : -M_PI);
      const double hi = std::isfinite(upper[k]) ? upper[k] : (k < 3 ? 100.0 : M_PI);
      q[k] = lo + (hi - lo) * unit(random);
    }
    return q;
  }

  const PluginLoader loader_{{REACHGRASP_PLUGIN_DIR}};
};

TEST_P(UrdfKinematics, FingertipCentresAreKdlsAt100Configurations) {
  std::map<std::string, std::string> keys;
  const PluginPtr<Hand> hand = load(&keys);
  const std::string& name = std::get<0>(GetParam());
  const std::string urdf_file = hand_directory(name) + "/" + keys.at("urdf");
  const double scale = std::stod(keys.at("scale"));
  std::vector<std::string> tips;
  std::vector<Vector3d> offsets;
  {
    std::istringstream t(keys.at("tip_links"));
    for (std::string w; t >> w;) tips.push_back(w);
    std::stringstream list(keys.at("tip_offset"));
    for (std::string item; std::getline(list, item, '|');) offsets.push_back(words_to_vector(item));
  }
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(urdf_file, tree));
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_file);
  std::map<std::string, Coupled> couplings;
  for (const auto& [joint_name, joint] : model->joints_)
    if (joint->mimic) couplings[joint_name] = {joint->mimic->joint_name, joint->mimic->multiplier, joint->mimic->offset};
  for (const auto& [joint_name, c] : couplings_of(keys.count("couple") ? keys.at("couple") : "")) couplings[joint_name] = c;
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = random_configuration(*hand, random);
    const HandConfiguration c = hand->describe(q);
    std::map<std::string, double> joints;
    for (std::size_t j = 0; j < c.joint_names.size(); ++j) joints[c.joint_names[j]] = c.joints[j];
    for (std::size_t j = 0; j < c.coupled_joint_names.size(); ++j) joints[c.coupled_joint_names[j]] = c.coupled_joints[j];
    for (const auto& [joint_name, cp] : couplings)
      if (joints.count(joint_name) && joints.count(cp.master))
        ASSERT_NEAR(joints[joint_name], cp.multiplier * joints[cp.master] + cp.offset, 1e-12) << joint_name;
    Eigen::Isometry3d wrist(*c.wrist);
    std::vector<double> centres;
    for (const auto& [key, values] : c.extras)
      if (key == "sphere_centres") centres = values;
    ASSERT_EQ(centres.size(), 3 * tips.size());
    for (std::size_t f = 0; f < tips.size(); ++f) {
      const Vector3d expected =
          wrist * kdl_link_frame(tree, *model, tips[f], joints, scale) * (scale * offsets[offsets.size() == 1 ? 0 : f]);
      const Vector3d got(centres[3 * f], centres[3 * f + 1], centres[3 * f + 2]);
      ASSERT_LT((got - expected).norm(), 1e-9) << tips[f] << " at trial " << trial;
    }
  }
}

// The articulation a simulator builds the hand from (Hand::articulation) against the test's
// own composition of it and KDL: at 50 random configurations, every link frame composed
// from the tree (parent · origin · joint motion, each joint's value its coupling of q) is
// KDL's at the reported joints, and every collision body placed by its link's frame is
// where body_poses puts it; every joint's limits and effort are the URDF's, each variable
// has one actuated joint, and a coupled joint is its <mimic> or coupling of it.
TEST_P(UrdfKinematics, TheArticulationComposesToKdlsFramesAndTheBodyPoses) {
  std::map<std::string, std::string> keys;
  const PluginPtr<Hand> hand = load(&keys);
  const std::string& name = std::get<0>(GetParam());
  const std::string urdf_file = hand_directory(name) + "/" + keys.at("urdf");
  const double scale = std::stod(keys.at("scale"));
  KDL::Tree kdl;
  ASSERT_TRUE(kdl_parser::treeFromFile(urdf_file, kdl));
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_file);
  const std::optional<Articulation> tree = hand->articulation();
  ASSERT_TRUE(tree);
  std::map<std::size_t, int> actuated;  // variable -> actuated joints on it
  for (const ArticulatedJoint& joint : tree->joints) {
    const urdf::JointConstSharedPtr source = model->getJoint(joint.name);
    ASSERT_TRUE(source) << joint.name;
    if (source->type != urdf::Joint::CONTINUOUS) {
      EXPECT_EQ(joint.lower, source->limits->lower) << joint.name;
      EXPECT_EQ(joint.upper, source->limits->upper) << joint.name;
    }
    if (source->limits->effort > 0.0) EXPECT_EQ(joint.effort, source->limits->effort) << joint.name;
    else EXPECT_TRUE(std::isinf(joint.effort)) << joint.name;
    actuated[joint.variable] += joint.actuated;
  }
  for (const auto& [variable, count] : actuated) EXPECT_EQ(count, 1) << "variable " << variable;
  const std::vector<CollisionBody> bodies = hand->collision_bodies();
  std::mt19937_64 random(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(*hand, random);
    const HandConfiguration c = hand->describe(q);
    std::map<std::string, double> joints;
    for (std::size_t j = 0; j < c.joint_names.size(); ++j) joints[c.joint_names[j]] = c.joints[j];
    for (std::size_t j = 0; j < c.coupled_joint_names.size(); ++j) joints[c.coupled_joint_names[j]] = c.coupled_joints[j];
    BodyPoses poses;
    hand->body_poses(q, poses, false);
    std::vector<Eigen::Isometry3d> frames(tree->links.size());
    for (std::size_t l = 0; l < tree->links.size(); ++l) {
      const ArticulatedLink& link = tree->links[l];
      Eigen::Isometry3d frame = link.parent < 0 ? Eigen::Isometry3d(*c.wrist)
                                                : frames[static_cast<std::size_t>(link.parent)] * link.origin;
      if (link.joint >= 0) {
        const ArticulatedJoint& joint = tree->joints[static_cast<std::size_t>(link.joint)];
        const double value = joint.multiplier * q[static_cast<Eigen::Index>(joint.variable)] + joint.offset;
        ASSERT_NEAR(value, joints.at(joint.name), 1e-12) << joint.name;
        if (joint.type == ArticulatedJoint::Type::revolute) frame = frame * Eigen::AngleAxisd(value, joint.axis);
        else frame = frame * Eigen::Translation3d(joint.unit * value * joint.axis);
      }
      frames[l] = frame;
      const Eigen::Isometry3d expected = Eigen::Isometry3d(*c.wrist) * kdl_link_frame(kdl, *model, link.name, joints, scale);
      ASSERT_LT((frame.matrix() - expected.matrix()).norm(), 1e-9) << link.name << " at trial " << trial;
      for (std::size_t k = 0; k < link.bodies.size(); ++k) {
        const BodyPose& pose = poses.poses[link.bodies[k]];
        EXPECT_LT((frame * link.body_a[k] - pose.a).norm(), 1e-9) << bodies[link.bodies[k]].name;
        EXPECT_LT((frame * link.body_b[k] - pose.b).norm(), 1e-9) << bodies[link.bodies[k]].name;
        if (bodies[link.bodies[k]].shape == BodyShape::box || bodies[link.bodies[k]].shape == BodyShape::convex)
          EXPECT_LT((frame.linear() * link.body_rotation[k] - pose.rotation).norm(), 1e-9) << bodies[link.bodies[k]].name;
      }
    }
  }
}

// joint_torques (grasp_motion.hpp) by virtual work, against finite differences of the
// fingertips: the torque of each actuated joint holding fingertip forces f is
// Σ f · ∂x / ∂q of its variable (N·mm per rad, so 10⁻³ of it in N·m; per URDF unit a
// prismatic joint's, over its travel per unit), at 20 random configurations and forces.
TEST_P(UrdfKinematics, JointTorquesAreTheVirtualWorkOfTheFingertipForces) {
  const PluginPtr<Hand> hand = load();
  const std::optional<Articulation> tree = hand->articulation();
  ASSERT_TRUE(tree);
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_configuration(*hand, random, 0.1);  // away from the bounds: central differences
    Eigen::Matrix3Xd forces(3, static_cast<Eigen::Index>(hand->finger_count()));
    for (Eigen::Index i = 0; i < forces.size(); ++i) forces.data()[i] = 10.0 * unit(random) - 5.0;
    const Eigen::VectorXd torques = joint_torques(*hand, *tree, q, forces);
    for (std::size_t j = 0; j < tree->joints.size(); ++j) {
      const ArticulatedJoint& joint = tree->joints[j];
      if (!joint.actuated) {
        EXPECT_EQ(torques[static_cast<Eigen::Index>(j)], 0.0);
        continue;
      }
      const double h = 1e-6;
      Eigen::VectorXd a = q, b = q;
      a[static_cast<Eigen::Index>(joint.variable)] -= h;
      b[static_cast<Eigen::Index>(joint.variable)] += h;
      FingertipKinematics ka, kb;
      hand->forward_kinematics(a, ka, false);
      hand->forward_kinematics(b, kb, false);
      const double work = ((kb.positions - ka.positions).array() * forces.array()).sum() / (2 * h);  // N·mm per unit
      const double expected =
          joint.type == ArticulatedJoint::Type::revolute ? 1e-3 * work : work / joint.unit;
      EXPECT_NEAR(torques[static_cast<Eigen::Index>(j)], expected, 1e-5 * (1.0 + std::abs(expected))) << joint.name;
    }
  }
}

// `reachgrasp hand` on the gripper's hand file: its fingers, its variables with the URDF's
// limits, its <mimic> stated, and the hand at rest and at each starting posture as the
// test's own KDL places it: every jaw joint within its limits and the right following the
// left, each fingertip sphere's centre the tip link's frame times the offset, the contact
// on the sphere along the reported outward normal, at rest the hand file's tip normal.
class UrdfHandCommand : public ::testing::TestWithParam<std::string> {};

TEST_P(UrdfHandCommand, ReportsTheGrippersFingersVariablesMimicAndPosturesAsItsUrdfStates) {
  const std::filesystem::path dir = scratch_directory("hand_command");
  // The hand file's tip_radius, or one per finger.
  const std::string radii = GetParam().empty() ? urdf_hand_keys("gripper", {}).at("tip_radius") : GetParam();
  const CommandResult run = run_command({"hand", hand_directory("gripper") + "/hand.ini", "--out", dir.string(), "--set",
                                         "hand.tip_radius=" + radii});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("hand: urdf, 2 fingers: left right"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("coupled: right_jaw_joint = 1 * left_jaw_joint + 0"), std::string::npos) << run.out;
  const json report = json::parse(read_file(dir / "hand.json"));
  EXPECT_EQ(report["fingers"], json({"left", "right"}));
  const std::map<std::string, std::string> keys = urdf_hand_keys("gripper", {});
  const std::string urdf_file = hand_directory("gripper") + "/" + keys.at("urdf");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_file);
  KDL::Tree tree;
  ASSERT_TRUE(model && kdl_parser::treeFromFile(urdf_file, tree));
  const auto& limits = model->getJoint("left_jaw_joint")->limits;
  ASSERT_EQ(report["variables"].size(), 6u + 1u + 4u);  // wrist, one jaw variable, two contact angles a jaw
  EXPECT_EQ(report["variables"][6]["name"], "left_jaw_joint (URDF units)");
  EXPECT_EQ(report["variables"][6]["lower"], limits->lower);
  EXPECT_EQ(report["variables"][6]["upper"], limits->upper);
  const double scale = std::stod(keys.at("scale"));
  std::vector<double> radius;
  {
    std::stringstream list(radii);
    for (std::string item; std::getline(list, item, '|');) radius.push_back(scale * std::stod(item));
    if (radius.size() == 1) radius.push_back(radius[0]);
  }
  const std::vector<std::string> tips = {"left_jaw", "right_jaw"};
  const std::vector<Vector3d> offsets = {Vector3d(0, 0.005, 0.05), Vector3d(0, -0.005, 0.05)},
                              rest_normals = {-Vector3d::UnitY(), Vector3d::UnitY()};
  std::vector<json> configurations = {report["rest"]};
  for (const json& posture : report["postures"]) configurations.push_back(posture);
  EXPECT_GE(configurations.size(), 2u);
  for (std::size_t c = 0; c < configurations.size(); ++c) {
    const json& hand = configurations[c]["hand"];
    const double left = hand["joints"][0], right = hand["coupled_joints"][0];
    EXPECT_EQ(hand["coupled_joint_names"], json({"right_jaw_joint"}));
    EXPECT_NEAR(right, left, 1e-12) << "the mimic";
    EXPECT_TRUE(left >= limits->lower && left <= limits->upper) << left;
    Eigen::Isometry3d wrist;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) wrist.matrix()(i, j) = hand["wrist"][i][j];
    const std::map<std::string, double> joints = {{"left_jaw_joint", left}, {"right_jaw_joint", right}};
    for (std::size_t f = 0; f < 2; ++f) {
      const Eigen::Isometry3d link = wrist * kdl_link_frame(tree, *model, tips[f], joints, scale);
      const Vector3d centre = link * (scale * offsets[f]);
      const Vector3d tip = vector_at(hand["fingertips"], f), normal = vector_at(hand["fingertip_normals"], f);
      const json& centres = hand["sphere_centres"];
      EXPECT_LT((centre - Vector3d(centres[3 * f], centres[3 * f + 1], centres[3 * f + 2])).norm(), 1e-9)
          << tips[f] << ", configuration " << c;
      EXPECT_LT((tip - (centre + radius[f] * normal)).norm(), 1e-9) << tips[f] << ", configuration " << c;
      if (c == 0) EXPECT_LT((normal - link.linear() * rest_normals[f]).norm(), 1e-12) << tips[f] << " at rest";
    }
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Gripper, UrdfHandCommand, ::testing::Values("", "0.01 | 0.007"),
                         [](const auto& info) { return info.param.empty() ? "its_hand_file" : "a_radius_per_finger"; });

INSTANTIATE_TEST_SUITE_P(Hands, UrdfKinematics,
                         ::testing::Values(std::tuple{"allegro", ""}, std::tuple{"allegro", "three"},
                                           std::tuple{"barrett", ""}, std::tuple{"barrett", "bh8"},
                                           std::tuple{"shadow", ""}, std::tuple{"leap", ""}, std::tuple{"dclaw", ""}, std::tuple{"gripper", ""}),
                         [](const auto& info) {
                           return std::get<0>(info.param) + (std::get<1>(info.param).empty() ? "" : "_") +
                                  std::get<1>(info.param);
                         });

}  // namespace
}  // namespace reachgrasp::testing
