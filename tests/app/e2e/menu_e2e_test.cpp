// The piped menu: its text, echo, options 2 and 4 with the thesis' numbers, and every status.
#include <gtest/gtest.h>

#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

const std::string kMenu =
    "INDEX\n"
    "1.Draw Hexaglide using inverse kinematics\n"
    "2.Forward Kinematics: calculate the platform position knowing the position of the actuators\n"
    "3.Video Hexaglide\n"
    "4.Jacobian Kinematic Matrix\n"
    "5.Workspace for a fixed orientation\n"
    "6.Forward Dynamics: calculate the movement of the platform knowing the forces of the actuators\n"
    "7.Forward Dynamics: path of a point of the platform\n"
    "8.Inverse Dynamics: calculate forces of the actuators knowing the movement of the platform\n"
    "0.Exit\n"
    "Choose an option: ";

TEST(MenuE2e, PrintsTheMenuExactlyAndLeavesOnZero) {
  TempDir dir;
  for (const char* leave : {"0\n", "q\n", "exit\n", "  q  \n"}) {
    const Outcome r = run(dir, "", leave);
    EXPECT_EQ(r.status, 0) << leave;
    EXPECT_EQ(r.out, kMenu + leave) << "the line read is echoed after the prompt";
    EXPECT_EQ(r.err, "");
  }
  EXPECT_EQ(run(dir, "menu", "0\n").out, kMenu + "0\n");
}

TEST(MenuE2e, EndOfInputAtTheMenuIsStatusZero) {
  TempDir dir;
  const Outcome r = run(dir, "", "");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, kMenu + "\n");
}

