// Live parameters: L and w act at once; mode, pause, speed, clear, save.
#include "panels.hpp"

#include <imgui_stdlib.h>

#include <cmath>
#include <cstdio>

namespace swarmpaint::app {

void drawPaintingPanel(PanelContext& ctx) {
    PaintingState& p = ctx.state.painting;
    if (!ImGui::CollapsingHeader("Painting", ImGuiTreeNodeFlags_DefaultOpen)) return;

    // L: 0.2-10 m on a log scale (the paper's 1, 3 and 5 sit in the middle).
    // With music the tempo scales the L set here: the slider says what the
    // robots then use, so its number is not mistaken for theirs.
    const double lMin = 0.2, lMax = 10.0;
    const double used = ctx.session.sim().scenario().L;   // m
    const bool scaled = ctx.session.painter() != nullptr && std::abs(used - p.L) > 0.005 * p.L;
    char format[64] = "%.2f";
    if (scaled) std::snprintf(format, sizeof format, "%%.2f  (x tempo: %.2f)", used);
    if (ImGui::SliderScalar("L (m)", ImGuiDataType_Double, &p.L, &lMin, &lMax, format, ImGuiSliderFlags_Logarithmic)) {
        ctx.push({.kind = Command::Kind::SetL, .value = p.L});
    }
    ctx.record("L");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(scaled ? "look-ahead L: turn rate = (1/L) x sideways speed; small L turns sharply.\n"
                                   "The music's tempo scales it: the robots use the L in brackets."
                                 : "look-ahead L: turn rate = (1/L) x sideways speed; small L turns sharply");
    }
    const double wMin = 0.0, wMax = 40.0;
    if (ImGui::SliderScalar("w", ImGuiDataType_Double, &p.trailWidth, &wMin, &wMax, "%.1f")) {
        ctx.push({.kind = Command::Kind::SetTrailWidth, .value = p.trailWidth});
    }
    ctx.record("w");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("trail width in paper units (1/300 of the canvas width)");

    int mode = p.mode == canvas::Mode::Light ? 1 : 0;
    bool modeChanged = ImGui::RadioButton("paint", &mode, 0);
    ImGui::SameLine();
    modeChanged |= ImGui::RadioButton("light", &mode, 1);
    ctx.record("light");
    if (modeChanged) {
        p.mode = mode == 1 ? canvas::Mode::Light : canvas::Mode::Paint;
        Command c{.kind = Command::Kind::SetMode};
        c.mode = p.mode;
        ctx.push(c);
    }
    ImGui::SameLine();
    ImGui::TextDisabled("(restarts)");

    if (ImGui::Button(p.paused ? "Run" : "Pause", ImVec2(70, 0))) {
        p.paused = !p.paused;
        ctx.push({.kind = Command::Kind::SetPaused, .flag = p.paused});
    }
    ctx.record("pause");
    ImGui::SameLine();
    ImGui::BeginDisabled(!p.paused);
    if (ImGui::Button("Step")) ctx.push({.kind = Command::Kind::StepOnce});
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Clear canvas")) ctx.push({.kind = Command::Kind::Clear});
    ctx.record("clear");

    const double sMin = 0.25, sMax = 4.0;
    if (ImGui::SliderScalar("speed", ImGuiDataType_Double, &p.speed, &sMin, &sMax, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
        ctx.push({.kind = Command::Kind::SetSpeed, .value = p.speed});
    }
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 80.0f);
    ImGui::InputText("##savepath", &p.savePath);
    ImGui::SameLine();
    if (ImGui::Button("Save PNG")) ctx.push({.kind = Command::Kind::Save, .text = unusedPath(p.savePath)});
    ctx.record("save");
}

}  // namespace swarmpaint::app
