// The subcommands fk and jacobian, their JSON, the common flags and the exit statuses.
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "json_keys.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

const std::string kThesisActuators = thesis_actuators_flag();
const std::string kFig5_2Pose = std::string("--pose ") + thesis::kFig5_2PoseText;

TEST(JacobianE2e, JsonHasTheDocumentedKeysAndTheThesisNumbers) {
  TempDir dir;
  const Outcome r = run(dir, "jacobian --json " + kFig5_2Pose);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"pose", "jacobian", "det_phi_q", "condition_number", "files"}));
  ASSERT_EQ(j["jacobian"].size(), 6u);
  ASSERT_EQ(j["jacobian"][0].size(), 6u);
  EXPECT_NEAR(j["jacobian"][0][3].get<double>(), 90.5164, 5e-5);
  EXPECT_NEAR(j["jacobian"][3][5].get<double>(), -303.8644, 5e-5);
  EXPECT_NEAR(j["jacobian"][4][4].get<double>(), -325.7180, 5e-5);
  EXPECT_EQ(j["jacobian"][2][2].get<double>(), -1.0);
  EXPECT_EQ(j["pose"][3].get<double>(), thesis::fig_5_2_pose()[3]);
  // docs/model.md "Singularities": -3.596089e7 mm^3 and 4.509585.
  EXPECT_NEAR(j["det_phi_q"].get<double>(), thesis::kFig5_2DetPhiQ, 5.0);
  EXPECT_NEAR(j["condition_number"].get<double>(), thesis::kFig5_2Condition, 5e-7);
  EXPECT_TRUE(j["files"].empty());
}

TEST(JacobianE2e, PoseWithCommasOrInBracketsIsTheSame) {
  TempDir dir;
  const Outcome commas = run(dir, "jacobian " + kFig5_2Pose);
  const Outcome brackets = run(dir, "jacobian --pose '[200 100 400 pi/6 0 0]'");
  const Outcome equals = run(dir, std::string("jacobian --pose=") + thesis::kFig5_2PoseText);
  EXPECT_EQ(commas.status, 0);
  EXPECT_EQ(commas.out, brackets.out);
  EXPECT_EQ(commas.out, equals.out);
  EXPECT_NE(commas.out.find("-303.8644"), std::string::npos);
}

TEST(JacobianE2e, UnreachablePoseIsOneWithNoJson) {
  TempDir dir;
  const Outcome r = run(dir, "jacobian --json --pose 0,0,1500,0,0,0");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("Pose unreachable: legs 1, 2, 3, 4, 5, 6: slider above its rail"), std::string::npos);
}

// The one pose check (docs/model.md "Workspace for a fixed orientation"): the floor and the base prism bound every
// command.
TEST(WorkspaceChecksE2e, APoseBelowTheFloorIsUnreachableEverywhere) {
  TempDir dir;
  const std::string reason = "a platform point is at or below the floor (the joint of leg ";
  for (const char* command : {"jacobian", "draw --no-images"}) {
    const Outcome r = run(dir, std::string(command) + " --pose 0,0,10,0.3,0,0");
    EXPECT_EQ(r.status, 1) << command;
    EXPECT_NE(r.err.find("Pose unreachable: " + reason), std::string::npos) << r.err;
  }
  dir.write("low.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n0.1,0,0,10,0.3,0,0\n");
  const Outcome ik = run(dir, "ik --trajectory low.csv");
  EXPECT_EQ(ik.status, 1);
  EXPECT_NE(ik.err.find("low.csv:3: pose [0.0000, 0.0000, 10.0000, 0.3000, 0.0000, 0.0000] unreachable: " + reason),
            std::string::npos)
      << ik.err;
}

