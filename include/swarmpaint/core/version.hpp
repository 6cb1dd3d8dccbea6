#pragma once

namespace swarmpaint {
// Set from the CMake project version.
const char* versionString();
}  // namespace swarmpaint
