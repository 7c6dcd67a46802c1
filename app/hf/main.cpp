// hf: the HoughFusion command line (see Cli.h and Verb.h).

#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include "Cli.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return hf::cli::runCli(args, std::cout, std::cerr, isatty(STDERR_FILENO) != 0);
}
