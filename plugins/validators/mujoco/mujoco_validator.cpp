// Whether a grasp holds, in MuJoCo (Debian's libmujoco 2.2.2), by the protocol of the
// field's benchmark (DexGraspBench): the palm fixed at the grasp's wrist pose, the joints
// servoed to the case's targets (the squeeze; `targets = grasp`: the grasp itself; `open`:
// held at the pregrasp) with the case's stiffness, the object free with its mass and the
// experiment's friction, no gravity; after `settle` s, a force of `load` N (default: the
// object's weight) on its centre of mass for `duration` s, in each of `directions`, each
// from the same start. It holds in a direction when throughout its centre stays within
// `max_shift` mm and it turns less than `max_turn` degrees from where it was.
//
// Contract:
// - The scene is mjcf.hpp's: the hand's own collision bodies (touching the object only),
//   elliptic friction cones (torsional friction with soft fingers) of impratio 10 (MuJoCo's
//   advice for grasping: its soft friction otherwise lets a held object creep), the
//   implicit integrator, contacts stiffer than MuJoCo's default (time constant 4 ms, not 20: a
//   finger pressing a few N goes about 0.05 mm in, not 0.7).
// - Deterministic: MuJoCo's stepping has no randomness, and each direction starts afresh.
// - A simulation MuJoCo flags unstable (bad accelerations, which it answers by resetting
//   the state) is status failed, not a hold.
#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "mjcf.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"
#include "reachgrasp/validator.hpp"

namespace {

using namespace reachgrasp;
using namespace reachgrasp::mujoco_validator;

// MuJoCo reports through process-wide handlers: one simulation at a time, its errors
// thrown (its default handler exits the process) and its warnings kept.
std::mutex mujoco_mutex;
std::string mujoco_warnings;
void throw_error(const char* message) { throw std::runtime_error(std::string("MuJoCo: ") + message); }
void keep_warning(const char* message) { mujoco_warnings += (mujoco_warnings.empty() ? "" : "; ") + std::string(message); }

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// "+x -y ..." -> unit directions with their names, or why not.
std::optional<std::string> parse_directions(const std::string& text, std::vector<HoldDirection>* out) {
  std::istringstream in(text);
  std::string word;
  std::vector<HoldDirection> directions;
  while (in >> word) {
    if (word.size() != 2 || (word[0] != '+' && word[0] != '-') || word[1] < 'x' || word[1] > 'z')
      return "expected directions among +x -x +y -y +z -z, got '" + word + "'";
    HoldDirection d;
    d.name = word;
    d.load[word[1] - 'x'] = word[0] == '+' ? 1.0 : -1.0;
    directions.push_back(d);
  }
  if (directions.empty()) return "expected at least one of +x -x +y -y +z -z";
  if (out) *out = std::move(directions);
  return std::nullopt;
}

constexpr double kFingerSwing = 20.0;  // mm

class MujocoValidator final : public Validator {
 public:
  MujocoValidator() {
    options_.add("duration", &duration_, "how long the load is applied in each direction (s, > 0)", above(0.0));
    options_.add("settle", &settle_, "how long the hand squeezes before the load (s, >= 0)", at_least(0.0));
    options_.add("timestep", &timestep_, "the simulation's step (s, > 0)", above(0.0));
    options_.add("contact_time", &contact_time_,
                 "the contacts' time constant (s, >= 2 timesteps): smaller is stiffer, 0.004 lets a finger 0.1 mm in",
                 above(0.0));
    options_.add("load", &load_, "the force applied (N, >= 0; 0: the object's weight, [task] mass times gravity)",
                 at_least(0.0));
    options_.add("directions", &directions_, "the directions of the load, among +x -x +y -y +z -z (object frame)",
                 OptionTable::Accepts<std::string>([](const std::string& text) { return parse_directions(text, nullptr); }));
    options_.add("max_shift", &max_shift_, "held: the object's centre moves less than this (mm, > 0)", above(0.0));
    options_.add("max_turn", &max_turn_, "held: the object turns less than this (degrees, > 0)", above(0.0));
    options_.add("targets", &targets_,
                 "where the joints start and are servoed to: squeeze (from the grasp to the planned squeeze), "
                 "grasp (the grasp itself, no squeeze) or open (the pregrasp: a control that never touches)",
                 OptionTable::Accepts<std::string>([](const std::string& text) -> std::optional<std::string> {
                   if (text == "squeeze" || text == "grasp" || text == "open") return std::nullopt;
                   return "expected squeeze, grasp or open";
                 }));
  }

 protected:
  std::optional<OptionProblem> validate() const override {
    if (std::optional<OptionProblem> problem = Plugin::validate()) return problem;
    if (contact_time_ < 2.0 * timestep_)
      return OptionProblem{"contact_time", "expected at least 2 timesteps (" + std::to_string(2.0 * timestep_) +
                                               " s): MuJoCo's contacts are unstable below"};
    return std::nullopt;
  }

