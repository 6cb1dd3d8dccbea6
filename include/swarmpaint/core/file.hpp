#pragma once
// Reading a user's file whole, with the one-line errors the command line prints.

#include <string>

namespace swarmpaint {

// The whole file as bytes; throws InputError naming the path when it is a
// folder, cannot be opened or cannot be read.
std::string readTextFile(const std::string& path);

}  // namespace swarmpaint