// One reader and one policy for pose trajectory files (docs/interface.md "Files", "Exit status"):
// the same file gives the same status and the same message, naming file and line, from every
// command that reads one, and nothing is written.
TEST(TrajectoryFilesE2e, EveryCommandReadsATrajectoryTheSameWay) {
  TempDir dir;
  const char* commands[] = {"id", "video --no-images", "ik", "ball --no-images --controller off --time 0.2"};
  struct Case {
    std::string text, message;
    int status;
  };
  const std::string header = "t,x,y,z,rx,ry,rz\n";
  for (const Case& c : {
           Case{header + "0,0,0,400,0,0,0\n0.1,0,0,1500,0,0,0\n0.2,0,0,400,0,0,0\n",
                "f.csv:3: pose [0.0000, 0.0000, 1500.0000, 0.0000, 0.0000, 0.0000] unreachable: legs 1, 2, 3, 4, 5, "
                "6: slider above its rail; nothing written\n",
                1},
           Case{header + "0,0,0,400,0,0,0\n0.2,0,0,400,0,0,0\n0.1,0,0,400,0,0,0\n",
                "error: f.csv:4: t = 0.1 s does not come after the previous row's t = 0.2 s: the times must increase "
                "strictly\n",
                2},
           Case{header + "0,0,0,400,0,0,0\n0.1,0,0,400,nan,0,0\n0.2,0,0,400,0,0,0\n",
                "error: f.csv:3: column 5 (rx): 'nan' is not a finite number\n", 2},
           Case{header + "# only a comment\n", "error: f.csv: no rows (only the header, comments or blank lines)\n", 2},
           Case{"t,x,y,z,rx,ry\n0,0,0,400,0,0\n",
                "error: f.csv:1: the header must start with t,x,y,z,rx,ry,rz (column 7 is missing)\n", 2},
       }) {
    dir.write("f.csv", c.text);
    for (const char* command : commands) {
      std::filesystem::remove_all(dir / "out");
      const Outcome r = run(dir, std::string(command) + " --trajectory f.csv -o out");
      EXPECT_EQ(r.status, c.status) << command << ": " << c.text;
      EXPECT_EQ(r.err, c.message) << command;
      EXPECT_TRUE(!std::filesystem::exists(dir / "out") || entries(dir / "out") == 0) << command << ": nothing written";
    }
  }
}

TEST(WorkspaceChecksE2e, FkSaysWhenItsPoseIsOutsideTheWorkspace) {
  TempDir dir;
  const Outcome r = run(dir, "fk --actuators 1,2,3,4,5,6");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(
      r.err.find("warning: the pose found is outside the workspace: legs 1, 2, 3, 4, 5, 6: slider below its rail"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("note: fk_3d.png not written: the pose found is outside the workspace"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "hexaglide_output/fk_error.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output/fk_3d.png"));
}

TEST(WorkspaceChecksE2e, JacobianWarnsCloseToADirectSingularityOnly) {
  TempDir dir;
  EXPECT_EQ(run(dir, "jacobian " + kFig5_2Pose).err, "");
  // A pose found by a search of the workspace, where the scaled Phi_q has condition 850.
  const Outcome near = run(dir, "jacobian --pose 6,152,466,-0.59,0.8,-0.05");
  EXPECT_EQ(near.status, 0);
  EXPECT_EQ(near.err,
            "warning: the pose is close to a direct singularity: the scaled Phi_q has condition number 850.3 "
            "(above 100)\n");
  // The robot file's max_condition_number moves the warning: Fig. 5.2's pose is above 1.5.
  dir.write("strict.json", R"({"max_condition_number": 1.5})");
  const Outcome strict = run(dir, "--robot strict.json jacobian " + kFig5_2Pose);
  EXPECT_EQ(strict.status, 0);
  EXPECT_NE(strict.err.find("close to a direct singularity"), std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("(above 1.5)\n"), std::string::npos) << strict.err;
  dir.write("loose.json", R"({"max_condition_number": 1000})");
  EXPECT_EQ(run(dir, "--robot loose.json jacobian --pose 6,152,466,-0.59,0.8,-0.05").err, "");
}

TEST(FkE2e, HeightsNoPoseHasAreSaidSoAtOnce) {
  TempDir dir;
  SliderHeights z = thesis_example_heights();
  z[5] = 99999;
  const Outcome r = run(dir, "fk --no-images --actuators " + thesis::typed(z));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "iteration 0: error = 98843.4052 mm\n");
  EXPECT_NE(r.err.find("No pose has these heights: sliders 1 and 6 are 98589.3 mm apart, more than the 2357.2 mm"),
            std::string::npos)
      << r.err;
}

TEST(FkE2e, ATooSmallToleranceStagnatesAndSaysWhatCanBeMet) {
  TempDir dir;
  const Outcome r = run(dir, "fk --no-images --tolerance 1e-14 " + kThesisActuators);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the error stopped falling at the precision of double arithmetic"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a tolerance of at least "), std::string::npos) << r.err;
}

// Heights off every rail prove no pose away: the same heights converge at the default
// tolerance, so a tolerance below the precision floor is said to stagnate, not to have no pose.
TEST(FkE2e, StagnationOffTheRailsIsSaidAsSuch) {
  TempDir dir;
  const std::string heights = "fk --no-images --actuators 1,2,3,4,5,6";
  const Outcome found = run(dir, heights);
  ASSERT_EQ(found.status, 0) << found.err;
  EXPECT_NE(found.out.find("Converged in "), std::string::npos) << found.out;
  const Outcome r = run(dir, heights + " --tolerance 1e-14");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.find("No pose has these heights"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Forward kinematics failed: the iteration stagnated: the error stopped falling"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("; a tolerance of at least "), std::string::npos) << r.err;
}

TEST(FkE2e, JsonOfTheThesisExample) {
  TempDir dir;
  const Outcome r = run(dir, "fk --json --no-images " + kThesisActuators);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"pose", "actuators", "iterations", "errors", "converged", "reachable",
                                            "unreachable_reason", "files"}));
  EXPECT_EQ(j["reachable"], true);
  EXPECT_TRUE(j["unreachable_reason"].is_null());
  EXPECT_EQ(j["iterations"], 5);
  ASSERT_EQ(j["errors"].size(), 6u);
  EXPECT_NEAR(j["errors"][0].get<double>(), 652.05, 5e-3);
  EXPECT_LE(j["errors"][5].get<double>(), 1e-9);
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["actuators"][1].get<double>(), 1540.9);
  EXPECT_NEAR(j["pose"][2].get<double>(), 599.9865, 1e-4);
}

