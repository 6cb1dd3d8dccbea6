#pragma once
// What the window remembers between runs: overlays, hold mode, speed, the
// save path and the window size, in settings.json; the ImGui window layout
// in imgui.ini beside it. Both live in the XDG config folder
// ($XDG_CONFIG_HOME/swarmpaint, else ~/.config/swarmpaint) unless
// --config FILE names the settings file (the layout is then FILE.imgui.ini).
// L, w and the swarm are not remembered: they come from the scenario and the
// setup, so a scenario always opens as its file says.

#include "swarmpaint/app/gui.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swarmpaint::app {

struct GuiSettings {
    ViewState view;
    double speed = 1.0;
    std::string savePath = "painting.png";
    int windowWidth = 1280;     // pixels
    int windowHeight = 800;     // pixels
    std::vector<std::string> recent;   // scenario and music files, most recent first
    double volume = 0.8;               // music output gain, 0..1
};

struct SettingsPaths {
    std::filesystem::path settings;   // settings.json (or --config FILE)
    std::filesystem::path layout;     // ImGui's ini file
};

// The XDG config folder for swarmpaint; nothing when neither XDG_CONFIG_HOME nor HOME is set.
std::optional<std::filesystem::path> configDir();
// Where settings and layout go; `override` is --config FILE.
std::optional<SettingsPaths> settingsPaths(const std::optional<std::string>& override);

// Reads settings; a missing file gives the defaults. A broken file throws
// InputError naming it when `strict` (an explicit --config), else gives the
// defaults and sets `warning`.
GuiSettings loadSettings(const std::filesystem::path& path, bool strict, std::string* warning);
// Writes settings (creating the folder); returns false with a reason on failure.
bool saveSettings(const std::filesystem::path& path, const GuiSettings& settings, std::string* error);

}  // namespace swarmpaint::app
