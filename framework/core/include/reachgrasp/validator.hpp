#pragma once
// The validator plugin interface (issue 32): whether a grasp holds the object, judged by a
// simulation rather than by the criterion the search used.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/articulation.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/mesh.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

// A grasp to judge: the hand at the grasp, the joint targets it holds, and the object.
struct HoldCase {
  const Hand* hand = nullptr;
  Articulation tree;         // hand->articulation()
  Eigen::VectorXd grasp;     // q where the fingertips touch the contacts
  Eigen::VectorXd targets;   // q the joints are servoed to (the squeeze)
  Eigen::VectorXd pregrasp;  // q with the fingers open (a control: the hand that does not close)
  const TriangleMesh* mesh = nullptr;  // the object, a closed mesh in its frame (mm)
  double friction = 0.0;     // Coulomb μ
  double torsion = 0.0;      // soft fingers' torsional friction length (mm), 0: none
  double mass = 0.1;         // the object's (kg)
  double load = 0.981;       // the force applied in each direction (N)
  double stiffness = 5.0;    // the servos' gains: revolute joints (N·m/rad), ...
  double slide_stiffness = 5000.0;  // ... prismatic joints (N/m)
};

struct HoldDirection {
  std::string name;           // "+x", "-z", ...
  Eigen::Vector3d load = Eigen::Vector3d::Zero();  // N, object frame
  bool held = false;
  double shift = 0.0;         // how far the object's centre moved (mm)
  double turn = 0.0;          // how far it turned (degrees)
  double penetration = 0.0;   // the deepest a hand body went into it under the load (mm)
};

struct HoldReport {
  enum class Status { held, dropped, failed };
  Status status = Status::failed;
  std::string message;        // failed: why the simulation could not judge
  std::string scene;          // what was simulated, in a sentence (the object's pieces, the servos)
  double start_penetration = 0.0;  // the deepest a hand body is in the object at the grasp (mm)
  std::vector<HoldDirection> directions;
};
const char* to_string(HoldReport::Status status);

// Judges grasps. Implementations are immutable after configuration and thread-safe.
class Validator : public Plugin {
 public:
  static constexpr const char* kKind = "validator";
  ~Validator() override;

  // The outcome in every direction the plugin loads; held when the object stays in all.
  // A case it cannot simulate (a hand without articulation, a simulation that goes
  // unstable) is status failed with the reason, never an exception.
  HoldReport judge(const HoldCase& grasp) const;

 protected:
  virtual HoldReport do_judge(const HoldCase& grasp) const = 0;
};

}  // namespace reachgrasp
