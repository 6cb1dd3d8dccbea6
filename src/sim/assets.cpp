#include "swarmpaint/sim/assets.hpp"

#include "swarmpaint/core/error.hpp"

#include <cstdlib>
#include <system_error>

namespace swarmpaint::sim {
namespace fs = std::filesystem;

fs::path assetDir() {
    if (const char* env = std::getenv("SWARMPAINT_ASSETS"); env && *env) return fs::path(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "swarmpaint" / "assets";
        if (fs::is_directory(installed, ec)) return installed;
    }
    const fs::path source(SWARMPAINT_SOURCE_ASSET_DIR);
    if (fs::is_directory(source, ec)) return source;
    return fs::path(SWARMPAINT_INSTALL_ASSET_DIR);
}

fs::path assetPath(const fs::path& relative) {
    const fs::path p = assetDir() / relative;
    std::error_code ec;
    if (!fs::exists(p, ec)) {
        throw InputError(p.string(), "", "bundled data file not found (set SWARMPAINT_ASSETS to the assets folder)");
    }
    return p;
}

}  // namespace swarmpaint::sim
