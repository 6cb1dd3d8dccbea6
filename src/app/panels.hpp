#pragma once
// The panels of the window, one file each (panel_<name>.cpp), Tracy-style.
// A panel reads UiState and the session, edits UiState, and asks for changes
// through ctx.push(Command); it never changes the simulation itself, so the
// simulation changes only through the user's input, between frames.
//
// More music panels (a larger chord wheel, a tempo curve, ...) go in their
// own panel_<name>.cpp with the same signature, reading ctx.state.music, and
// are called from drawMusicPanel (panel_music.cpp) or GuiApp::frame.

#include "swarmpaint/app/gui.hpp"
#include "swarmpaint/render/overlays.hpp"

#include <imgui.h>

namespace swarmpaint::app {

struct PanelContext {
    UiState& state;
    const GuiSession& session;
    std::vector<Command>& commands;
    WidgetRects& widgets;
    const FrameStats& stats;

    void push(Command c) { commands.push_back(std::move(c)); }
    // Remembers the last ImGui item's rectangle under `name` (for scripted tests).
    void record(const std::string& name) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        widgets[name] = {{a.x, a.y}, {b.x, b.y}};
    }
};

// Where the windows go the first time (later: where the user left them, from the ini file).
struct PanelLayout {
    ImVec2 canvasPos, canvasSize;       // the painting, left, square-ish
    ImVec2 controlsPos, controlsSize;   // the panels, right
    ImVec2 statusPos, statusSize;       // under the panels
    ImGuiCond cond = ImGuiCond_FirstUseEver;   // ImGuiCond_Always when the user resets the layout
    bool bareCanvas = false;            // the kiosk: no title bar, not movable
};
PanelLayout defaultLayout(ImVec2 display);

struct CanvasImages {
    unsigned canvas = 0;        // GL texture of the painting; 0: none (no GPU), drawn as plain paper
    unsigned heatmap = 0;       // GL texture of the density heat map; 0: none
};

void drawCanvasPanel(PanelContext& ctx, const PanelLayout& layout, const CanvasImages& images);
void drawScenarioPanel(PanelContext& ctx);
void drawPaintingPanel(PanelContext& ctx);
void drawSwarmPanel(PanelContext& ctx);
void drawOverlaysPanel(PanelContext& ctx);
void drawMusicPanel(PanelContext& ctx);
void drawStatusPanel(PanelContext& ctx, const PanelLayout& layout);

}  // namespace swarmpaint::app
