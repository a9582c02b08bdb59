// erythro: coarse-grained particle simulation of red-blood-cell membrane mechanics.
#include "run_cli.hpp"

int main(int argc, char** argv) { return erythro::cli::run_cli(argc, argv); }
