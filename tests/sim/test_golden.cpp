// Golden image of a short scenario: the whole pipeline, pixel for pixel
// (within a tolerance for other compilers' rounding). Regenerate on purpose
// only: SWARMPAINT_UPDATE_GOLDEN=1 ctest -R Golden.
#include "swarmpaint/sim/scenario.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

namespace swarmpaint::sim {
namespace {

Scenario shortScenario() {
    return loadScenario(swarmpaint::testing::sourcePath("shared/short_scenario.json").string());
}

TEST(Golden, ShortScenarioPaint) {
    Simulation sim(shortScenario());
    sim.runUntil(4.0);
    // At most 0.5 % of the pixels may differ by more than 3/255 in a channel.
    EXPECT_TRUE(swarmpaint::testing::matchesGolden(sim.canvas().toImage(), "short_scenario_paint", 3, 0.005));
}

TEST(Golden, ShortScenarioLight) {
    Scenario s = shortScenario();
    s.mode = canvas::Mode::Light;
    Simulation sim(s);
    sim.runUntil(4.0);
    EXPECT_TRUE(swarmpaint::testing::matchesGolden(sim.canvas().toImage(), "short_scenario_light", 3, 0.005));
}

}  // namespace
}  // namespace swarmpaint::sim
