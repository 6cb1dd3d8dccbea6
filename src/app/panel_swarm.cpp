// The swarm: the paper's 13 setups as presets, N, and a robots x C/M/Y
// equipment grid (Table I); edits are applied with one button because a new
// swarm starts a new painting.
#include "panels.hpp"

#include "swarmpaint/core/error.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>

namespace swarmpaint::app {

void resizeSwarm(SwarmState& swarm, int n) {
    n = std::clamp(n, 1, kMaxRobots);
    swarm.equipment.resize(static_cast<std::size_t>(n), PigmentSet(7));
    swarm.setup = 0;
}

bool togglePigment(SwarmState& swarm, std::size_t robot, int pigment) {
    if (robot >= swarm.equipment.size() || pigment < 0 || pigment >= kPigmentCount) return false;
    PigmentSet& set = swarm.equipment[robot];
    const auto bits = static_cast<std::uint8_t>(set.bits() ^ (1u << pigment));
    if (bits == 0) return false;
    set = PigmentSet(bits);
    swarm.setup = 0;
    return true;
}

SwarmState swarmOf(const sim::Simulation& sim) {
    SwarmState s;
    s.setup = sim.scenario().setupNumber.value_or(0);
    s.equipment = sim.equipment();
    return s;
}

namespace {

// The presets' descriptions for the tooltips, read once; a missing asset
// gives an empty line rather than an error in the middle of a frame.
const std::string& setupSummary(int n) {
    static std::array<std::optional<std::string>, 14> cache;
    auto& entry = cache[static_cast<std::size_t>(n)];
    if (!entry) {
        try {
            const sim::RobotSetup s = sim::loadSetup(n);
            std::string robots;
            for (const auto& e : s.equipment) robots += (robots.empty() ? "" : " ") + e.letters();
            char head[96];
            std::snprintf(head, sizeof head, "Setup %d: N = %zu, L = %g, w = %g\n", n, s.equipment.size(), s.L, s.trailWidth);
            entry = head + robots;
        } catch (const std::exception& e) {
            entry = std::string("setup ") + std::to_string(n) + ": " + e.what();
        }
    }
    return *entry;
}

}  // namespace

void drawSwarmPanel(PanelContext& ctx) {
    SwarmState& swarm = ctx.state.swarm;
    if (!ImGui::CollapsingHeader("Swarm", ImGuiTreeNodeFlags_DefaultOpen)) return;

    ImGui::TextUnformatted("Setups (Table I)");
    const int running = ctx.session.sim().scenario().setupNumber.value_or(0);
    for (int n = 1; n <= 13; ++n) {
        if (n != 1 && n != 8) ImGui::SameLine();
        const bool current = n == running;
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        const std::string label = std::to_string(n);
        if (ImGui::Button(label.c_str(), ImVec2(30, 0))) ctx.push({.kind = Command::Kind::ApplySetup, .number = n});
        ctx.record("setup " + label);
        if (current) ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", setupSummary(n).c_str());
    }

    int n = static_cast<int>(swarm.equipment.size());
    ImGui::SetNextItemWidth(100);
    if (ImGui::InputInt("N robots", &n)) resizeSwarm(swarm, n);
    ctx.record("N");

    const bool pending = ctx.session.sim().equipment() != swarm.equipment;
    ImGui::SameLine();
    ImGui::BeginDisabled(!pending);
    if (ImGui::Button("Apply swarm")) {
        Command c{.kind = Command::Kind::ApplySwarm};
        c.equipment = swarm.equipment;
        ctx.push(c);
    }
    ctx.record("apply swarm");
    ImGui::EndDisabled();
    if (pending) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "pending");
    }

    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit |
                                  ImGuiTableFlags_ScrollY;
    const float rows = static_cast<float>(std::min<std::size_t>(swarm.equipment.size(), 8) + 1);
    if (ImGui::BeginTable("equipment", 4, flags, ImVec2(0, rows * (ImGui::GetFrameHeight() + 2.0f) + 4.0f))) {
        ImGui::TableSetupScrollFreeze(0, 1);
        ImGui::TableSetupColumn("robot");
        for (int j = 0; j < kPigmentCount; ++j) ImGui::TableSetupColumn(std::string(1, kPigmentLetters[static_cast<std::size_t>(j)]).c_str());
        ImGui::TableHeadersRow();
        for (std::size_t i = 0; i < swarm.equipment.size(); ++i) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::Text("%zu", i + 1);
            for (int j = 0; j < kPigmentCount; ++j) {
                ImGui::TableSetColumnIndex(j + 1);
                bool has = swarm.equipment[i].has(j);
                ImGui::PushID(static_cast<int>(i * kPigmentCount + static_cast<std::size_t>(j)));
                ImGui::PushStyleColor(ImGuiCol_CheckMark, ImGui::ColorConvertU32ToFloat4(render::pigmentColour(j)));
                if (ImGui::Checkbox("##p", &has)) togglePigment(swarm, i, j);
                ImGui::PopStyleColor();
                ImGui::PopID();
            }
        }
        ImGui::EndTable();
    }
}

}  // namespace swarmpaint::app
