#include "swarmpaint/core/file.hpp"

#include "swarmpaint/core/error.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace swarmpaint {

void requireInputFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) throw InputError(path, "", "no such file");
    if (fs::is_directory(status)) throw InputError(path, "", "is a directory, not a file");
    if (!fs::is_regular_file(status)) {
        throw InputError(path, "", "is a pipe or device, not a file; save the data to a file and give its name");
    }
}

std::string readTextFile(const std::string& path) {
    requireInputFile(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open file for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "read error");
    return ss.str();
}

OutputPlace outputPlace(const std::string& path) {
    namespace fs = std::filesystem;
    OutputPlace place;
    place.target = path;
    std::error_code ec;
    // The file a link names, through a chain of links (a dangling link names a new file).
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(place.target, ec)); ++hops) {
        fs::path next = fs::read_symlink(place.target, ec);
        if (ec) break;
        if (next.is_relative()) next = fs::path(place.target).parent_path() / next;
        place.target = next.string();
    }
    const fs::file_status status = fs::status(place.target, ec);
    if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status)) {
        place.direct = true;
        place.temporary = place.target;
        return place;
    }
    static std::atomic<unsigned> counter{0};
    place.temporary = place.target + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    return place;
}

int commitOutput(const OutputPlace& place) {
    if (place.direct) return 0;
    if (std::rename(place.temporary.c_str(), place.target.c_str()) == 0) return 0;
    const int error = errno;
    ::unlink(place.temporary.c_str());
    return error;
}

void discardOutput(const OutputPlace& place) {
    if (!place.direct) ::unlink(place.temporary.c_str());
}

}  // namespace swarmpaint
