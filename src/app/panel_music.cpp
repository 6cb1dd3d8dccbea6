// HOOK: the music panels. When the mapping module (issue 4) lands, the UI
// copies the analysis's latest MusicState into UiState::music each frame and
// this panel grows the chord, key, function and emotion swatches, tempo,
// chord wheel and timeline (one file each, see panels.hpp). Until then it
// plays music (the painting follows its clock) and says what is coming,
// showing nothing invented.
#include "panels.hpp"

#include <imgui_stdlib.h>

namespace swarmpaint::app {

void drawMusicPanel(PanelContext& ctx) {
    MusicUiState& m = ctx.state.music;
    if (!ImGui::CollapsingHeader("Music", ImGuiTreeNodeFlags_DefaultOpen)) return;

    // Playback: a file to open, play/pause, seek, restart.
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 60.0f);
    const bool enter = ImGui::InputTextWithHint("##audio", "audio file (WAV, FLAC, OGG, MP3, ...)", &m.audioPath,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Play##open") || enter) ctx.push({.kind = Command::Kind::OpenAudio, .text = m.audioPath});
    ctx.record("open audio");
    if (m.loading) ImGui::TextDisabled("decoding ...");
    if (m.loaded) {
        if (ImGui::Button(m.playing ? "Pause##music" : "Play##music", ImVec2(60, 0))) ctx.push({.kind = Command::Kind::PlayPause});
        ctx.record("play music");
        ImGui::SameLine();
        if (ImGui::Button("Restart")) ctx.push({.kind = Command::Kind::RestartMusic});
        ImGui::SameLine();
        double position = m.positionSeconds;
        const double zero = 0.0;
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
        if (ImGui::SliderScalar("##seek", ImGuiDataType_Double, &position, &zero, &m.durationSeconds, "%.1f s")) {
            ctx.push({.kind = Command::Kind::SeekMusic, .value = position});
        }
        ctx.record("seek");
        if (!m.playerNotice.empty()) ImGui::TextDisabled("%s", m.playerNotice.c_str());
    }

    if (!m.available) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("Chord, key, function, emotions, tempo, chord wheel and timeline appear here with the "
                           "music mapping; until then the densities come from the scenario.");
        ImGui::PopStyleColor();
        return;
    }
    ImGui::Text("chord %s   key %s   %s", m.chord.c_str(), m.key.c_str(), m.function.c_str());
    ImGui::Text("tempo %.0f bpm", m.tempoBpm);
    for (const auto& e : m.emotions) {
        const ImU32 c = render::mixColour(e.colour, canvas::Mode::Paint);
        ImGui::ColorButton(e.name.c_str(), ImGui::ColorConvertU32ToFloat4(c), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
        ImGui::SameLine();
        ImGui::Text("%s %.2f", e.name.c_str(), e.weight);
    }
}

}  // namespace swarmpaint::app
