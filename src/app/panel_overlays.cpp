// What is drawn over the painting, and how long a click holds the densities.
#include "panels.hpp"

namespace swarmpaint::app {

void drawOverlaysPanel(PanelContext& ctx) {
    ViewState& v = ctx.state.view;
    if (!ImGui::CollapsingHeader("Overlays", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::Checkbox("robots", &v.overlays.robots);
    ImGui::SameLine();
    ImGui::Checkbox("centroids", &v.overlays.centroids);
    ImGui::SameLine();
    ImGui::Checkbox("heat map", &v.overlays.heatmap);
    ctx.record("heat map");
    ImGui::TextUnformatted("Voronoi cells:");
    for (int j = 0; j < kPigmentCount; ++j) {
        ImGui::SameLine();
        const char label[] = {kPigmentLetters[static_cast<std::size_t>(j)], '\0'};
        ImGui::PushStyleColor(ImGuiCol_CheckMark, ImGui::ColorConvertU32ToFloat4(render::pigmentColour(j)));
        ImGui::Checkbox(label, &v.overlays.voronoi[static_cast<std::size_t>(j)]);
        ImGui::PopStyleColor();
    }

    ImGui::TextUnformatted("A click on the canvas holds the densities");
    int hold = v.hold == HoldMode::UntilNextChord ? 1 : 0;
    ImGui::RadioButton("until released", &hold, 0);
    ImGui::SameLine();
    ImGui::RadioButton("until the next chord", &hold, 1);
    v.hold = hold == 1 ? HoldMode::UntilNextChord : HoldMode::UntilReleased;
    ImGui::BeginDisabled(!ctx.session.heldCentre().has_value());
    if (ImGui::Button("Let go")) ctx.push({.kind = Command::Kind::LetGoCentre});
    ImGui::EndDisabled();
    if (const auto c = ctx.session.heldCentre()) {
        ImGui::SameLine();
        ImGui::Text("held at (%.1f, %.1f) m", c->x(), c->y());
    }
}

}  // namespace swarmpaint::app
