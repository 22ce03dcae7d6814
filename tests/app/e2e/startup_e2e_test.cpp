// Start-up: libOSMesa, and LLVM behind it, is loaded by the first picture only
// (src/render/gl/osmesa_context.cpp), so that --version and a JSON report never pay for it; a
// missing or broken OSMesa is status 3 when a picture is asked for, and no problem otherwise.
// What the process loads is read from the dynamic loader's own log (LD_DEBUG=files).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

namespace fs = std::filesystem;

/// Runs `args` with the loader's log of every file it loads written to DIR/ld.PID, and
/// returns that log (all processes of the run together).
std::string loader_log(const TempDir& dir, const std::string& args, Outcome& outcome) {
  const fs::path logs = dir / "ld";
  fs::create_directories(logs);
  outcome = run(dir, args, "", "LD_DEBUG=files LD_DEBUG_OUTPUT='" + (logs / "ld").string() + "'");
  std::string all;
  for (const auto& entry : fs::directory_iterator(logs)) all += read_file(entry.path());
  fs::remove_all(logs);
  return all;
}

TEST(StartupE2e, VersionDoesNotLoadOsMesa) {
  TempDir dir;
  Outcome r;
  const std::string log = loader_log(dir, "--version", r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "hexaglide " HEXAGLIDE_VERSION "\n");
  ASSERT_NE(log.find("file=libstdc++.so.6"), std::string::npos) << "the loader's log is read:\n" << log;
  EXPECT_EQ(log.find("libOSMesa"), std::string::npos) << log;
  EXPECT_EQ(log.find("libLLVM"), std::string::npos) << log;
}

TEST(StartupE2e, JacobianJsonDoesNotLoadOsMesa) {
  TempDir dir;
  Outcome r;
  const std::string log = loader_log(dir, "jacobian --pose 200,100,400,pi/6,0,0 --json", r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"det_phi_q\": -35960893.6"), std::string::npos) << r.out;
  EXPECT_EQ(log.find("libOSMesa"), std::string::npos) << log;
}

TEST(StartupE2e, APictureLoadsOsMesaAndStillRenders) {
  TempDir dir;
  Outcome r;
  const std::string log = loader_log(dir, "draw --width 64 --height 48 -o out", r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(log.find("file=" HEXAGLIDE_OSMESA_SONAME), std::string::npos) << "loaded when drawing:\n" << log;
  EXPECT_NE(log.find("dynamically loaded by"), std::string::npos) << log;
  const std::string png = read_file(dir / "out/draw_3d.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0);
}

TEST(StartupE2e, MissingOsMesaIsStatusThreeWhenAPictureIsAsked) {
  TempDir dir;
  const Outcome r = run(dir, "draw --width 64 --height 48 -o out", "", "HEXAGLIDE_OSMESA=/nonexistent/libOSMesa.so.8");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("error: cannot make the pictures: cannot load the off-screen OpenGL library "
                       "/nonexistent/libOSMesa.so.8 (from HEXAGLIDE_OSMESA): "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(--no-images computes without them)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("zb1 = 1157.6460"), std::string::npos) << "the report comes first:\n" << r.out;
  EXPECT_FALSE(fs::exists(dir / "out/draw_3d.png"));
}

TEST(StartupE2e, ALibraryThatIsNotOsMesaIsNamed) {
  TempDir dir;
  const Outcome r = run(dir, "fk --actuators 1410,1540.9,1510.3,1019.1,931,1297.9 --width 64 --height 48 -o out", "",
                        "HEXAGLIDE_OSMESA=libm.so.6");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("libm.so.6 (from HEXAGLIDE_OSMESA) is not an OSMesa library: it has no "
                       "OSMesaCreateContextAttribs"),
            std::string::npos)
      << r.err;
}

TEST(StartupE2e, MissingOsMesaIsNoProblemWithoutPictures) {
  TempDir dir;
  const std::string env = "HEXAGLIDE_OSMESA=/nonexistent/libOSMesa.so.8";
  EXPECT_EQ(run(dir, "draw --no-images -o out", "", env).status, 0);
  EXPECT_EQ(run(dir, "jacobian --pose 200,100,400,pi/6,0,0", "", env).status, 0);
  const Outcome menu = run(dir, "-o out", "4\n[200 100 400]\npi/6\n\n\n0\n", env);
  EXPECT_EQ(menu.status, 0) << menu.err;
  EXPECT_NE(menu.out.find("det(Phi_q) = -3.59609e+07"), std::string::npos) << menu.out;
}

}  // namespace
}  // namespace hexaglide::app::testing