// Heights that FK solves but no robot pose has (every slider below its rail, the platform
// 754 mm below the floor): FK did its job (status 0), and the JSON says the pose is not
// reachable, with the pose check's reason, for a script to tell.
TEST(FkE2e, JsonSaysWhenTheSolvedPoseIsUnreachable) {
  TempDir dir;
  const Outcome r = run(dir, "fk --json --no-images --actuators 1,2,3,4,5,6");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["converged"], true);
  EXPECT_LT(j["pose"][2].get<double>(), 0.0);
  EXPECT_EQ(j["reachable"], false);
  EXPECT_EQ(j["unreachable_reason"], "legs 1, 2, 3, 4, 5, 6: slider below its rail");
  EXPECT_NE(
      r.err.find("warning: the pose found is outside the workspace: legs 1, 2, 3, 4, 5, 6: slider below its rail"),
      std::string::npos)
      << r.err;
}

// From a start near the solution: the first error is that of the start, computed here, and
// the solve ends at the same pose in fewer steps.
TEST(FkE2e, InitialPoseStartsTheIterationThere) {
  TempDir dir;
  const Pose start(230, 80, 590, 0.2, -0.3, 0.05);
  const Outcome from_start =
      run(dir, "fk --json --no-images --initial-pose " + thesis::typed(start) + " " + kThesisActuators);
  ASSERT_EQ(from_start.status, 0) << from_start.err;
  const Outcome from_reference = run(dir, "fk --json --no-images " + kThesisActuators);
  ASSERT_EQ(from_reference.status, 0) << from_reference.err;
  const json a = json::parse(from_start.out), b = json::parse(from_reference.out);
  EXPECT_EQ(a["converged"], true);
  EXPECT_EQ(a["errors"][0].get<double>(), (inverse_kinematics(Robot(), start).z - thesis_example_heights()).norm());
  EXPECT_LT(a["iterations"].get<int>(), b["iterations"].get<int>());
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(a["pose"][k].get<double>(), b["pose"][k].get<double>(), 1e-9) << k;
}

TEST(FkE2e, SeedMethodNeedsMoreSteps) {
  TempDir dir;
  const Outcome r = run(dir, "fk --json --no-images --method seed --tolerance 1e-6 " + kThesisActuators);
  ASSERT_EQ(r.status, 0) << r.err;
  // docs/model.md: the thesis' damped method divides the error by 3 a step, 19 steps to 1e-6 mm.
  EXPECT_EQ(json::parse(r.out)["iterations"], 19);
}

TEST(FkE2e, NotConvergedIsOneAndSaysWhy) {
  TempDir dir;
  const Outcome r = run(dir, "fk --json --no-images --max-iterations 2 " + kThesisActuators);
  EXPECT_EQ(r.status, 1);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["converged"], false);
  EXPECT_EQ(j["reachable"], false);
  EXPECT_EQ(j["unreachable_reason"], "forward kinematics did not converge");
  EXPECT_EQ(j["errors"].size(), 3u);
  EXPECT_NE(r.err.find("did not converge within the iteration limit"), std::string::npos) << r.err;
}

