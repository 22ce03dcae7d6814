// The one place where exceptions become exit statuses (exit_status.cpp, docs/interface.md "Exit
// status", docs/usage.md's table): each kind of failure, its status and how it is said.
#include "exit_status.hpp"

#include <new>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "hexaglide/render/image.hpp"
#include "hexaglide/render/renderer.hpp"
#include "input/values.hpp"

namespace hexaglide::app {
namespace {

struct Said {
  ExitStatus status;
  std::string message;
};

template <class Exception>
Said status_of(const Exception& e) {
  std::ostringstream err;
  const ExitStatus status = run_guarded(err, [&]() -> ExitStatus { throw e; });
  return {status, err.str()};
}

TEST(ExitStatus, EachFailureHasItsStatusAndSaysWhat) {
  Said s = status_of(InputError("bad.json: bar_length: must be positive"));
  EXPECT_EQ(s.status, ExitStatus::bad_input);
  EXPECT_EQ(s.message, "error: bad.json: bar_length: must be positive\n");
  s = status_of(OutputError("cannot write 'out/a.csv': write failed: No space left on device"));
  EXPECT_EQ(s.status, ExitStatus::write_failed);
  EXPECT_EQ(s.message, "error: cannot write 'out/a.csv': write failed: No space left on device\n");
  s = status_of(render::RenderError("OSMesa could not create a context"));
  EXPECT_EQ(s.status, ExitStatus::write_failed);
  EXPECT_EQ(s.message,
            "error: cannot make the pictures: OSMesa could not create a context (--no-images computes without them)\n");
  // libpng failing is an output that cannot be written, not an internal error.
  s = status_of(render::PngError("libpng: out of memory"));
  EXPECT_EQ(s.status, ExitStatus::write_failed);
  EXPECT_EQ(s.message,
            "error: cannot encode a picture as PNG: libpng: out of memory (--no-images computes without them)\n");
  s = status_of(std::bad_alloc());
  EXPECT_EQ(s.status, ExitStatus::internal);
  EXPECT_EQ(s.message, "error: out of memory\n");
  s = status_of(std::logic_error("FramePipeline::submit after finish()"));
  EXPECT_EQ(s.status, ExitStatus::internal);
  EXPECT_EQ(s.message, "internal error: FramePipeline::submit after finish() (please report it)\n");
  EXPECT_EQ(static_cast<int>(ExitStatus::internal), 4);
}

TEST(ExitStatus, AReportThatCannotBeWrittenIsThree) {
  std::ostringstream out, err;
  EXPECT_EQ(with_report_written(ExitStatus::no_solution, out, err), ExitStatus::no_solution);
  EXPECT_EQ(err.str(), "");
  out.setstate(std::ios::badbit);
  EXPECT_EQ(with_report_written(ExitStatus::ok, out, err), ExitStatus::write_failed);
  EXPECT_EQ(err.str(), "error: cannot write the report to standard output\n");
  EXPECT_EQ(with_report_written(ExitStatus::internal, out, err), ExitStatus::internal) << "the worse status stays";
}

}  // namespace
}  // namespace hexaglide::app
