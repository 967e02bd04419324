// Bad input, as a user meets it: exit 2, a message naming the problem and where, and
// no result files. Plus the plugin listing and the command's own options.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include <gtest/gtest.h>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* name;
  std::vector<std::string> extra_args;  // added after `run EXPERIMENT`
  std::vector<std::string> expected;    // substrings of the message
  std::string experiment_text;          // if set, the experiment file to use instead of ex1a
  std::string object_file_text;         // if set, written as object.txt beside it
};

const std::string kEx1a = "ex1a_rectangle_open6.1";

std::string polygon_experiment(const std::string& shape) {
  return "[object]\nshape = " + shape + "\nfile = object.txt\n[contact]\nfriction = 0.5\n"
         "[hand]\nplugin = two_finger_opening\n";
}

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class RejectsBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RejectsBadInput, WithExit2AMessageAndNoFiles) {
  const BadInput& c = GetParam();
  const fs::path dir = scratch_directory(std::string("bad_") + c.name);
  std::string experiment = paper_experiment(kEx1a);
  if (!c.experiment_text.empty()) {
    experiment = (dir / "experiment.ini").string();
    std::ofstream(experiment) << c.experiment_text;
  }
  if (!c.object_file_text.empty()) std::ofstream(dir / "object.txt") << c.object_file_text;
  const fs::path out = dir / "out";
  std::vector<std::string> args = {"run", experiment, "--out", out.string()};
  args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
  const CommandResult result = run_command(args);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  for (const std::string& text : c.expected) EXPECT_NE(result.err.find(text), std::string::npos)
      << "message lacks '" << text << "':\n" << result.err;
  EXPECT_FALSE(fs::exists(out)) << "bad input left output behind";
  EXPECT_TRUE(result.out.empty()) << result.out;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cli, RejectsBadInput,
    ::testing::Values(
        BadInput{"unknown_plugin", {"--set", "hand.plugin=nope"}, {"unknown hand plugin 'nope'", "two_finger_opening", "--set"}},
        BadInput{"unknown_plugin_in_file", {}, {"experiment.ini:2", "unknown fc_test plugin 'hull' (did you mean 'qhull'?)"},
                 "[fc_test]\nplugin = hull\n[object]\nshape = rectangle\n[hand]\nplugin = two_finger_opening\n"},
        BadInput{"unknown_key", {"--set", "hand.max_openin=3"}, {"[hand] unknown key 'max_openin' (did you mean 'max_opening'?)"}},
        BadInput{"unknown_key_in_file", {}, {"experiment.ini:4", "[object] unknown key 'widht' (did you mean 'width'?)"},
                 "[object]\nshape = rectangle\n\nwidht = 3\n[hand]\nplugin = two_finger_opening\n"},
        BadInput{"unknown_section", {}, {"experiment.ini:1", "unknown section [objects] (did you mean 'object'?)"}, "[objects]\nshape = rectangle\n"},
        BadInput{"unknown_section_override", {"--set", "Serach.seed=3"}, {"--set Serach.seed=3: unknown section 'Serach' (did you mean 'search'?)"}},
        BadInput{"unrelated_key", {"--set", "hand.colour=3"}, {"[hand] unknown key 'colour' (known keys: plugin, max_opening)"}},
        BadInput{"wrong_type", {"--set", "hand.max_opening=wide"}, {"[hand] max_opening = wide", "expected a number"}},
        BadInput{"wrong_type_integer", {"--set", "object.points=2.5"}, {"[object] points = 2.5", "integer"}},
        BadInput{"negative_integer", {"--set", "search.max_iterations=-5"}, {"max_iterations = -5", "non-negative integer"}},
        BadInput{"negative_friction", {"--set", "contact.friction=-0.1"}, {"[contact] friction = -0.1", ">= 0"}},
        BadInput{"nan_friction", {"--set", "contact.friction=nan"}, {"[contact] friction = nan", "finite"}},
        BadInput{"infinite_friction", {"--set", "contact.friction=inf"}, {"[contact] friction = inf", "finite"}},
        BadInput{"invalid_plugin_option", {"--set", "hand.max_opening=-1"}, {"[hand] max_opening = -1", "> 0"}},
        BadInput{"too_few_points", {"--set", "object.points=3"}, {"points", "too few points"}},
        BadInput{"too_many_points", {"--set", "object.points=100000000"}, {"points = 100000000", "too many points"}},
        BadInput{"object_file_is_a_device", {"--set", "object.file=/dev/zero"},
                 {"/dev/zero", "not a regular file"}, polygon_experiment("polygon")},
        BadInput{"key_not_for_shape", {"--set", "object.a=3"}, {"a", "does not apply to shape rectangle"}},
        BadInput{"negative_thickness", {"--set", "object.thickness=-1"}, {"[object] thickness = -1", "length > 0"}},
        BadInput{"normal_tolerance_out_of_range", {"--set", "search.normal_tolerance=0"},
                 {"[search] normal_tolerance = 0", "(0, 180]"}},
        BadInput{"negative_penetration_tolerance", {"--set", "search.penetration_tolerance=-1"},
                 {"[search] penetration_tolerance = -1", ">= 0"}},
        BadInput{"check_not_a_bool", {"--set", "search.check_normal=maybe"}, {"check_normal = maybe", "true or false"}},
        BadInput{"support_plane_under_a_contour", {"--set", "environment.plane=z"},
                 {"[environment] plane = z", "none for a planar object"}},
        BadInput{"support_plane_not_an_axis", {}, {"experiment.ini:6: [environment] plane = 0 0 0", "not all zero"},
                 "[object]\nshape = sphere\n[hand]\nplugin = free_fingertips\n[environment]\nplane = 0 0 0\n"},
        BadInput{"support_plane_negative_gap", {"--set", "environment.gap=-1"},
                 {"[environment] gap = -1", "finite distance >= 0"},
                 "[object]\nshape = sphere\n[hand]\nplugin = free_fingertips\n[environment]\nplane = z\n"},
        BadInput{"negative_mass", {"--set", "task.mass=-1"}, {"[task] mass = -1", "finite mass >= 0"}},
        BadInput{"torsion_on_a_contour", {"--set", "contact.torsion=1"},
                 {"[contact] torsion = 1", "no torsion key for a planar object"}},
        BadInput{"negative_torsion", {"--set", "contact.torsion=-1"}, {"[contact] torsion = -1", ">= 0"},
                 "[object]\nshape = sphere\n[hand]\nplugin = free_fingertips\n"},
        BadInput{"two_point_contacts_in_3d", {}, {"experiment.ini: [contact] torsion", "never force closure in 3-D"},
                 "[object]\nshape = sphere\n[hand]\nplugin = free_fingertips\nfingers = 2\n"},
        BadInput{"missing_object_file", {}, {"object.txt"}, polygon_experiment("polygon")},
        BadInput{"empty_object_file", {}, {"object.txt", "no vertices"}, polygon_experiment("polygon"), "# only a comment\n"},
        BadInput{"nan_vertex", {}, {"object.txt:2"}, polygon_experiment("polygon"), "0 0\nnan 1\n1 1\n"},
        BadInput{"too_few_vertices", {}, {"object.txt", "3"}, polygon_experiment("polygon"), "0 0\n1 1\n"},
        BadInput{"self_intersecting", {}, {"object.txt", "self-intersect"}, polygon_experiment("polygon"),
                 "0 0\n2 2\n2 0\n0 2\n"},
        BadInput{"outward_normals", {}, {"object.txt:1"}, polygon_experiment("point_file"),
                 "0 0 0 -1\n1 0 1 0\n1 1 0 1\n0 1 -1 0\n"},
        BadInput{"start_wrong_count", {"--set", "search.start=1,2,3"}, {"[search] start = 1,2,3", "expected 2 contacts"}},
        BadInput{"start_out_of_range", {"--set", "search.start=1,200"}, {"[search] start = 1,200", "out of range"}},
        BadInput{"bad_override", {"--set", "hand"}, {"--set hand", "section.key=value"}},
        BadInput{"wrong_abi", {"--plugin-path", REACHGRASP_TEST_PLUGIN_DIR, "--set", "hand.plugin=bad_abi"},
                 {"libreachgrasp_hand_bad_abi.so", "ABI version"}},
        BadInput{"fc_test_cannot_handle_the_hand",
                 {"--plugin-path", REACHGRASP_TEST_PLUGIN_DIR},
                 {"experiment.ini:6: [fc_test] plugin = two_finger_antipodal",
                  "cannot decide grasps of [hand] plugin = free_fingertips",
                  "two planar frictional contacts only (got 3 contacts"},
                 "[object]\nshape = rectangle\n[hand]\nplugin = free_fingertips\n[fc_test]\n"
                 "plugin = two_finger_antipodal\n"},
        BadInput{"no_factory", {"--plugin-path", REACHGRASP_TEST_PLUGIN_DIR, "--set", "hand.plugin=no_factory"},
                 {"libreachgrasp_hand_no_factory.so", "reachgrasp_create_plugin"}}),
    [](const auto& info) { return std::string(info.param.name); });

