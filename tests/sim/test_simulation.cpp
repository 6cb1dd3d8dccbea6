// The fixed-step simulation: determinism and the paper's parameter effects.
#include "swarmpaint/sim/scenario.hpp"
#include "swarmpaint/sim/simulation.hpp"
#include "swarmpaint/sim/trace.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace swarmpaint::sim {
namespace {

Scenario shortScenario() {
    return loadScenario(swarmpaint::testing::sourcePath("shared/short_scenario.json").string());
}

TEST(Simulation, SameScenarioSameDigest) {
    const Scenario s = shortScenario();
    Simulation a(s), b(s);
    a.runUntil(2.0);
    b.runUntil(2.0);
    EXPECT_EQ(a.stepIndex(), 200);
    EXPECT_EQ(a.stateDigest(), b.stateDigest());
}

TEST(Simulation, DigestSeesEveryChange) {
    Scenario s = shortScenario();
    Simulation a(s);
    a.runUntil(1.0);
    s.robots[0].pose.position.x() += 1e-9;
    Simulation b(s);
    b.runUntil(1.0);
    EXPECT_NE(a.stateDigest(), b.stateDigest());
}

TEST(Simulation, RandomLayoutDependsOnTheSeed) {
    Scenario s = shortScenario();
    s.layout = Layout::Random;
    Scenario t = s;
    t.seed = s.seed + 1;
    applySetup(s, loadSetup(1));
    applySetup(t, loadSetup(1));
    Simulation a(s), b(t);
    a.runUntil(0.5);
    b.runUntil(0.5);
    EXPECT_NE(a.stateDigest(), b.stateDigest());
}

TEST(Simulation, RobotsPaintInTheirPigmentMix) {
    Simulation sim(shortScenario());
    sim.runUntil(4.0);
    // Robot 1 carries M and Y: its paint can only absorb green and blue, so
    // the pixel under it keeps its red channel at white paper.
    const auto& spec = sim.canvas().spec();
    const Vec2 px = sim.canvas().toPixels(sim.poses()[1].position);
    const auto rgb = sim.canvas().linearRgb(static_cast<int>(px.x()), static_cast<int>(px.y()));
    (void)spec;
    EXPECT_LT(rgb[1] + rgb[2], 2.0f);
    for (const auto& rc : sim.coverage()) {
        EXPECT_NEAR(rc.alpha[0] + rc.alpha[1] + rc.alpha[2], 1.0, 1e-12);
    }
}

// Turning per metre travelled (rad/m) over a run, and the painting.
struct RunStats {
    double turnPerMetre = 0.0;
    canvas::Image8 image;
};

RunStats runWithL(double L) {
    Scenario s = loadScenario(swarmpaint::testing::sourcePath("shared/jump_scenario.json").string());
    s.L = L;
    Simulation sim(s);
    RunStats st;
    double turned = 0.0, travelled = 0.0;
    while (sim.time() < s.duration) {
        sim.step();
        for (const auto& c : sim.commands()) {
            turned += std::abs(c.turnRate) * s.dt;
            travelled += std::abs(c.speed) * s.dt;
        }
    }
    st.turnPerMetre = turned / travelled;
    st.image = sim.canvas().toImage();
    return st;
}

TEST(Simulation, LowerLTurnsTighterAndPaintsDifferently) {
    // The paper's setups 1, 4, 5 differ only in L = 1, 3, 5 metres. A
    // density that keeps jumping makes the robots turn and go: with small L
    // they turn on the spot and run straight, with large L they swing round
    // in wide arcs. Measured here: 2.1, 0.74, 0.51 rad/m.
    const RunStats l1 = runWithL(1.0), l3 = runWithL(3.0), l5 = runWithL(5.0);
    EXPECT_GT(l1.turnPerMetre, 1.5 * l3.turnPerMetre);
    EXPECT_GT(l3.turnPerMetre, 1.2 * l5.turnPerMetre);
    const auto d13 = swarmpaint::testing::compareImages(l1.image, l3.image, 8);
    const auto d35 = swarmpaint::testing::compareImages(l3.image, l5.image, 8);
    EXPECT_GT(d13.shareDiffering, 0.05);
    EXPECT_GT(d35.shareDiffering, 0.05);
}

double paintedShare(double w) {
    Scenario s = shortScenario();
    s.trailWidth = w;
    Simulation sim(s);
    sim.runUntil(2.0);
    const auto img = sim.canvas().toImage();
    long long painted = 0;
    for (std::size_t k = 0; k < img.rgb.size(); k += 3) {
        if (img.rgb[k] < 250 || img.rgb[k + 1] < 250 || img.rgb[k + 2] < 250) ++painted;
    }
    return static_cast<double>(painted) / (static_cast<double>(img.rgb.size()) / 3.0);
}

TEST(Simulation, WiderTrailsCoverMore) {
    const double a = paintedShare(10), b = paintedShare(15), c = paintedShare(20);
    EXPECT_GT(b, 1.2 * a);
    EXPECT_GT(c, 1.2 * b);
    EXPECT_EQ(paintedShare(0), 0.0);
}

TEST(Simulation, LiveParameterChangesTakeEffect) {
    Simulation sim(shortScenario());
    sim.step();
    sim.setL(5.0);
    sim.setTrailWidth(20.0);
    EXPECT_DOUBLE_EQ(sim.scenario().L, 5.0);
    EXPECT_DOUBLE_EQ(sim.scenario().trailWidth, 20.0);
    sim.setL(-1.0);   // ignored
    EXPECT_DOUBLE_EQ(sim.scenario().L, 5.0);
}

TEST(Simulation, ExternalDensitiesReplaceTheKeyframes) {
    // Handing the scenario's own field over each step gives the same run;
    // a different field gives a different one and the keyframes stay unread.
    const Scenario s = shortScenario();
    Simulation a(s), b(s), c(s);
    for (int k = 0; k < 100; ++k) {
        b.setDensities(s.densitiesAt(b.time()));
        coverage::DensityField moved = s.densitiesAt(c.time());
        for (auto& pigment : moved)
            for (auto& g : pigment.terms) g.mean += Vec2(2.0, -1.0);
        c.setDensities(moved);
        a.step();
        b.step();
        c.step();
    }
    EXPECT_TRUE(b.externalDensities());
    EXPECT_FALSE(a.externalDensities());
    EXPECT_EQ(a.stateDigest(), b.stateDigest());
    EXPECT_NE(a.stateDigest(), c.stateDigest());
    const double handedAt = c.time() - s.dt;   // the field of the last step
    EXPECT_DOUBLE_EQ(c.densities()[0].terms.at(0).mean.x(), s.densitiesAt(handedAt)[0].terms.at(0).mean.x() + 2.0);
}

TEST(Trace, HasOneRowPerRobotPerStepWithTheDocumentedColumns) {
    const auto dir = swarmpaint::testing::scratchDir("trace");
    const std::string path = (dir / "trace.csv").string();
    Simulation sim(shortScenario());
    {
        TraceWriter trace(path);
        for (int k = 0; k < 10; ++k) {
            sim.step();
            trace.write(sim);
        }
        trace.commit();
    }
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "t,robot,x,y,theta,v,omega,alpha_c,alpha_m,alpha_y,mass_c,mass_m,mass_y,cx_c,cy_c,cx_m,cy_m,cx_y,cy_y");
    std::string line;
    int rows = 0;
    std::string first;
    while (std::getline(in, line)) {
        if (rows == 0) first = line;
        ++rows;
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), 18) << line;
    }
    EXPECT_EQ(rows, 60);
    // Robot 0 carries C and M only: its yellow fields are empty, and its
    // pose is the scenario's start.
    EXPECT_EQ(first.rfind("0,0,2,10,1.5708", 0), 0u) << first;
    EXPECT_NE(first.find(",,"), std::string::npos);
}

TEST(Trace, UncommittedTraceLeavesNoFile) {
    const auto dir = swarmpaint::testing::scratchDir("trace-abandoned");
    const std::string path = (dir / "trace.csv").string();
    {
        TraceWriter trace(path);
    }
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace swarmpaint::sim
