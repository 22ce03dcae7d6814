#include "exit_status.hpp"

#include <new>
#include <ostream>

#include "hexaglide/render/renderer.hpp"
#include "input/values.hpp"

namespace hexaglide::app {

ExitStatus status_of_current_exception(std::ostream& err) {
  try {
    throw;
  } catch (const ValueError& e) {
    // A value that reached a run function without a flag name in front (should not happen:
    // the CLI and the menu name it), still bad input.
    err << "error: " << e.what() << '\n';
    return ExitStatus::bad_input;
  } catch (const InputError& e) {
    err << "error: " << e.what() << '\n';
    return ExitStatus::bad_input;
  } catch (const OutputError& e) {
    err << "error: " << e.what() << '\n';
    return ExitStatus::write_failed;
  } catch (const render::RenderError& e) {
    // The pictures could not be made (no off-screen context, a driver failure): an output
    // that could not be written.
    err << "error: cannot make the pictures: " << e.what() << " (--no-images computes without them)\n";
    return ExitStatus::write_failed;
  } catch (const render::PngError& e) {
    err << "error: cannot encode a picture as PNG: " << e.what() << " (--no-images computes without them)\n";
    return ExitStatus::write_failed;
  } catch (const std::bad_alloc&) {
    err << "error: out of memory\n";
    return ExitStatus::internal;
  } catch (const std::exception& e) {
    // Not the user's input nor an output: a bug, said as such.
    err << "internal error: " << e.what() << " (please report it)\n";
    return ExitStatus::internal;
  } catch (...) {
    err << "internal error: unknown exception (please report it)\n";
    return ExitStatus::internal;
  }
}

ExitStatus with_report_written(ExitStatus status, std::ostream& out, std::ostream& err) {
  out.flush();
  if (out) return status;
  err << "error: cannot write the report to standard output\n";
  return worst(status, ExitStatus::write_failed);
}

}  // namespace hexaglide::app
