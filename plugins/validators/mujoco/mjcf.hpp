#pragma once
// The MJCF scene of a hold check: the hand's articulation with its palm fixed at the
// grasp's wrist pose, position servos on its actuated joints, and the object as a free
// body of the given mass. Lengths in metres (the framework's object units are mm).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "reachgrasp/validator.hpp"

namespace reachgrasp::mujoco_validator {

// How the object is built (scene_xml): its convex hull when it is convex, else a shell of
// convex pieces, one per flat patch of faces (flat_patches), each the hull of the patch's
// vertices and their copies this far inside (mm): the surface within 0.1 mm, the inside
// hollow.
inline constexpr double kShellThickness = 2.0;
inline constexpr std::size_t kMaxPatchFaces = 256;

// The mesh's faces in patches of neighbours (by edges, facing the same side as the first),
// each convex and flat: every vertex of a patch within kShellThickness behind every face
// of it and not beyond one (1e-6 of the mesh's size). A face of zero area is in none.
std::vector<std::vector<std::uint32_t>> flat_patches(const TriangleMesh& mesh);

// The name of joint j of the articulation, of its servo, and of the object's body, in the scene.
std::string joint_name(std::size_t j);
inline constexpr const char* kObjectBody = "object";
// A joint's value in the scene (rad, or m) per unit of the articulation's.
double sim_unit(const ArticulatedJoint& joint);

// The scene as MJCF text, its servos of the case's stiffness; timestep and the contacts'
// time constant (MuJoCo's solref, critically damped) in s. A shell keeps only the pieces
// within `reach` (mm) of a hand body at the grasp: those it can meet while the object
// stays within the thresholds.
std::string scene_xml(const HoldCase& grasp, double timestep, double contact_time, double reach);

// Whether every vertex of the mesh is on the inner side of every face's plane, within
// 1e-6 of its size: then its hull is it.
bool is_convex(const TriangleMesh& mesh);

}  // namespace reachgrasp::mujoco_validator
