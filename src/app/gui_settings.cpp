#include "gui_settings.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/json_keys.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace swarmpaint::app {

std::optional<std::filesystem::path> configDir() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && xdg[0] == '/') {
        return std::filesystem::path(xdg) / "swarmpaint";
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0') {
        return std::filesystem::path(home) / ".config" / "swarmpaint";
    }
    return std::nullopt;
}

std::optional<SettingsPaths> settingsPaths(const std::optional<std::string>& override) {
    if (override) {
        const std::filesystem::path p = std::filesystem::absolute(*override);
        return SettingsPaths{p, std::filesystem::path(p.string() + ".imgui.ini")};
    }
    const auto dir = configDir();
    if (!dir) return std::nullopt;
    return SettingsPaths{*dir / "settings.json", *dir / "imgui.ini"};
}

GuiSettings loadSettings(const std::filesystem::path& path, bool strict, std::string* warning) {
    GuiSettings s;
    std::ifstream in(path);
    if (!in) return s;
    std::stringstream text;
    text << in.rdbuf();
    try {
        const auto j = nlohmann::json::parse(text.str());
        requireUniqueJsonKeys(text.str(), path.string());
        if (!j.is_object()) throw InputError(path.string(), "", "expected a JSON object");
        auto& o = s.view.overlays;
        o.robots = j.value("robots", o.robots);
        o.centroids = j.value("centroids", o.centroids);
        o.heatmap = j.value("heatmap", o.heatmap);
        if (j.contains("voronoi")) {
            const std::string v = j.at("voronoi").get<std::string>();
            for (int p = 0; p < kPigmentCount; ++p) o.voronoi[static_cast<std::size_t>(p)] = v.find(kPigmentLetters[static_cast<std::size_t>(p)]) != std::string::npos;
        }
        const std::string hold = j.value("hold", std::string("until_released"));
        if (hold != "until_released" && hold != "until_next_chord") {
            throw InputError(path.string(), "hold", "expected until_released or until_next_chord, got '" + hold + "'");
        }
        s.view.hold = hold == "until_next_chord" ? HoldMode::UntilNextChord : HoldMode::UntilReleased;
        s.speed = j.value("speed", s.speed);
        if (!(s.speed >= 0.05 && s.speed <= 20.0)) throw InputError(path.string(), "speed", "must be between 0.05 and 20");
        s.savePath = j.value("save_path", s.savePath);
        s.volume = j.value("volume", s.volume);
        if (!(s.volume >= 0.0 && s.volume <= 1.0)) throw InputError(path.string(), "volume", "must be between 0 and 1");
        if (j.contains("recent")) {
            for (const auto& r : j.at("recent")) {
                if (s.recent.size() < kMaxRecent) s.recent.push_back(r.get<std::string>());
            }
        }
        s.windowWidth = j.value("window_width", s.windowWidth);
        s.windowHeight = j.value("window_height", s.windowHeight);
        if (s.windowWidth < 320 || s.windowWidth > 8192 || s.windowHeight < 240 || s.windowHeight > 8192) {
            throw InputError(path.string(), "window_width", "window size must be 320x240 to 8192x8192");
        }
    } catch (const nlohmann::json::exception& e) {
        if (strict) throw InputError(path.string(), "", std::string("not valid settings: ") + e.what());
        if (warning) *warning = path.string() + ": ignored (" + e.what() + ")";
        return GuiSettings{};
    } catch (const InputError& e) {
        if (strict) throw;
        if (warning) *warning = std::string(e.what()) + " (settings ignored)";
        return GuiSettings{};
    }
    return s;
}

bool saveSettings(const std::filesystem::path& path, const GuiSettings& s, std::string* error) {
    nlohmann::json j;
    const auto& o = s.view.overlays;
    j["robots"] = o.robots;
    j["centroids"] = o.centroids;
    j["heatmap"] = o.heatmap;
    std::string v;
    for (int p = 0; p < kPigmentCount; ++p) {
        if (o.voronoi[static_cast<std::size_t>(p)]) v += kPigmentLetters[static_cast<std::size_t>(p)];
    }
    j["voronoi"] = v;
    j["hold"] = s.view.hold == HoldMode::UntilNextChord ? "until_next_chord" : "until_released";
    j["speed"] = s.speed;
    j["save_path"] = s.savePath;
    j["volume"] = s.volume;
    j["recent"] = s.recent;
    j["window_width"] = s.windowWidth;
    j["window_height"] = s.windowHeight;
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out) {
        if (error) *error = "could not write " + path.string();
        return false;
    }
    return true;
}

}  // namespace swarmpaint::app
