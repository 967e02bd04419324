#pragma once
// One grasp problem's immutable data (DESIGN §1.1, §1.2, §1.5), of either dimension: the
// contact candidates, their primitive wrenches, the exact quality and ICRS of a grasp, and
// the solid the hand must not enter. The planar problem is here; the 3-D one
// (spatial_problem.hpp, in reachgrasp_qhull) judges grasps by qhull's 6-D hull.

#include <string>

#include <Eigen/Core>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/independent_contact_regions.hpp"
#include "reachgrasp/object.hpp"
#include "reachgrasp/prism.hpp"
#include "reachgrasp/solid.hpp"
#include "reachgrasp/support_plane.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

class PlanarProblem;
struct TriangleMesh;  // mesh.hpp

// What the search, the check of a grasp and the outputs read of a problem: built once, at
// load, shared read-only (const calls are thread-safe). Neither copied nor moved (its parts
// refer to each other); hold it by pointer.
class GraspProblem {
 public:
  virtual ~GraspProblem();
  GraspProblem(const GraspProblem&) = delete;
  GraspProblem& operator=(const GraspProblem&) = delete;

  // The contact candidates (points, inward normals, neighbour graph), object frame, whose
  // origin is the centre of mass.
  virtual const ContactSurface& surface() const = 0;
  // Coulomb μ and the cone's linearisation (FrictionModel: 2 edges in the plane, m in 3-D).
  virtual const FrictionModel& friction() const = 0;
  // ρ of the wrenches' torques (DESIGN §1.2): the largest distance from the centre of mass
  // to a contact candidate.
  virtual double torque_scale() const = 0;
  // Human-readable origin, e.g. "rectangle 12 x 6, 200 points".
  virtual const std::string& description() const = 0;
  // The planar problem (its contour, wrenches and prism), or null for a 3-D one.
  virtual const PlanarProblem* planar() const { return nullptr; }
  // The solid the hand's bodies are checked against, or null (checks 3 and 5 then do not
  // apply).
  virtual const Solid* solid() const { return nullptr; }
  // The support plane the object stands on (DESIGN §1.1), or null: no environment.
  virtual const SupportPlane* support() const { return nullptr; }
  // A 3-D object's closed mesh, whose vertices are the contact candidates; null for a
  // contour.
  virtual const TriangleMesh* mesh() const { return nullptr; }

  // The primitive wrenches of a grasp (contacts < size()): dimension() x (n m), grouped by
  // finger, as primitive_wrenches gives them.
  virtual void grasp_wrenches(const Grasp& grasp, Eigen::MatrixXd& out) const = 0;
  // FC and Ferrari–Canny ε of a grasp by the framework's exact hull.
  virtual GraspQuality quality(const Grasp& grasp) const = 0;
  // The ICRS around a seed (DESIGN §1.4), quality_ratio in (0, 1].
  virtual IndependentContactRegions regions(const Grasp& seed, double quality_ratio) const = 0;

  std::size_t size() const { return surface().size(); }
  std::size_t dimension() const { return friction().dimension(surface()); }
  std::size_t wrenches_per_contact() const { return friction().wrenches_per_contact(surface()); }
  // The contacts of a grasp, as an FC test sees them beside its wrenches.
  GraspContacts grasp_contacts(const Grasp& grasp) const;
  // A test's verdict on a grasp, given its wrenches and contacts (never throws).
  FcResult evaluate(const ForceClosureTest& test, const Grasp& grasp) const;

 protected:
  GraspProblem() = default;
};

// A planar object (its contour's points), its wrenches for one friction coefficient and
// its solid, the prism of `thickness` over the contour. Quality and ICRS by PlanarHull.
class PlanarProblem final : public GraspProblem {
 public:
  // friction: Coulomb μ, finite and >= 0; thickness: > 0 (std::invalid_argument else).
  PlanarProblem(Object object, double friction, double thickness)
      : object_(std::move(object)), friction_{friction}, wrenches_(object_, friction),
        solid_(object_.points(), thickness) {}

  const Object& object() const { return object_; }
  const WrenchModel& wrenches() const { return wrenches_; }

  const ContactSurface& surface() const override { return object_.surface(); }
  const FrictionModel& friction() const override { return friction_; }
  double torque_scale() const override { return object_.torque_scale(); }
  const std::string& description() const override { return object_.description(); }
  const PlanarProblem* planar() const override { return this; }
  const Prism* solid() const override { return &solid_; }
  void grasp_wrenches(const Grasp& grasp, Eigen::MatrixXd& out) const override;
  GraspQuality quality(const Grasp& grasp) const override;
  IndependentContactRegions regions(const Grasp& seed, double quality_ratio) const override;

 private:
  Object object_;
  FrictionModel friction_;
  WrenchModel wrenches_;
  Prism solid_;
};

}  // namespace reachgrasp