// A hand and an object ten times apart in size or more run, with a warning naming the
// file and the keys to look at, on standard error and in result.json: the SAH (about 250 mm
// across) on a ball of radius 4 m, as a mesh in metres read as millimetres would be. The
// same hand on a 40 mm ball gets none.
TEST(Cli, AHandAndAnObjectTenTimesApartInSizeAreWarnedOf) {
  const fs::path dir = scratch_directory("size_warning");
  for (const double radius : {4000.0, 40.0}) {
    std::ofstream(dir / "ball.ini") << "[object]\nshape = sphere\nradius = " << radius << "\n[hand]\nplugin = sah\n"
                                    << "[search]\nmax_evaluations = 3\n";
    const CommandResult r = run_command({"run", (dir / "ball.ini").string(), "--out", (dir / "out").string()});
    EXPECT_NE(r.exit_code, 2) << r.err;
    const auto result = nlohmann::json::parse(read_file(dir / "out" / "result.json"));
    const bool warned = r.err.find("warning: " + (dir / "ball.ini").string() + ": the hand spans") != std::string::npos;
    EXPECT_EQ(warned, radius > 1000.0) << r.err;
    EXPECT_EQ(result.contains("warnings"), radius > 1000.0);
    if (warned) EXPECT_NE(r.err.find("are [hand] scale and [object] unit and scale right?"), std::string::npos) << r.err;
    fs::remove_all(dir / "out");
  }
  fs::remove_all(dir);
}