TEST(MenuE2e, OptionFourPrintsTheThesisJacobian) {
  TempDir dir;
  const Outcome r = run(dir, "", "4\n[200, 100, 400]\npi/6\n\n\n0\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Enter the platform displacement in mm as follows [dispx, dispy, dispz] [[0, 0, 400]]: "
                       "[200, 100, 400]\n"
                       "Enter the platform x rotation in radians [0]: pi/6\n"
                       "Enter the platform y rotation in radians [0]: \n"
                       "Enter the platform z rotation in radians [0]: \n"),
            std::string::npos)
      << r.out;
  // docs/model.md "Check values", Fig. 5.2 of the thesis, row by row as printed.
  EXPECT_NE(r.out.find("Jac =\n"
                       "   -0.1107    0.9838   -1.0000   90.5164  248.3758  234.3241\n"
                       "   -0.0911   -0.5784   -1.0000  -38.4510  241.6493 -136.2622\n"
                       "   -0.1983   -0.5418   -1.0000 -145.9492  -88.9346   77.1289\n"
                       "    1.6683    0.2547   -1.0000 -177.3944  -31.1172 -303.8644\n"
                       "    1.6312    0.1345   -1.0000  166.6647 -325.7180  228.0381\n"
                       "   -0.2377    0.9258   -1.0000  325.9025  -35.4751 -110.2951\n"
                       // docs/model.md "Singularities": -3.596089e7 and 4.509585.
                       "det(Phi_q) = -3.59609e+07\n"
                       "condition number = 4.5096 (scaled: the rotational columns divided by the joint radius, "
                       "253.6043 mm)\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(count(r.out, "INDEX\n"), 2) << "the menu is shown again after the option";
}

TEST(MenuE2e, OptionTwoConvergesOnTheThesisExample) {
  TempDir dir;
  const Outcome r = run(dir, "--no-images", "2\n" + thesis::example_heights_text() + "\n0\n");
  EXPECT_EQ(r.status, 0) << r.err;
  // docs/model.md: plain Newton's errors 652.05, 320.8, 34.1, 0.945, 6.6e-4, 3.0e-10.
  EXPECT_NE(r.out.find("iteration 0: error = 652.0473 mm\n"
                       "iteration 1: error = 320.8220 mm\n"
                       "iteration 2: error = 34.1078 mm\n"
                       "iteration 3: error = 0.9453 mm\n"
                       "iteration 4: error = 6.61e-04 mm\n"
                       "iteration 5: error = 2.99e-10 mm\n"
                       "Converged in 5 iterations"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(MenuE2e, EmptyAnswerTakesTheDefault) {
  TempDir dir;
  const Outcome r = run(dir, "", "4\n\n\n\n\n0\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Pose [x, y, z, rx, ry, rz] = [0.0000, 0.0000, 400.0000, 0.0000, 0.0000, 0.0000]"),
            std::string::npos);
}

// Every option ends its report with its `Wrote` lines, as the subcommands do (docs/interface.md
// "Files"): options 5 and 8 wrote theirs first, before the report.
TEST(MenuE2e, EachOptionsWroteLinesComeLastBeforeTheMenu) {
  TempDir dir;
  const Outcome r = run(dir, "--no-images", "5\n\n\n\n200\n8\n\n0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t report5 = r.out.find("  smallest |det| = "),
                    wrote5 = r.out.find("Wrote hexaglide_output/workspace.ply");
  const std::size_t report8 = r.out.find("Inverse dynamics of 401 poses of "),
                    wrote8 = r.out.find("Wrote hexaglide_output/id_forces.csv");
  ASSERT_NE(report5, std::string::npos) << r.out;
  ASSERT_NE(report8, std::string::npos) << r.out;
  EXPECT_LT(report5, wrote5) << r.out;
  EXPECT_LT(report8, wrote8) << r.out;
  EXPECT_NE(r.out.find("Wrote hexaglide_output/workspace.ply\n\n" + kMenu), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Wrote hexaglide_output/id_forces.csv\n\n" + kMenu), std::string::npos) << r.out;
}

TEST(MenuE2e, UnreachablePoseGoesOnAndExitsOne) {
  TempDir dir;
  const Outcome r = run(dir, "", "4\n2000,0,400\n\n\n\n4\n\n\n\n\n0\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "Pose unreachable: legs 1, 2, 3, 4, 5, 6: " + std::string("no real intersection of bar and rail") +
                       " (the joint is farther than the bar length from the rail)\n");
  EXPECT_EQ(count(r.out, "Jac =\n"), 1) << "the second, reachable pose still ran";
  EXPECT_EQ(count(r.out, "INDEX\n"), 3);
}

TEST(MenuE2e, SliderAboveItsRailNamesTheLegs) {
  TempDir dir;
  const Outcome r = run(dir, "jacobian", "");
  const Outcome high = run(dir, "jacobian --pose 0,0,1500,0,0,0", "");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(high.status, 1);
  EXPECT_EQ(high.err, "Pose unreachable: legs 1, 2, 3, 4, 5, 6: slider above its rail\n");
}

TEST(MenuE2e, BadValuePipedStopsWithTwo) {
  TempDir dir;
  struct Case {
    const char* input;
    const char* message;
  };
  for (const Case& c :
       {Case{"4\n[1 2\n", "error: bad value: missing ']'"},
        Case{"4\nabc\n", "error: bad value: unknown name 'abc' at column 1"},
        Case{"4\n1,2\n", "error: bad value: expected 3 values, got 2"}, Case{"4\n0,0,400\n1/0\n", "not finite"},
        Case{"4\n0,0,400\nnan\n", "not finite"}, Case{"4\n0,0,400\n1e400\n", "not finite"},
        Case{"2\n[1 2 3 4 5]\n", "error: bad value: expected 6 values, got 5"},
        Case{"2\n[1 2 3 4 5 6 7]\n", "error: bad value: expected 6 values, got 7"},
        Case{"9\n", "error: unknown option '9'"}, Case{"hello\n", "error: unknown option 'hello'"}}) {
    const Outcome r = run(dir, "", c.input);
    EXPECT_EQ(r.status, 2) << c.input;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.input << " -> " << r.err;
    EXPECT_EQ(count(r.out, "INDEX\n"), 1) << "stops, no menu again: " << c.input;
  }
}

TEST(MenuE2e, MegabyteLineIsABadValue) {
  TempDir dir;
  const Outcome r = run(dir, "", "4\n" + std::string(1 << 20, '1') + "\n0\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: bad value: the line is longer than 65536 characters"), std::string::npos) << r.err;
  EXPECT_LT(r.out.size(), 4000u) << "the echo is shortened";
}

TEST(MenuE2e, EndOfInputInsideAnOptionIsTwo) {
  TempDir dir;
  const Outcome r = run(dir, "", "4\n0,0,400\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("end of input in the middle of an option"), std::string::npos) << r.err;
}

TEST(MenuE2e, ForcePromptChecksItsValues) {
  TempDir dir;
  const Outcome r = run(dir, "", "6\n[1 2 3 4 5]\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("expected 6 values, got 5"), std::string::npos) << r.err;
}

// docs/interface.md "The menu": piped, an answer an option refuses once it computes stops the
// run with status 2, as before, and the message names no flag (the menu user typed none).
TEST(MenuE2e, AnAnswerRefusedOnceComputedStopsWithTwoNamingNoFlag) {
  TempDir dir;
  struct Case {
    const char* input;
    const char* message;
  };
  for (const Case& c : {
           Case{"5\n\n\n\n0.1\n0\n",
                "error: grid step 0.1 mm: the grid would have 3.19e+08 columns, more than the 10000000 that fit in "
                "memory; use a step of at least 0.57 mm\n"},
           Case{"8\nnowhere.csv\n0\n", "error: cannot read 'nowhere.csv': No such file or directory\n"},
           Case{"8\n.\n0\n", "error: cannot read '.': it is a directory\n"},
           Case{"6\n[log(t), 0, 0, 0, 0, 0]\n\n\n0\n",
                "error: force 1 is not finite at t = 0: 'log(t)' (the run stopped there; nothing written)\n"},
           Case{"7\n[log(t), 0, 0, 0, 0, 0]\n\n\n\n0\n",
                "error: force 1 is not finite at t = 0: 'log(t)' (the run stopped there; nothing written)\n"},
           Case{"6\n\n1e6\n0.001\n0\n",
                "error: a simulation time of 1e+06 s at a time step of 0.001 s is 1000000000 steps, more than the "
                "1000000 a run may take: a longer time step or a shorter simulation time\n"},
           Case{"6\n\n1e6\n1\n0\n",
                "error: a simulation time of 1e+06 s makes more than 100000 frames at 30 per second of simulated "
                "time: a shorter time\n"},
       }) {
    const Outcome r = run(dir, "-o out", c.input);
    EXPECT_EQ(r.status, 2) << c.input;
    EXPECT_EQ(r.err, c.message) << c.input;
    EXPECT_EQ(count(r.out, "INDEX\n"), 1) << "stops, no menu again: " << c.input;
  }
}

// The command line keeps its own words for the same refusals: they name its flags.
TEST(MenuE2e, TheCommandLineStillNamesItsFlags) {
  TempDir dir;
  EXPECT_EQ(run(dir, "fd --forces 'log(t),0,0,0,0,0' -o out").err,
            "error: --forces: force 1 is not finite at t = 0: 'log(t)' (the run stopped there; nothing written)\n");
  EXPECT_EQ(run(dir, "fd --forces 0,0,0,0,0,0 --time 1e6 -o out").err,
            "error: --time 1e+06 s at --dt 0.001 s is 1000000000 steps, more than the 1000000 a run may take: a "
            "longer --dt or a shorter --time\n");
  EXPECT_EQ(run(dir, "workspace --step 0.1 -o out").err,
            "error: grid step 0.1 mm: the grid would have 3.19e+08 columns, more than the 10000000 that fit in "
            "memory; use a step of at least 0.57 mm\n");
  EXPECT_EQ(run(dir, "id --trajectory nowhere.csv -o out").err,
            "error: cannot read 'nowhere.csv': No such file or directory\n");
}

TEST(MenuE2e, EmptyLinesAtTheMenuAskAgain) {
  TempDir dir;
  const Outcome r = run(dir, "", "\n\n0\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(count(r.out, "Choose an option: "), 3);
}

TEST(MenuE2e, BadRobotFileStopsBeforeTheMenu) {
  TempDir dir;
  dir.write("robot.json", R"({"platform": {"mass": -3}})");
  const Outcome r = run(dir, "--robot robot.json", "0\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: robot.json: platform.mass: must be positive\n");
  EXPECT_EQ(r.out, "");
}

TEST(MenuE2e, JsonIsNotForTheMenu) {
  TempDir dir;
  EXPECT_EQ(run(dir, "--json", "0\n").status, 2);
}

}  // namespace
}  // namespace hexaglide::app::testing
