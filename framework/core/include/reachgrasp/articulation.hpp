#pragma once
// A hand's kinematic tree as a simulator builds it (issue 32): links from the palm, the
// joints between them with their own limits and efforts, and the collision bodies fixed
// to each link. What a hand gives through Hand::articulation(); a hand without one (the
// paper's abstract fingertips) cannot be simulated.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reachgrasp {

// A joint whose value is multiplier · q[variable] + offset, q the hand's variables: each
// variable's actuated joint (multiplier 1, offset 0) is driven, any other joint on it
// follows, as a <mimic> does.
struct ArticulatedJoint {
  enum class Type { revolute, prismatic };
  std::string name;
  Type type = Type::revolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in its child link's frame
  // Object units of travel per unit of value (a prismatic joint's value in URDF units); 1
  // for a revolute joint (rad).
  double unit = 1.0;
  double lower = -std::numeric_limits<double>::infinity();  // its own limits, in its units
  double upper = std::numeric_limits<double>::infinity();
  // The most it can push (N·m for revolute, N for prismatic); +infinity where not stated.
  double effort = std::numeric_limits<double>::infinity();
  std::size_t variable = 0;
  double multiplier = 1.0, offset = 0.0;
  bool actuated = true;
};

struct ArticulatedLink {
  std::string name;
  int parent = -1;  // the link it hangs from (-1: the root, the palm at the wrist pose)
  int joint = -1;   // the joint between it and its parent (index in joints); -1: rigidly fixed
  // Its frame in its parent's when the joint is at 0 (object units).
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  // The collision bodies fixed to it (Hand::collision_bodies() indices), each with its
  // pose in this link's frame (BodyPose's fields: centre or first end a, second end b,
  // rotation).
  std::vector<std::size_t> bodies;
  std::vector<Eigen::Vector3d> body_a, body_b;
  std::vector<Eigen::Matrix3d> body_rotation;
};

struct Articulation {
  std::vector<ArticulatedLink> links;  // parents before children; links[0] the root
  std::vector<ArticulatedJoint> joints;
  // The q entries of the wrist pose (the root's object-from-palm transform; none for a
  // fixed wrist) and of anything else that moves no joint (contact angles): a simulator
  // holds the palm where HandConfiguration::wrist says.
  std::vector<std::size_t> wrist_variables;
};

}  // namespace reachgrasp
