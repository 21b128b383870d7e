// hodt: optimal higher-order Delaunay triangulations, from the command line.
#include "commands.hpp"

int main(int argc, char** argv) {
  return hodt::cli::run(argc, argv);
}
