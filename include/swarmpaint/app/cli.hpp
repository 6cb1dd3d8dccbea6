#pragma once
// The command line: parses arguments and runs one command. main() only
// calls runCli. Exit codes: 0 success, 1 internal failure, 2 bad input or usage.

#include <string>
#include <vector>

namespace swarmpaint::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

int runCli(int argc, char** argv);
int runCli(const std::vector<std::string>& args);   // args without the program name

}  // namespace swarmpaint::app
