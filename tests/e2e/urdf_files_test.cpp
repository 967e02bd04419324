// Bad URDFs and hand specs (issue 13): each refused with exit 2, nothing written, and a
// message that names the file and the element at fault. A small two-finger gripper is
// the valid base; each case breaks one thing of it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;

// Two fingers on a palm, each a revolute joint and a tip link with a 5 mm sphere; the
// palm has a collision box and a collision mesh.
std::string gripper(const std::string& left_joint_extra = "", const std::string& limit = "lower=\"-1\" upper=\"1\"",
                    const std::string& mesh = "palm.obj") {
  return R"(<robot name="gripper">
  <link name="palm">
    <collision><geometry><box size="0.02 0.06 0.02"/></geometry></collision>
    <collision><geometry><mesh filename=")" + mesh + R"("/></geometry></collision>
  </link>
  <joint name="left" type="revolute"><parent link="palm"/><child link="left_link"/>
    <origin xyz="0 0.02 0.01"/><axis xyz="1 0 0"/><limit )" + limit + R"( effort="1" velocity="1"/>)" +
         left_joint_extra + R"(</joint>
  <link name="left_link"/>
  <joint name="left_tip_joint" type="fixed"><parent link="left_link"/><child link="left_tip"/><origin xyz="0 0 0.05"/></joint>
  <link name="left_tip"><collision><geometry><sphere radius="0.005"/></geometry></collision></link>
  <joint name="right" type="revolute"><parent link="palm"/><child link="right_link"/>
    <origin xyz="0 -0.02 0.01"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="right_link"/>
  <joint name="right_tip_joint" type="fixed"><parent link="right_link"/><child link="right_tip"/><origin xyz="0 0 0.05"/></joint>
  <link name="right_tip"><collision><geometry><sphere radius="0.005"/></geometry></collision></link>
</robot>
)";
}

const char* kPalmMesh = "v -0.01 -0.01 0\nv 0.01 -0.01 0\nv 0 0.01 0\nv 0 0 0.01\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";

struct Case {
  std::string name;
  std::string urdf;
  std::string tip_links = "left_tip right_tip";
  std::vector<std::string> expected;  // in the message
  std::string couple = "";            // [hand] couple
};

class UrdfFiles : public ::testing::TestWithParam<Case> {};

