#include <iostream>

#include "tools/cli.h"
#include "tools/interrupt.h"

int main(int argc, char** argv) {
  tools::install_interrupt_handlers();  // Ctrl-C stops a run cleanly: tools/interrupt.h
  return tools::run_cli(argc, argv, std::cout, std::cerr);
}
