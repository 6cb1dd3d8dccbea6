// HOOK: the music panels. When the mapping module (issue 4) lands, the UI
// copies the analysis's latest MusicState into UiState::music each frame and
// this panel grows the chord, key, function and emotion swatches, tempo,
// chord wheel and timeline (one file each, see panels.hpp). Until then it
// says what is coming and shows nothing invented.
#include "panels.hpp"

namespace swarmpaint::app {

void drawMusicPanel(PanelContext& ctx) {
    const MusicUiState& m = ctx.state.music;
    if (!ImGui::CollapsingHeader("Music", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (!m.available) {
        ImGui::TextDisabled("No music connected: the densities come from the scenario.");
        ImGui::TextDisabled("Chord, key, function, emotions, tempo, chord wheel and");
        ImGui::TextDisabled("timeline appear here with the music mapping.");
        return;
    }
    ImGui::Text("chord %s   key %s   %s", m.chord.c_str(), m.key.c_str(), m.function.c_str());
    ImGui::Text("tempo %.0f bpm   %.1f / %.1f s", m.tempoBpm, m.positionSeconds, m.durationSeconds);
    for (const auto& e : m.emotions) {
        const ImU32 c = render::mixColour(e.colour, canvas::Mode::Paint);
        ImGui::ColorButton(e.name.c_str(), ImGui::ColorConvertU32ToFloat4(c), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
        ImGui::SameLine();
        ImGui::Text("%s %.2f", e.name.c_str(), e.weight);
    }
}

}  // namespace swarmpaint::app