// A URDF hand without contact angles touches at one point of each fingertip sphere: a
// warning says so and names the key, from `run` (and in result.json) and from `hand`;
// with them (the shipped file's), none.
TEST(Cli, AUrdfHandWithoutContactAnglesIsWarnedOf) {
  const fs::path dir = scratch_directory("angle_warning");
  const std::string experiment = std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/box_gripper.ini";
  for (const bool angles : {false, true}) {
    std::vector<std::string> set = {"--set", "search.max_evaluations=1"};
    if (!angles) set.insert(set.end(), {"--set", "hand.contact_angles="});
    std::vector<std::string> run = {"run", experiment, "--out", (dir / "out").string()};
    run.insert(run.end(), set.begin(), set.end());
    const CommandResult r = run_command(run);
    EXPECT_NE(r.exit_code, 2) << r.err;
    const bool warned = r.err.find("[hand]: no contact_angles: each fingertip touches only at the point") != std::string::npos;
    EXPECT_EQ(warned, !angles) << r.err;
    EXPECT_EQ(nlohmann::json::parse(read_file(dir / "out" / "result.json")).contains("warnings"), !angles);
    std::vector<std::string> hand = {"hand", experiment};
    if (!angles) hand.insert(hand.end(), {"--set", "hand.contact_angles="});
    const CommandResult h = run_command(hand);
    EXPECT_EQ(h.exit_code, 0) << h.err;
    EXPECT_EQ(h.err.find("no contact_angles") != std::string::npos, !angles) << h.err;
    fs::remove_all(dir / "out");
  }
  fs::remove_all(dir);
}

