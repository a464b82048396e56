#include "run.hpp"

int main(int argc, char** argv) { return tptdg::cli::run(argc, argv); }
