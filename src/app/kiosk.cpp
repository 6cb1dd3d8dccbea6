#include "swarmpaint/app/kiosk.hpp"

#include "swarmpaint/core/error.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace swarmpaint::app {

std::vector<std::string> musicFilesIn(const std::filesystem::path& folder) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw InputError(folder.string(), "", "is not a folder of music");
    constexpr std::array<const char*, 10> kExtensions = {".mid", ".midi", ".wav", ".flac", ".ogg",
                                                         ".mp3", ".opus", ".aiff", ".aif", ".m4a"};
    std::vector<std::string> files;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end()) files.push_back(it->path().string());
    }
    if (ec) throw InputError(folder.string(), "", "cannot list the folder: " + ec.message());
    if (files.empty()) throw InputError(folder.string(), "", "holds no music files (.mid, .wav, .flac, .ogg, .mp3, ...)");
    std::sort(files.begin(), files.end());
    return files;
}

std::filesystem::path defaultKioskDir() {
    const char* data = std::getenv("XDG_DATA_HOME");
    if (data != nullptr && data[0] == '/') return std::filesystem::path(data) / "swarmpaint" / "kiosk";
    const char* home = std::getenv("HOME");
    return std::filesystem::path(home != nullptr && home[0] != '\0' ? home : ".") / ".local" / "share" / "swarmpaint" / "kiosk";
}

std::string kioskPaintingName(int number, const std::string& musicPath) {
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "%04d-", number);
    return prefix + std::filesystem::path(musicPath).stem().string() + ".png";
}

int lastKioskNumber(const std::filesystem::path& folder) {
    namespace fs = std::filesystem;
    std::error_code ec;
    int last = 0;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!name.ends_with(".png")) continue;
        std::size_t digits = 0;
        while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) ++digits;
        // kioskPaintingName's 4 digits (more past 9999), not a date's 8 ("20261222-photo.png").
        if (digits < 4 || digits > 6 || digits >= name.size() || name[digits] != '-') continue;
        last = std::max(last, std::stoi(name.substr(0, digits)));
    }
    return last;
}

}  // namespace swarmpaint::app
