// The music: open and play a piece (the painting follows its clock), and
// what the mapping makes of it now: chord, key, harmonic function, emotions
// with their colours, tempo, a chord wheel with the chord lit, and the
// piece's chords on a timeline (click to seek).
#include "panels.hpp"

#include "swarmpaint/mapping/chord_wheel.hpp"

#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmpaint::app {
namespace {

// A palette colour as 8-bit sRGB.
ImU32 paletteColour(const mapping::Srgb& c) {
    auto byte = [](double v) { return static_cast<int>(std::lround(255.0 * std::clamp(v, 0.0, 1.0))); };
    return IM_COL32(byte(c.r), byte(c.g), byte(c.b), 255);
}

// Three rings of twelve places on the circle of fifths (mapping/chord_wheel.hpp),
// the current chord's place lit.
void drawChordWheel(const MusicUiState& m, float size) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(size, size));
    ImDrawList& list = *ImGui::GetWindowDrawList();
    const ImVec2 c{origin.x + size * 0.5f, origin.y + size * 0.5f};
    const float radii[3] = {size * 0.18f, size * 0.31f, size * 0.44f};
    static const char* const kNames[12] = {"C", "G", "D", "A", "E", "B", "F#", "Db", "Ab", "Eb", "Bb", "F"};
    std::optional<mapping::WheelPlace> lit;
    if (m.currentChord) lit = mapping::wheelPlace(*m.currentChord);
    for (int ring = 0; ring < 3; ++ring) list.AddCircle(c, radii[ring], IM_COL32(80, 80, 90, 255), 48, 1.0f);
    for (int step = 0; step < 12; ++step) {
        const double a = std::numbers::pi / 2 - step * std::numbers::pi / 6;
        for (int ring = 0; ring < 3; ++ring) {
            // Screen y points down: the wheel's y flips.
            const ImVec2 p{c.x + radii[ring] * static_cast<float>(std::cos(a)), c.y - radii[ring] * static_cast<float>(std::sin(a))};
            const bool on = lit && lit->step == step && static_cast<int>(lit->ring) == ring;
            list.AddCircleFilled(p, on ? 6.0f : 2.5f, on ? IM_COL32(255, 220, 80, 255) : IM_COL32(140, 140, 150, 255));
        }
        const float r = size * 0.5f - 2.0f;
        const ImVec2 t{c.x + (r - 6.0f) * static_cast<float>(std::cos(a)) - 5.0f, c.y - (r - 6.0f) * static_cast<float>(std::sin(a)) - 6.0f};
        list.AddText(t, IM_COL32(170, 170, 180, 255), kNames[step]);
    }
}

// The chords as coloured bars over the piece's length; a click seeks.
void drawTimeline(PanelContext& ctx, const MusicUiState& m) {
    const float width = ImGui::GetContentRegionAvail().x;
    const float height = 18.0f;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("timeline", ImVec2(std::max(width, 10.0f), height));
    ctx.record("timeline");
    const double duration = std::max(m.durationSeconds, 1e-6);
    if (ImGui::IsItemActive()) {
        const double t = static_cast<double>(std::clamp((ImGui::GetIO().MousePos.x - p0.x) / std::max(width, 1.0f), 0.0f, 1.0f)) * duration;
        if (ImGui::IsItemActivated() || ImGui::GetIO().MouseDelta.x != 0.0f) ctx.push({.kind = Command::Kind::SeekMusic, .value = t});
    }
    ImDrawList& list = *ImGui::GetWindowDrawList();
    list.AddRectFilled(p0, {p0.x + width, p0.y + height}, IM_COL32(40, 40, 46, 255));
    for (const auto& s : m.timeline) {
        const float x0 = p0.x + static_cast<float>(s.start / duration) * width;
        const float x1 = p0.x + static_cast<float>(s.end / duration) * width;
        if (s.chord == "N") continue;
        list.AddRectFilled({x0, p0.y + 2}, {std::max(x1 - 1.0f, x0 + 1.0f), p0.y + height - 2}, paletteColour(s.colour));
    }
    const float x = p0.x + static_cast<float>(m.positionSeconds / duration) * width;
    list.AddLine({x, p0.y - 2}, {x, p0.y + height + 2}, IM_COL32(255, 255, 255, 255), 2.0f);
    if (ImGui::IsItemHovered()) {
        const double t = static_cast<double>(std::clamp((ImGui::GetIO().MousePos.x - p0.x) / std::max(width, 1.0f), 0.0f, 1.0f)) * duration;
        for (const auto& s : m.timeline) {
            if (t >= s.start && t < s.end) ImGui::SetTooltip("%.1f s: %s", t, s.chord.c_str());
        }
    }
}

}  // namespace

