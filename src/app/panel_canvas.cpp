// The painting: the canvas texture, the heat map and the overlays, and the
// mouse: a press sets the density centre, a drag moves it, the release lets
// go (or not, by the hold mode).
#include "panels.hpp"

#include "swarmpaint/render/canvas_texture.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace swarmpaint::app {
namespace {

ImTextureID textureOf(unsigned id) { return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(id)); }

Vec2 clampTo(const Rect& area, const Vec2& p) {
    return {std::clamp(p.x(), area.min.x(), area.max.x()), std::clamp(p.y(), area.min.y(), area.max.y())};
}

}  // namespace

PanelLayout defaultLayout(ImVec2 display) {
    PanelLayout l;
    const float statusH = 130.0f;
    if (display.y > 1.2f * display.x) {
        // A tall window (a portrait screen): the canvas across the top, at
        // most square and at most 55 % of the height, the panels under it
        // and the status at the bottom (side by side the canvas got 100 px).
        const float canvasH = std::max(100.0f, std::min(display.x, 0.55f * display.y));
        l.canvasPos = {0, 0};
        l.canvasSize = {display.x, canvasH};
        l.controlsPos = {0, canvasH};
        l.controlsSize = {display.x, std::max(100.0f, display.y - canvasH - statusH)};
        l.statusPos = {0, canvasH + l.controlsSize.y};
        l.statusSize = {display.x, std::max(60.0f, display.y - l.statusPos.y)};
        return l;
    }
    // The canvas takes the full height and at most 62 % of the width; the
    // panels take the rest (at least 300 px, at most half the window: a wide,
    // low window gave them 1300 px), the status 130 px under them.
    const float side = std::clamp(display.x - std::min(display.y, display.x * 0.62f), 300.0f, std::max(300.0f, 0.5f * display.x));
    const float canvasW = std::max(100.0f, display.x - side);
    l.canvasPos = {0, 0};
    l.canvasSize = {canvasW, display.y};
    l.controlsPos = {canvasW, 0};
    l.controlsSize = {display.x - canvasW, std::max(100.0f, display.y - statusH)};
    l.statusPos = {canvasW, l.controlsSize.y};
    l.statusSize = {display.x - canvasW, display.y - l.controlsSize.y};
    return l;
}

void drawCanvasPanel(PanelContext& ctx, const PanelLayout& layout, const CanvasImages& images) {
    const sim::Simulation& sim = ctx.session.sim();
    const Rect area = sim.scenario().canvas;
    ImGui::SetNextWindowPos(layout.canvasPos, layout.cond);
    ImGui::SetNextWindowSize(layout.canvasSize, layout.cond);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 6));
    ImGuiWindowFlags flags = ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoCollapse |
                             // The clear colour is the background: one full-size blended layer less.
                             ImGuiWindowFlags_NoBackground;
    if (layout.bareCanvas) flags |= ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;
    const bool open = ImGui::Begin("Canvas", nullptr, flags);
    ImGui::PopStyleVar();
    if (!open) {
        ImGui::End();
        return;
    }
    // Fit the canvas's aspect into the window, centred.
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float aspect = static_cast<float>(area.width() / area.height());
    ImVec2 size{avail.x, avail.x / aspect};
    if (size.y > avail.y) size = {avail.y * aspect, avail.y};
    size.x = std::max(size.x, 16.0f);
    size.y = std::max(size.y, 16.0f);
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const ImVec2 p0{cursor.x + std::max(0.0f, (avail.x - size.x) * 0.5f), cursor.y + std::max(0.0f, (avail.y - size.y) * 0.5f)};
    ImGui::SetCursorScreenPos(p0);
    ImGui::InvisibleButton("canvas", size);
    ctx.record("canvas");

    render::CanvasPlacement placement;
    placement.min = p0;
    placement.max = {p0.x + size.x, p0.y + size.y};
    placement.area = area;

    // The mouse: positions in metres, clamped to the canvas while dragging.
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (ImGui::IsItemActivated()) {
        Command c;
        c.kind = Command::Kind::PressCentre;
        c.point = clampTo(area, placement.toMetres(mouse));
        ctx.push(c);
    } else if (ImGui::IsItemActive()) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        if (d.x != 0.0f || d.y != 0.0f) {
            Command c;
            c.kind = Command::Kind::MoveCentre;
            c.point = clampTo(area, placement.toMetres(mouse));
            ctx.push(c);
        }
    }
    if (ImGui::IsItemDeactivated()) ctx.push({.kind = Command::Kind::ReleaseCentre});
    const bool hovered = ImGui::IsItemHovered() || ImGui::IsItemActive();

    ImDrawList& list = *ImGui::GetWindowDrawList();
    if (images.canvas != 0) {
        render::addOpaqueImage(list, images.canvas, placement.min, placement.max);
    } else {
        const bool light = sim.scenario().mode == canvas::Mode::Light;
        list.AddRectFilled(placement.min, placement.max, light ? IM_COL32(0, 0, 0, 255) : IM_COL32(255, 255, 255, 255));
    }
    if (images.heatmap != 0 && ctx.state.view.overlays.heatmap) list.AddImage(textureOf(images.heatmap), placement.min, placement.max);
    list.PushClipRect(placement.min, placement.max, true);
    render::drawOverlays(list, placement, sim, ctx.state.view.overlays);
    if (const auto centre = ctx.session.heldCentre()) {
        const ImVec2 c = placement.toScreen(*centre);
        list.AddCircle(c, 10.0f, IM_COL32(255, 255, 255, 230), 24, 3.0f);
        list.AddCircle(c, 10.0f, IM_COL32(30, 30, 30, 255), 24, 1.5f);
        list.AddLine({c.x - 16, c.y}, {c.x + 16, c.y}, IM_COL32(30, 30, 30, 255), 1.5f);
        list.AddLine({c.x, c.y - 16}, {c.x, c.y + 16}, IM_COL32(30, 30, 30, 255), 1.5f);
    }
    if (hovered) {
        // The pointer's position in the corner, not in a tooltip over the painting.
        const Vec2 m = clampTo(area, placement.toMetres(mouse));
        char text[96];
        std::snprintf(text, sizeof text, "(%.2f, %.2f) m  %s", m.x(), m.y(),
                      ImGui::IsItemActive() ? "drag to move the colours" : "click: the colours come here");
        const ImVec2 textSize = ImGui::CalcTextSize(text);
        const ImVec2 at{placement.min.x + 6.0f, placement.max.y - textSize.y - 8.0f};
        list.AddRectFilled({at.x - 4.0f, at.y - 2.0f}, {at.x + textSize.x + 4.0f, at.y + textSize.y + 2.0f}, IM_COL32(0, 0, 0, 150), 3.0f);
        list.AddText(at, IM_COL32(255, 255, 255, 255), text);
    }
    list.PopClipRect();
    list.AddRect(placement.min, placement.max, IM_COL32(90, 90, 90, 255));
    ImGui::End();
}

}  // namespace swarmpaint::app
