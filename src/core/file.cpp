#include "swarmpaint/core/file.hpp"

#include "swarmpaint/core/error.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarmpaint {

std::string readTextFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open file for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "read error");
    return ss.str();
}

}  // namespace swarmpaint
