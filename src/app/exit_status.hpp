#pragma once
/// Where the exceptions of a run become exit statuses (docs/interface.md "Exit status").
#include <iosfwd>

#include "io/errors.hpp"

namespace hexaglide::app {

// The program reads and words as the file formats do (src/io, below the app and the Python
// module): their names are the app's own.
using namespace hexaglide::io;

/// THE place where exceptions become exit statuses. Call only inside a catch block: prints the
/// message of the exception being handled on `err` and returns its status.
ExitStatus status_of_current_exception(std::ostream& err);

/// `status`, or write_failed when the report could not be written to `out` (a full disk, a
/// closed standard output): flushes `out` and then says so on `err`. The CLI's last word.
ExitStatus with_report_written(ExitStatus status, std::ostream& out, std::ostream& err);

/// Runs `body` (returning an ExitStatus) and turns any exception into its status.
template <class Body>
ExitStatus run_guarded(std::ostream& err, Body&& body) {
  try {
    return body();
  } catch (...) {
    return status_of_current_exception(err);
  }
}

}  // namespace hexaglide::app