TEST(FkE2e, HeightsOffTheRailsWarnButSolve) {
  TempDir dir;
  const Outcome r = run(dir, "fk --no-images --actuators 1900,1157.646,1157.646,1157.646,1157.646,1157.646");
  EXPECT_NE(r.err.find("warning: actuator 1 (1900.0000 mm) is outside the rails (300.0 to 1800.0 mm)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("iteration 0: error = "), std::string::npos);
}

TEST(FkE2e, BadSolverFlagsAreTwo) {
  TempDir dir;
  struct Case {
    std::string flags;
    std::string message;
  };
  for (const Case& c :
       {Case{"--tolerance -1", "--tolerance: must be positive, got -1"}, Case{"--tolerance nan", "--tolerance: "},
        Case{"--max-iterations 0", "--max-iterations: must be from 1 to 100000, got 0"},
        Case{"--max-iterations 1e9", "--max-iterations: must be from 1 to 100000"},
        Case{"--max-iterations 2.5", "--max-iterations: must be a whole number, got 2.5"},
        Case{"--method fast", "--method"}, Case{"--initial-pose 5000,0,400,0,0,0", "the initial pose"}}) {
    const Outcome r = run(dir, "fk --no-images " + c.flags + " " + kThesisActuators);
    EXPECT_EQ(r.status, 2) << c.flags;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.flags << " -> " << r.err;
  }
  EXPECT_EQ(run(dir, "fk").status, 2);
  EXPECT_EQ(run(dir, "fk --actuators 1,2,3").status, 2);
  EXPECT_EQ(run(dir, "fk --actuators 1,2,3,4,5,6 --actuators-file x.csv").status, 2);
}

TEST(CommonFlagsE2e, BadFlagsAndSubcommandsAreTwo) {
  TempDir dir;
  for (const char* args : {"bogus", "jacobian --bogus", "--width 0 jacobian", "jacobian --height 100000",
                           "jacobian --width abc", "jacobian --pose 1,2", "jacobian --pose"}) {
    const Outcome r = run(dir, args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

// Outputs that cannot be written are status 3 (docs/interface.md "Exit status"): the pictures
// when no OpenGL 4.5 context can be made (Mesa told to offer 2.1 only), and the report itself
// on a full standard output.
TEST(OutputFailureE2e, PicturesThatCannotBeMadeAreThreeAndNothingIsWritten) {
  TempDir dir;
  for (const std::string& args : {std::string("draw"), "fk " + kThesisActuators, std::string("video --frames 2")}) {
    const Outcome r = run(dir, args + " -o out", "", "MESA_GL_VERSION_OVERRIDE=2.1");
    EXPECT_EQ(r.status, 3) << args;
    EXPECT_NE(r.err.find("error: cannot make the pictures: "), std::string::npos) << args << ": " << r.err;
    EXPECT_NE(r.err.find("(--no-images computes without them)"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("Wrote"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << args;
    EXPECT_EQ(run(dir, args + " --no-images -o out", "", "MESA_GL_VERSION_OVERRIDE=2.1").status, 0) << args;
  }
}

TEST(OutputFailureE2e, AReportThatCannotBeWrittenIsThree) {
  TempDir dir;
  for (const char* args : {"jacobian", "jacobian --json", "draw --no-images"}) {
    const std::string command =
        "cd '" + dir.path().string() + "' && '" HEXAGLIDE_BINARY "' " + args + " > /dev/full 2> .stderr";
    const int raw = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 3) << args;
    EXPECT_EQ(read_file(dir / ".stderr"), "error: cannot write the report to standard output\n") << args;
  }
}

TEST(CommonFlagsE2e, HelpAndVersionAreZero) {
  TempDir dir;
  const Outcome help = run(dir, "--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("jacobian"), std::string::npos);
  EXPECT_EQ(run(dir, "fk --help").status, 0);
  const Outcome version = run(dir, "--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("hexaglide 0.", 0), 0u) << version.out;
}

TEST(CommonFlagsE2e, RobotFileErrorsNameFileAndKey) {
  TempDir dir;
  dir.write("unknown.json", R"({"rail_length": 1500, "colour": "red"})");
  dir.write("typed.json", R"({"bar_length": "long"})");
  dir.write("broken.json", "{\"bar_length\": 1000,\n}");
  dir.write("good.json", R"({"rail_length": 2000})");
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--robot unknown.json", "unknown.json: unknown key 'colour'"},
                        Case{"--robot typed.json", "error: typed.json: bar_length: expected a number, got string"},
                        Case{"--robot broken.json", "broken.json: not valid JSON: parse error at line 2, column 1"},
                        Case{"--robot missing.json", "cannot read robot file 'missing.json': No such file"}}) {
    const Outcome r = run(dir, "jacobian " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << " -> " << r.err;
  }
  // A longer rail reaches the pose that is above the default rails.
  EXPECT_EQ(run(dir, "jacobian --pose 0,0,1500,0,0,0").status, 1);
  EXPECT_EQ(run(dir, "jacobian --robot good.json --pose 0,0,1500,0,0,0").status, 0);
  EXPECT_EQ(run(dir, "--robot good.json jacobian --pose 0,0,1500,0,0,0").status, 0);
}

// Flags are checked before any work.
TEST(FlagsE2e, BadCountsAreTwo) {
  TempDir dir;
  EXPECT_EQ(run(dir, "workspace --step -1").status, 2);
  EXPECT_EQ(run(dir, "video --frames 0").status, 2);
  EXPECT_EQ(run(dir, "video --frames 1").status, 2);
}

}  // namespace
}  // namespace hexaglide::app::testing