void drawMusicPanel(PanelContext& ctx) {
    MusicUiState& m = ctx.state.music;
    if (!ImGui::CollapsingHeader("Music", ImGuiTreeNodeFlags_DefaultOpen)) return;

    // Playback: a file to open (audio or MIDI), play/pause, seek, restart.
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 60.0f);
    const bool enter = ImGui::InputTextWithHint("##audio", "music file (WAV, FLAC, OGG, MP3, MIDI, ...)", &m.audioPath,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Open##music") || enter) ctx.push({.kind = Command::Kind::OpenAudio, .text = m.audioPath});
    ctx.record("open audio");
    if (m.loading) {
        ImGui::ProgressBar(static_cast<float>(m.loadProgress), ImVec2(-1, 0), m.loadStage.c_str());
    }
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
        if (!m.playerNotice.empty()) {
            ImGui::TextDisabled("%s", m.playerNotice.c_str());
        } else {
            const double none = 0.0, full = 1.0;
            double volume = m.volume;
            if (ImGui::SliderScalar("volume", ImGuiDataType_Double, &volume, &none, &full, "%.2f")) {
                ctx.push({.kind = Command::Kind::SetVolume, .value = volume});
            }
        }
    }

    if (!m.available) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("Open a piece (or drop it on the window): its chords, key, harmonic functions, emotions "
                           "and tempo then paint. Until then the densities come from the scenario.");
        ImGui::PopStyleColor();
        return;
    }

    // The reading below is what is being painted; while the painting is
    // paused and the music plays on, that is the last chord painted.
    // The row is always there, so the panels below stay put when it empties.
    ImGui::TextDisabled("%s", ctx.session.paused() && m.playing ? "painting paused: the last chord painted (Run or Space)" : "");

    // Now: the chord wheel at the left, the reading of the chord at the right.
    const float wheel = 120.0f;
    ImGui::BeginGroup();
    drawChordWheel(m, wheel);
    ImGui::EndGroup();
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::Text("%s", m.title.c_str());
    ImGui::Text("chord  %s", m.chord.c_str());
    ImGui::Text("key    %s", m.key.c_str());
    ImGui::Text("function %s", m.function.empty() ? "-" : m.function.c_str());
    ImGui::Text("tempo  %.0f bpm (L %.2f m)", m.tempoBpm, ctx.session.sim().scenario().L);
    for (const auto& e : m.emotions) {
        ImGui::ColorButton(e.name.c_str(), ImGui::ColorConvertU32ToFloat4(paletteColour(e.colour)),
                           ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop, ImVec2(14, 14));
        ImGui::SameLine();
        ImGui::TextUnformatted(e.name.c_str());
    }
    // Rows held for the emotions a chord lacks (Table II gives each function
    // three, none for N), so the panels below do not jump as chords change
    // under the pointer of an artist reaching for them.
    constexpr std::size_t kEmotionRows = 3;
    for (std::size_t row = m.emotions.size(); row < kEmotionRows; ++row) {
        ImGui::Dummy(ImVec2(14, 14));
        ImGui::SameLine();
        ImGui::TextUnformatted(" ");
    }
    ImGui::EndGroup();
    drawTimeline(ctx, m);
}

}  // namespace swarmpaint::app
