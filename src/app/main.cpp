// hexaglide: wires the standard streams and the terminal test to the CLI (style.md: main only wires).
#include <unistd.h>

#include <iostream>

#include "cli.hpp"
#include "output/interrupt_cleanup.hpp"

int main(int argc, char** argv) {
  hexaglide::app::install_interrupt_cleanup();
  const bool stdin_is_terminal = ::isatty(STDIN_FILENO) == 1;
  return hexaglide::app::run_cli(argc, argv, std::cin, std::cout, std::cerr, stdin_is_terminal,
                                 ::isatty(STDERR_FILENO) == 1,
                                 /*edit_lines=*/stdin_is_terminal && ::isatty(STDOUT_FILENO) == 1);
}
