// swarmpaint: everything lives in the libraries; main only hands over.
#include "swarmpaint/app/cli.hpp"

int main(int argc, char** argv) { return swarmpaint::app::runCli(argc, argv); }