  HoldReport do_judge(const HoldCase& grasp) const override {
    HoldReport report;
    parse_directions(directions_, &report.directions);
    // While the object is within the thresholds, a point of it at radius r from its centre
    // has moved at most max_shift + 2 r sin(max_turn / 2); a finger that loses it swings
    // a few mm on to its target (kFingerSwing).
    const double radius = grasp.mesh->vertices.colwise().norm().maxCoeff();
    const double reach = max_shift_ + 2.0 * radius * std::sin(0.5 * max_turn_ * M_PI / 180.0) + kFingerSwing;
    const std::string xml = scene_xml(grasp, timestep_, contact_time_, reach);
    const std::lock_guard<std::mutex> lock(mujoco_mutex);
    mju_user_error = throw_error;
    mju_user_warning = keep_warning;
    mujoco_warnings.clear();
    std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size())) != 0)
      throw std::runtime_error("the scene does not fit MuJoCo's file system");
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")]));
    char error[1024] = "";
    std::unique_ptr<mjModel, ModelDeleter> model(mj_loadXML("scene.xml", vfs.get(), error, sizeof error));
    if (!model) throw std::runtime_error(std::string("the scene is refused: ") + error);
    std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
    const int object = mj_name2id(model.get(), mjOBJ_BODY, kObjectBody);
    report.scene = "the object as " + std::to_string(model->body_geomnum[object]) + " convex piece(s); the hand as " +
                   std::to_string(model->ngeom - model->body_geomnum[object]) + " bodies on " +
                   std::to_string(model->njnt - 1) + " joints, " + std::to_string(model->nu) + " servoed";
    const double load = load_ > 0.0 ? load_ : grasp.load;
    const auto steps = [&](double seconds) { return static_cast<long>(std::ceil(seconds / timestep_)); };
    for (HoldDirection& direction : report.directions) {
      start(grasp, *model, *data);
      for (int c = 0; c < data->ncon; ++c)
        report.start_penetration = std::max(report.start_penetration, -1e3 * data->contact[c].dist);
      // The farthest the object goes from where it was, and the deepest contact.
      double shift = 0.0, turn = 0.0, deepest = 0.0;
      const auto track = [&] {
        const Eigen::Map<const Eigen::Vector3d> position(data->xpos + 3 * object);
        const Eigen::Quaterniond turned(data->xquat[4 * object], data->xquat[4 * object + 1],
                                        data->xquat[4 * object + 2], data->xquat[4 * object + 3]);
        shift = std::max(shift, 1e3 * position.norm());
        turn = std::max(turn, Eigen::AngleAxisd(turned.normalized()).angle() * 180.0 / M_PI);
      };
      for (long s = 0, n = steps(settle_); s < n; ++s) {
        mj_step(model.get(), data.get());
        track();
      }
      for (int k = 0; k < 3; ++k) data->xfrc_applied[6 * object + k] = load * direction.load[k];
      for (long s = 0, n = steps(duration_); s < n; ++s) {
        mj_step(model.get(), data.get());
        track();
        for (int c = 0; c < data->ncon; ++c) deepest = std::max(deepest, -data->contact[c].dist);
      }
      direction.penetration = 1e3 * deepest;
      if (data->warning[mjWARN_BADQACC].number > 0 || !mujoco_warnings.empty()) {
        report.status = HoldReport::Status::failed;
        report.message = "the simulation is unstable in direction " + direction.name +
                         (mujoco_warnings.empty() ? "" : ": " + mujoco_warnings);
        return report;
      }
      direction.load *= load;
      direction.shift = shift;
      direction.turn = turn;
      direction.held = direction.shift < max_shift_ && direction.turn < max_turn_;
    }
    report.status = HoldReport::Status::held;  // Validator::judge weighs the directions
    return report;
  }

 private:
  // The state at the grasp: every joint at its value, the servos at the targets, the
  // object at rest where it is.
  void start(const HoldCase& grasp, const mjModel& model, mjData& data) const {
    mj_resetData(&model, &data);
    for (std::size_t j = 0; j < grasp.tree.joints.size(); ++j) {
      const ArticulatedJoint& joint = grasp.tree.joints[j];
      const auto value = [&](const Eigen::VectorXd& q) {
        return sim_unit(joint) * (joint.multiplier * q[static_cast<Eigen::Index>(joint.variable)] + joint.offset);
      };
      const int id = mj_name2id(&model, mjOBJ_JOINT, joint_name(j).c_str());
      const bool open = targets_ == "open";
      data.qpos[model.jnt_qposadr[id]] = value(open ? grasp.pregrasp : grasp.grasp);
      if (joint.actuated)
        data.ctrl[mj_name2id(&model, mjOBJ_ACTUATOR, joint_name(j).c_str())] =
            value(open ? grasp.pregrasp : targets_ == "grasp" ? grasp.grasp : grasp.targets);
    }
    mj_forward(&model, &data);
  }

  double duration_ = 1.0, settle_ = 0.5, timestep_ = 0.001, contact_time_ = 0.004, load_ = 0.0, max_shift_ = 20.0,
         max_turn_ = 15.0;
  std::string directions_ = "+x -x +y -y +z -z", targets_ = "squeeze";
};

}  // namespace

REACHGRASP_PLUGIN(validator, mujoco, "whether a grasp holds its object against loads, in MuJoCo", MujocoValidator)