TEST_P(UrdfFiles, AreRefusedNamingTheFileAndTheElement) {
  const Case& c = GetParam();
  const fs::path dir = scratch_directory("urdf_" + c.name);
  std::ofstream(dir / "hand.urdf") << c.urdf;
  std::ofstream(dir / "palm.obj") << kPalmMesh;
  std::ofstream(dir / "nan.obj") << "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n";
  std::ofstream(dir / "flat.obj") << "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0.01 0.01 0\nf 1 2 3\nf 2 4 3\n";
  std::ofstream(dir / "grip.ini") << "[object]\nshape = rectangle\nwidth = 30\nheight = 20\npoints = 100\n"
                                  << "[hand]\nplugin = urdf\nurdf = hand.urdf\nscale = 1000\nfingers = left right\n"
                                  << "tip_links = " << c.tip_links << "\ntip_normal = z\n"
                                  << (c.couple.empty() ? "" : "couple = " + c.couple + "\n") << "[ik]\nplugin = lm\n";
  const CommandResult r = run_command({"run", (dir / "grip.ini").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  for (const std::string& part : c.expected) EXPECT_NE(r.err.find(part), std::string::npos) << part << " in: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written";
  fs::remove_all(dir);
}

const std::string kFile = "hand.urdf";

INSTANTIATE_TEST_SUITE_P(
    Hands, UrdfFiles,
    ::testing::Values(
        Case{"missing_tip_link", gripper(), "left_tip thumb_tip",
             {"grip.ini:", "[hand] tip_links", "tip link 'thumb_tip'", kFile, "has no such link"}},
        Case{"misspelt_tip_link", gripper(), "left_tip rihgt_tip",
             {"tip link 'rihgt_tip'", "has no such link (did you mean 'right_tip'?)"}},
        Case{"misspelt_coupling_master", gripper(), "left_tip right_tip",
             {"[hand] couple", "no such joint 'lfet' (did you mean 'left'?)"}, "right = lfet"},
        Case{"mimic_to_a_missing_joint", gripper("<mimic joint=\"ghost\" multiplier=\"1\"/>"), "left_tip right_tip",
             {"[hand] urdf", kFile, "joint 'left'", "<mimic joint=\"ghost\">", "no such joint"}},
        Case{"lower_above_upper", gripper("", "lower=\"1\" upper=\"-1\""), "left_tip right_tip",
             {"[hand] urdf", kFile, "joint 'left'", "<limit", "lower is above upper"}},
        Case{"cycle",
             R"(<robot name="loop"><link name="a"/><link name="b"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)",
             "a b", {"[hand] urdf", kFile, "not a valid URDF"}},
        Case{"missing_collision_mesh", gripper("", "lower=\"-1\" upper=\"1\"", "meshes/gone.obj"), "left_tip right_tip",
             {"[hand] urdf", kFile, "link 'palm', <collision> 2", "meshes/gone.obj", "no such file"}},
        Case{"mesh_with_nan_vertices", gripper("", "lower=\"-1\" upper=\"1\"", "nan.obj"), "left_tip right_tip",
             {"[hand] urdf", kFile, "link 'palm', <collision> 2", "nan.obj"}},
        Case{"flat_collision_mesh", gripper("", "lower=\"-1\" upper=\"1\"", "flat.obj"), "left_tip right_tip",
             {"[hand] urdf", kFile, "link 'palm', <collision> 2", "flat.obj", "bounds no solid"}},
        Case{"not_xml", "this is not a URDF", "left_tip right_tip", {"[hand] urdf", kFile, "not a valid URDF"}},
        Case{"a_chain_that_does_not_reach_the_tip", gripper(), "left_tip palm",
             {"[hand] tip_links", "tip link 'palm'", "no movable joint between the root link 'palm' and it"}},
        Case{"no_tip_for_a_finger", gripper(), "left_tip",
             {"[hand] tip_links", "expected one tip link per finger (2 fingers), got 1"}},
        Case{"couple_to_a_missing_joint", gripper(), "left_tip right_tip",
             {"grip.ini:", "[hand] couple", "couple 'right'", "no such joint 'ghost'"}, "right = ghost"},
        Case{"couple_of_a_fixed_joint", gripper(), "left_tip right_tip",
             {"[hand] couple", "joint 'left_tip_joint' is fixed"}, "left_tip_joint = left"},
        Case{"couple_cycle", gripper(), "left_tip right_tip", {"[hand] couple", "form a cycle"}, "right = left, left = right"},
        Case{"couple_not_a_formula", gripper(), "left_tip right_tip",
             {"[hand] couple", "expected 'JOINT = a * MASTER + b'", "right = 2 *"}, "right = 2 *"},
        // right in -1..1 rad needs left in -1 - pi .. 1 - pi: none of left's -1..1.
        Case{"couple_beyond_the_limits", gripper(), "left_tip right_tip",
             {"[hand] couple", "joint 'right' follows 'left'", "no value of it keeps both within their limits"},
             "right = 1 * left + 180"}),
    [](const auto& info) { return info.param.name; });

// `reachgrasp hand` on a hand file (no section headers) refuses it as `run` would, naming
// the file's line and key, and writes nothing.
TEST(UrdfFiles, TheHandCommandRefusesABadHandFileNamingItsLine) {
  const fs::path dir = scratch_directory("urdf_hand_command");
  std::ofstream(dir / "hand.urdf") << gripper();
  std::ofstream(dir / "palm.obj") << kPalmMesh;
  std::ofstream(dir / "hand.ini") << "urdf = hand.urdf\nscale = 1000\nfingers = left right\ntip_links = left_tip nope\n";
  const CommandResult r = run_command({"hand", (dir / "hand.ini").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("hand.ini:4: [hand] tip_links = left_tip nope"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_TRUE(r.out.empty()) << r.out;
  // The same file, the tip link overridden, is reported.
  const CommandResult fixed = run_command({"hand", (dir / "hand.ini").string(), "--set", "hand.tip_links=left_tip right_tip"});
  EXPECT_EQ(fixed.exit_code, 0) << fixed.err;
  EXPECT_NE(fixed.out.find("hand: urdf, 2 fingers: left right"), std::string::npos) << fixed.out;
  fs::remove_all(dir);
}

// A disc palm (a <cylinder> of radius 45 mm, 5 mm thick) stays a disc: the 32-sided prism
// that holds it, every vertex within 0.5 % beyond its radius and on its two faces, where
// the capsule over its axis (cylinders = capsule) would be a ball 90 mm across.
TEST(UrdfFiles, ACylinderStaysACylinder) {
  const fs::path dir = scratch_directory("urdf_disc");
  std::string urdf = gripper();
  const std::string palm_box = "<collision><geometry><box size=\"0.02 0.06 0.02\"/></geometry></collision>";
  urdf.replace(urdf.find(palm_box), palm_box.size(),
               "<collision><geometry><cylinder radius=\"0.045\" length=\"0.005\"/></geometry></collision>");
  std::ofstream(dir / "hand.urdf") << urdf;
  std::ofstream(dir / "palm.obj") << kPalmMesh;
  std::ofstream(dir / "hand.ini") << "urdf = hand.urdf\nscale = 1000\nfingers = left right\ntip_links = left_tip right_tip\n";
  for (const std::string cylinders : {"exact", "capsule"}) {
    const CommandResult r = run_command({"hand", (dir / "hand.ini").string(), "--out", (dir / cylinders).string(), "--set",
                                         "hand.cylinders=" + cylinders});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json report = nlohmann::json::parse(read_file(dir / cylinders / "hand.json"));
    const nlohmann::json& palm = report["rest"]["hand"]["bodies"].at(report["rest"]["hand"]["bodies"].size() - 2);
    ASSERT_EQ(palm["name"], "palm#1");
    if (cylinders == "capsule") {
      EXPECT_EQ(palm["shape"], "capsule");
      EXPECT_EQ(palm["radius"], 45.0);
      continue;
    }
    ASSERT_EQ(palm["shape"], "convex");
    EXPECT_EQ(palm["vertices"].size(), 64u);
    for (const auto& v : palm["vertices"]) {
      EXPECT_NEAR(std::abs(v[2].get<double>()), 2.5, 1e-9);
      const double radial = std::hypot(v[0].get<double>(), v[1].get<double>());
      EXPECT_GE(radial, 45.0);
      EXPECT_LE(radial, 45.0 * 1.005);
    }
  }
  fs::remove_all(dir);
}

// A device or a pipe named as the URDF is refused at once, not read for ever.
TEST(UrdfFiles, ADeviceIsNotAUrdf) {
  const fs::path dir = scratch_directory("urdf_device");
  std::ofstream(dir / "grip.ini") << "[object]\nshape = rectangle\n[hand]\nplugin = urdf\nurdf = /dev/zero\n"
                                  << "fingers = a\ntip_links = a\n";
  const CommandResult r = run_command({"run", (dir / "grip.ini").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/dev/zero: no such file, or not a regular file"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// The valid gripper loads and runs (found or not, its exit is 0 or 1, never 2).
TEST(UrdfFiles, TheValidGripperRuns) {
  const fs::path dir = scratch_directory("urdf_valid");
  std::ofstream(dir / "hand.urdf") << gripper();
  std::ofstream(dir / "palm.obj") << kPalmMesh;
  std::ofstream(dir / "grip.ini") << "[object]\nshape = rectangle\nwidth = 30\nheight = 20\npoints = 100\n"
                                  << "[hand]\nplugin = urdf\nurdf = hand.urdf\nscale = 1000\nfingers = left right\n"
                                  << "tip_links = left_tip right_tip\ntip_normal = z\n[ik]\nplugin = lm\n"
                                  << "[search]\nmax_evaluations = 20\n";
  const CommandResult r = run_command({"run", (dir / "grip.ini").string(), "--out", (dir / "out").string()});
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err << r.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "result.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reachgrasp::testing
