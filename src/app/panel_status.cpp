// Time, speed, the step's profile and the last notice.
#include "panels.hpp"

namespace swarmpaint::app {

void drawStatusPanel(PanelContext& ctx, const PanelLayout& layout) {
    ImGui::SetNextWindowPos(layout.statusPos, layout.cond);
    ImGui::SetNextWindowSize(layout.statusSize, layout.cond);
    if (!ImGui::Begin("Status", nullptr, ImGuiWindowFlags_NoCollapse)) {
        ImGui::End();
        return;
    }
    const sim::Simulation& sim = ctx.session.sim();
    const auto& s = sim.scenario();
    ImGui::Text("t = %.2f s   step %lld", sim.time(), sim.stepIndex());
    ImGui::Text("N = %zu   L = %.2f m   w = %.1f", s.robots.size(), s.L, s.trailWidth);
    if (ctx.stats.fps > 0.0) {
        ImGui::Text("%.0f fps (%.1f ms a frame)%s", ctx.stats.fps, ctx.stats.frameMs, ctx.session.paused() ? "   paused" : "");
    } else {
        ImGui::Text("%s", ctx.session.paused() ? "paused" : "running");
    }
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize("Reset layout").x - 8.0f);
    if (ImGui::SmallButton("Reset layout")) ctx.state.resetLayout = true;
    // Timings only when measured: screenshots stay the same from run to run.
    const auto& p = sim.profile();
    if (ctx.stats.fps > 0.0) ImGui::Text("step: coverage %.0f us, physics %.0f us, paint %.0f us", p.coverage * 1e6, p.physics * 1e6, p.paint * 1e6);
    if (!ctx.state.message.empty()) ImGui::TextWrapped("%s", ctx.state.message.c_str());
    ImGui::End();
}

}  // namespace swarmpaint::app
