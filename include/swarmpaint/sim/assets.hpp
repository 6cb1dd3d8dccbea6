#pragma once
// Where the bundled data (setups, scenarios, later palettes and music) lives:
// $SWARMPAINT_ASSETS if set, else <prefix>/share/swarmpaint/assets next to
// the installed program, else the source tree's assets/ (running from a build).

#include <filesystem>

namespace swarmpaint::sim {

std::filesystem::path assetDir();
// assetDir()/relative; throws InputError if it does not exist.
std::filesystem::path assetPath(const std::filesystem::path& relative);

}  // namespace swarmpaint::sim
