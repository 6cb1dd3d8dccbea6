// Which scenario is painted: a path to type, files dropped on the window,
// and the recent ones. (Music files join here when the analysis is wired in.)
#include "panels.hpp"

#include "swarmpaint/app/music_run.hpp"

#include <imgui_stdlib.h>

namespace swarmpaint::app {

void drawScenarioPanel(PanelContext& ctx) {
    ScenarioState& s = ctx.state.scenario;
    // Drops are opened whether or not the section is open.
    // Scenarios are JSON; anything else is taken for music.
    for (const auto& path : s.dropped) {
        ctx.push({.kind = isScenarioFile(path) ? Command::Kind::OpenScenario : Command::Kind::OpenAudio, .text = path});
    }
    s.dropped.clear();
    if (!ImGui::CollapsingHeader("Scenario")) return;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 60.0f);
    const bool enter = ImGui::InputText("##scenario", &s.path, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Open") || enter) ctx.push({.kind = Command::Kind::OpenScenario, .text = s.path});
    if (!s.recent.empty()) {
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 60.0f);
        if (ImGui::BeginCombo("recent", s.recent.front().c_str())) {
            for (const auto& r : s.recent) {
                if (ImGui::Selectable(r.c_str())) ctx.push({.kind = isScenarioFile(r) ? Command::Kind::OpenScenario : Command::Kind::OpenAudio, .text = r});
            }
            ImGui::EndCombo();
        }
    }
    ImGui::TextDisabled("or drop a scenario .json (or music, see Music) on the window");
}

}  // namespace swarmpaint::app