TEST(Cli, MissingExperimentFileIsBadInput) {
  const CommandResult result = run_command({"run", "/nonexistent/nowhere.ini", "--out", "/tmp/reachgrasp_never"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("nowhere.ini: no such file; expected the experiment file"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists("/tmp/reachgrasp_never"));
}

TEST(Cli, CheckRejectsContactsOfTheWrongCountOrOutOfRange) {
  const CommandResult count = run_command({"check", paper_experiment(kEx1a), "--contacts", "1,2,3"});
  EXPECT_EQ(count.exit_code, 2);
  EXPECT_NE(count.err.find("--contacts 1,2,3: expected 2 contacts"), std::string::npos) << count.err;
  const CommandResult range = run_command({"check", paper_experiment(kEx1a), "--contacts", "5,200"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_NE(range.err.find("contact 200 is out of range"), std::string::npos) << range.err;
  // 2^32 + 33 must not wrap around to contact 33.
  const CommandResult trailing = run_command({"check", paper_experiment(kEx1a), "--contacts", "33,125,"});
  EXPECT_EQ(trailing.exit_code, 2);
  EXPECT_NE(trailing.err.find("a trailing comma"), std::string::npos) << trailing.err;
  const CommandResult trailing_start =
      run_command({"run", paper_experiment(kEx1a), "--set", "search.start=33,125,", "--out", "/tmp/reachgrasp_never"});
  EXPECT_EQ(trailing_start.exit_code, 2);
  EXPECT_NE(trailing_start.err.find("a trailing comma"), std::string::npos) << trailing_start.err;
  const CommandResult huge = run_command({"check", paper_experiment(kEx1a), "--contacts", "4294967329,125"});
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_NE(huge.err.find("out of range"), std::string::npos) << huge.err;
  const CommandResult text = run_command({"check", paper_experiment(kEx1a), "--contacts", "5,x"});
  EXPECT_EQ(text.exit_code, 2);
  EXPECT_NE(text.err.find("non-negative integers"), std::string::npos) << text.err;
  EXPECT_TRUE(count.out.empty() && range.out.empty() && text.out.empty());
}

// μ → ∞ is the limit of large μ: a grasp straight across two parallel faces stays FC
// for every FC test (at μ = 1e10 all four said not FC or degenerate: the cone edges'
// normal parts, 1e-10, fell below their tolerance).
TEST(Cli, AHugeFrictionGivesTheVerdictOfALargeOne) {
  for (const char* plugin : {"qhull", "lp", "facet_enumeration", "two_finger_antipodal"}) {
    std::optional<double> epsilon;
    for (const char* friction : {"1e4", "1e10", "1e300"}) {
      const CommandResult r = run_command({"check", paper_experiment(kEx1a), "--contacts", "33,125", "--set",
                                           std::string("contact.friction=") + friction, "--set",
                                           std::string("fc_test.plugin=") + plugin});
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const nlohmann::json report = nlohmann::json::parse(r.out);
      EXPECT_EQ(report["fc_status"], "force_closure") << plugin << " at mu = " << friction;
      if (epsilon) EXPECT_EQ(report["epsilon"].get<double>(), *epsilon) << plugin << " at mu = " << friction;
      epsilon = report["epsilon"].get<double>();
    }
  }
}

TEST(Cli, PluginsListsTheFourPluginsEachFromItsOwnLibrary) {
  const CommandResult result = run_command({"plugins"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* line : {"[hand] plugin = two_finger_opening", "[fc_test] plugin = qhull",
                           "[sampler] plugin = grid", "[ik] plugin = closed_form"})
    EXPECT_NE(result.out.find(line), std::string::npos) << line << "\n" << result.out;
  for (const char* library : {"libreachgrasp_hand_two_finger_opening.so", "libreachgrasp_fc_test_qhull.so",
                              "libreachgrasp_sampler_grid.so", "libreachgrasp_ik_closed_form.so"})
    EXPECT_NE(result.out.find(library), std::string::npos) << library;
  // Options are listed with their defaults as an experiment file writes them (issue 15:
  // they read `--max_opening arg (=6.1)`), a key without a default as `key =`.
  EXPECT_NE(result.out.find("\n    max_opening = 6.1  L, largest distance"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("\n    urdf =   "), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find("--max_opening"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find(" arg"), std::string::npos) << result.out;
}

TEST(Cli, PluginsRefusesABrokenLibraryInTheSearchPathNamingIt) {
  const CommandResult result = run_command({"plugins", "--plugin-path", REACHGRASP_TEST_PLUGIN_DIR});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("libreachgrasp_hand_bad_abi.so"), std::string::npos) << result.err;
}

// Issue 15: a hand whose Jacobian had the wrong number of rows failed every IK start
// inside the solver; the walk went on with every cost infinite and ended "exhausted" (in
// an earlier round, exit 0), never naming the hand. Now the search ends with plugin_error
// and the hand's broken entry point before any IK, whichever solver would run, and
// `check` refuses it as bad input.
TEST(Cli, AHandWithAJacobianOfTheWrongSizeEndsTheSearchNamingIt) {
  const fs::path dir = scratch_directory("wrong_jacobian");
  const fs::path experiment = dir / "experiment.ini";
  std::ofstream(experiment) << "[object]\nshape = rectangle\n[contact]\nfriction = 0.5\n[hand]\nplugin = wrong_jacobian\n";
  const std::string message = "hand 'wrong_jacobian': forward_kinematics: a Jacobian is not 6 x 6";
  for (const char* ik : {"lm", "ceres", "nlopt"}) {
    const fs::path out = dir / ik;
    const CommandResult r = run_command({"run", experiment.string(), "--plugin-path", REACHGRASP_TEST_PLUGIN_DIR,
                                         "--set", std::string("ik.plugin=") + ik, "--out", out.string()});
    EXPECT_EQ(r.exit_code, 1) << ik << ": " << r.err;
    EXPECT_NE(r.out.find("not found (plugin_error): " + message), std::string::npos) << ik << ": " << r.out;
    const auto result = nlohmann::json::parse(read_file(out / "result.json"));
    EXPECT_EQ(result["search"]["termination"], "plugin_error") << ik;
    EXPECT_EQ(result["search"]["evaluations"], 0) << ik << ": no IK call";
  }
  const CommandResult check = run_command({"check", experiment.string(), "--plugin-path", REACHGRASP_TEST_PLUGIN_DIR,
                                           "--set", "ik.plugin=lm", "--contacts", "10,110"});
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_NE(check.err.find(message), std::string::npos) << check.err;
  fs::remove_all(dir);
}

// Issue 15: a long run showed nothing until it ended. On a terminal (script(1) gives it
// one) a search longer than a second shows a progress line, cleared before the summary;
// elsewhere (a pipe, a log) nothing.
TEST(Cli, ALongRunShowsItsProgressOnATerminalOnly) {
  const fs::path dir = scratch_directory("progress");
  const std::vector<std::string> args = {"run", paper_experiment("ex3_sah_rectangle"), "--set", "search.reach_tolerance=1e-4",
                                         "--set", "search.finger_tolerance=1e-4", "--set", "search.max_seconds=2",
                                         "--out", (dir / "out").string()};
  std::string command = quote(REACHGRASP_COMMAND);
  for (const std::string& arg : args) command += " " + quote(arg);
  const fs::path typescript = dir / "typescript";
  const int status = std::system(("script -qec " + quote(command) + " " + quote(typescript.string()) + " >/dev/null").c_str());
  ASSERT_EQ(WEXITSTATUS(status), 1) << "not found within the 2 s";
  std::ifstream file(typescript);
  const std::string shown((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(shown.find("\rsearching: "), std::string::npos) << shown;
  EXPECT_NE(shown.find(" ICRS, "), std::string::npos) << shown;
  EXPECT_NE(shown.find("\r\033[Knot found (time_limit)"), std::string::npos) << "the line cleared first:\n" << shown;
  const CommandResult piped = run_command(args);
  EXPECT_EQ(piped.exit_code, 1);
  EXPECT_EQ(piped.err.find("searching:"), std::string::npos) << piped.err;
  fs::remove_all(dir);
}

// `run` states its outcome once: found and the grasp, or why not and the cheapest grasp.
TEST(Cli, RunSummarisesItsOutcomeInOneStatement) {
  const std::string out = "/tmp/reachgrasp_e2e_summary_" + std::to_string(::getpid());
  const CommandResult found = run_command({"run", paper_experiment(kEx1a), "--out", out});
  EXPECT_EQ(found.exit_code, 0);
  EXPECT_EQ(found.out.rfind("found: grasp (44, 122), R = ", 0), 0u) << found.out;
  EXPECT_EQ(found.out.find("(44, 122)"), found.out.rfind("(44, 122)")) << "the grasp said twice: " << found.out;
  const CommandResult stopped =
      run_command({"run", paper_experiment(kEx1a), "--set", "hand.max_opening=2", "--set", "search.max_evaluations=1", "--out", out});
  EXPECT_EQ(stopped.exit_code, 1);
  EXPECT_EQ(stopped.out.rfind("not found (evaluation_limit): stopped after max_evaluations = 1. Cheapest grasp evaluated (", 0), 0u)
      << stopped.out;
  std::filesystem::remove_all(out);
}

TEST(Cli, HelpVersionAndUnknownCommand) {
  EXPECT_EQ(run_command({"--help"}).exit_code, 0);
  const CommandResult version = run_command({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("reachgrasp "), std::string::npos);
  EXPECT_NE(version.out.find("\nprefix: "), std::string::npos) << version.out;
  EXPECT_NE(version.out.find("\nplugin path: "), std::string::npos) << version.out;
  const CommandResult unknown = run_command({"fly"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'fly'"), std::string::npos);
  EXPECT_EQ(run_command({}).exit_code, 2);
  EXPECT_EQ(run_command({"run", paper_experiment(kEx1a), "--frobnicate"}).exit_code, 2);
}

}  // namespace
}  // namespace reachgrasp::testing
