// Reading scenarios and setups, and every kind of bad input.
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/sim/scenario.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace swarmpaint::sim {
namespace {

const char* const kGood = R"({
  "canvas": {"width_m": 20, "height_m": 10},
  "robots": [{"x": 1, "y": 2, "theta": 0.5, "pigments": "CM"}, {"x": 3, "y": 4, "pigments": "Y"}],
  "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 2], "K": 3}],
  "L": 3, "trail_width": 10, "dt": 0.02, "seed": 5
})";

TEST(Scenario, ReadsAllFields) {
    const Scenario s = parseScenario(kGood, "good.json");
    EXPECT_DOUBLE_EQ(s.canvas.width(), 20.0);
    EXPECT_DOUBLE_EQ(s.canvas.height(), 10.0);
    ASSERT_EQ(s.robots.size(), 2u);
    EXPECT_EQ(s.robots[0].pigments.letters(), "CM");
    EXPECT_DOUBLE_EQ(s.robots[0].pose.heading, 0.5);
    ASSERT_EQ(s.densities.size(), 1u);
    EXPECT_DOUBLE_EQ(s.densities[0].at(0.0).sigma.y(), 2.0);
    EXPECT_DOUBLE_EQ(s.L, 3.0);
    EXPECT_DOUBLE_EQ(s.trailWidth, 10.0);
    EXPECT_DOUBLE_EQ(s.dt, 0.02);
    EXPECT_EQ(s.seed, 5u);
    EXPECT_EQ(s.canvasHeightPx(), 512);
    // w = 10 paper units on a 20 m canvas: 20/300*10 m, 3.3 % of the width.
    EXPECT_NEAR(s.strokeWidthMetres() / s.canvas.width(), 10.0 / 300.0, 1e-12);
}

TEST(Scenario, KeyframesInterpolateAndHold) {
    const Scenario s = parseScenario(R"({
      "canvas": {"width_m": 10, "height_m": 10}, "robots": [{"x": 1, "y": 1, "pigments": "C"}],
      "densities": [{"pigment": "CY", "keyframes": [
         {"t": 1, "mean": [0, 0], "sigma": [1, 1], "K": 1},
         {"t": 3, "mean": [4, 2], "sigma": [3, 1], "K": 5}]}]})",
                                     "k.json");
    ASSERT_EQ(s.densities.size(), 2u);   // one per pigment letter
    EXPECT_EQ(s.densities[1].pigment, Pigment::Yellow);
    const auto g = s.densities[0].at(2.0);
    EXPECT_DOUBLE_EQ(g.mean.x(), 2.0);
    EXPECT_DOUBLE_EQ(g.sigma.x(), 2.0);
    EXPECT_DOUBLE_EQ(g.weight, 3.0);
    EXPECT_DOUBLE_EQ(s.densities[0].at(0.0).mean.x(), 0.0);
    EXPECT_DOUBLE_EQ(s.densities[0].at(9.0).mean.x(), 4.0);
}

TEST(Setups, TheThirteenSetupsOfTableOne) {
    const int robots[14] = {0, 6, 9, 12, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6};
    const double L[14] = {0, 1, 1, 1, 3, 5, 1, 1, 1, 1, 1, 1, 1, 1};
    const double w[14] = {0, 15, 15, 15, 15, 15, 10, 20, 15, 15, 15, 15, 15, 15};
    for (int n = 1; n <= 13; ++n) {
        const RobotSetup s = loadSetup(n);
        EXPECT_EQ(s.number, n);
        EXPECT_EQ(static_cast<int>(s.equipment.size()), robots[n]) << "setup " << n;
        EXPECT_DOUBLE_EQ(s.L, L[n]) << "setup " << n;
        EXPECT_DOUBLE_EQ(s.trailWidth, w[n]) << "setup " << n;
    }
    auto letters = [](const RobotSetup& s) {
        std::string out;
        for (const auto& e : s.equipment) out += e.letters() + " ";
        return out;
    };
    EXPECT_EQ(letters(loadSetup(8)), "C M Y C M Y ");
    EXPECT_EQ(letters(loadSetup(9)), "CM MY CY CM MY CY ");
    EXPECT_EQ(letters(loadSetup(10)), "C M Y CM MY CY ");
    EXPECT_EQ(letters(loadSetup(11)), "CM MY CY CMY CMY CMY ");
    EXPECT_EQ(letters(loadSetup(12)), "C M Y CMY CMY CMY ");
    EXPECT_EQ(letters(loadSetup(13)), "C M CY CM CMY CMY ");
}

TEST(Setups, ApplyPlacesRobotsOnTheAuthorsLine) {
    Scenario s = parseScenario(kGood, "good.json");
    applySetup(s, loadSetup(3));
    ASSERT_EQ(s.robots.size(), 12u);
    for (const auto& r : s.robots) {
        EXPECT_DOUBLE_EQ(r.pose.position.y(), 5.0);
        EXPECT_EQ(r.pigments.letters(), "CMY");
    }
    EXPECT_DOUBLE_EQ(s.L, 1.0);
    EXPECT_EQ(s.setupNumber, 3);
}

TEST(Setups, RandomLayoutFollowsTheSeed) {
    Scenario a = parseScenario(kGood, "good.json");
    a.layout = Layout::Random;
    Scenario b = a, c = a;
    c.seed = 99;
    applySetup(a, loadSetup(1));
    applySetup(b, loadSetup(1));
    applySetup(c, loadSetup(1));
    EXPECT_EQ(a.robots[2].pose.position, b.robots[2].pose.position);
    EXPECT_NE(a.robots[2].pose.position, c.robots[2].pose.position);
    for (const auto& r : a.robots) EXPECT_TRUE(a.canvas.contains(r.pose.position));
}

TEST(Setups, ArgumentIsANumberOrAFile) {
    EXPECT_EQ(loadSetupArgument("9").number, 9);
    const auto dir = swarmpaint::testing::scratchDir("setup-file");
    const auto path = (dir / "mine.json").string();
    std::ofstream(path) << R"({"name": "mine", "robots": ["C", "MY"], "L": 2, "trail_width": 12})";
    const RobotSetup s = loadSetupArgument(path);
    EXPECT_EQ(s.equipment.size(), 2u);
    EXPECT_EQ(s.name, "mine");
    EXPECT_THROW(loadSetupArgument("14"), InputError);
    EXPECT_THROW(loadSetupArgument("0"), InputError);
    // A number that is no setup number says so (it read "3.5: no such file").
    for (const char* wrong : {"3.5", "-2", "1e3", "14"}) {
        try {
            loadSetupArgument(wrong);
            ADD_FAILURE() << wrong;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), std::string("--setup: the paper's setups are numbered 1 to 13, got ") + wrong);
        }
    }
    // A scenario's missing setup file is named with the scenario and its field.
    const auto scenario = (dir / "scene.json").string();
    std::ofstream(scenario) << R"({"canvas": {"width_m": 10, "height_m": 10}, "setup": "gone.json",
                                   "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 1]}]})";
    try {
        loadScenario(scenario);
        ADD_FAILURE();
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(scenario + ": setup: ", 0), 0u) << what;
        EXPECT_NE(what.find("gone.json: no such file"), std::string::npos) << what;
    }
}

// Each bad input names the file and the field and says what is wrong.
struct BadCase {
    const char* name;
    const char* json;
    const char* expected;   // a piece of the message
};

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsRejectedWithAClearMessage) {
    const BadCase& c = GetParam();
    try {
        parseScenario(c.json, "bad.json");
        FAIL() << "accepted " << c.name;
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad.json"), std::string::npos) << what;
        EXPECT_NE(what.find(c.expected), std::string::npos) << "message: " << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    }
}

#define CANVAS R"("canvas": {"width_m": 10, "height_m": 10})"
#define ROBOT R"("robots": [{"x": 1, "y": 1, "pigments": "C"}])"
#define DENSITY R"("densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 1]}])"

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadScenario,
    ::testing::Values(
        BadCase{"malformed", R"({"canvas": {"width_m": 10,, }})", "line 1, column"},
        BadCase{"truncated", "{\n \"canvas\": {\n", "malformed JSON at line"},
        BadCase{"not an object", "[1, 2]", "expected an object"},
        BadCase{"unknown field", "{" CANVAS "," ROBOT "," DENSITY R"(, "colour": 3})", "colour: unknown field"},
        BadCase{"unknown nested", "{" R"("canvas": {"width_m": 10, "height_m": 10, "depth": 1})" "," ROBOT "," DENSITY "}",
                "canvas.depth: unknown field"},
        BadCase{"missing canvas", "{" ROBOT "," DENSITY "}", "canvas: missing required field"},
        BadCase{"missing robots", "{" CANVAS "," DENSITY "}", "robots: missing"},
        BadCase{"missing densities", "{" CANVAS "," ROBOT "}", "densities: missing required field"},
        BadCase{"no robots", "{" CANVAS R"(, "robots": [], )" DENSITY "}", "N = 0"},
        BadCase{"zero canvas", R"({"canvas": {"width_m": 0, "height_m": 10}, )" ROBOT "," DENSITY "}",
                "canvas.width_m: the canvas must have a positive size"},
        BadCase{"infinite", R"({"canvas": {"width_m": 1e999, "height_m": 10}, )" ROBOT "," DENSITY "}", "number overflow parsing '1e999'"},
        BadCase{"NaN literal", R"({"canvas": {"width_m": NaN, "height_m": 10}, )" ROBOT "," DENSITY "}", "malformed JSON"},
        BadCase{"string number", R"({"canvas": {"width_m": "10", "height_m": 10}, )" ROBOT "," DENSITY "}",
                "canvas.width_m: expected a number"},
        BadCase{"sigma zero", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 0]}]})",
                "densities[0].sigma[1]: must be > 0"},
        BadCase{"sigma negative", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [-1, 1]}]})",
                "densities[0].sigma[0]: must be > 0"},
        BadCase{"sigma short", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1]}]})",
                "densities[0].sigma: expected an array of two numbers"},
        BadCase{"negative K", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 1], "K": -2}]})",
                "densities[0].K: must be >= 0 and <= 1000000"},
        BadCase{"bad pigment", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "R", "mean": [5, 5], "sigma": [1, 1]}]})",
                "densities[0].pigment"},
        BadCase{"keyframes back in time", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "C", "keyframes": [
                {"t": 2, "mean": [5, 5], "sigma": [1, 1]}, {"t": 1, "mean": [5, 5], "sigma": [1, 1]}]}]})",
                "densities[0].keyframes[1].t: keyframe times must increase"},
        BadCase{"L zero", "{" CANVAS "," ROBOT "," DENSITY R"(, "L": 0})", "L: must be > 0"},
        BadCase{"L negative", "{" CANVAS "," ROBOT "," DENSITY R"(, "L": -1})", "L: must be > 0"},
        BadCase{"w negative", "{" CANVAS "," ROBOT "," DENSITY R"(, "trail_width": -1})", "trail_width: must be >= 0"},
        BadCase{"dt zero", "{" CANVAS "," ROBOT "," DENSITY R"(, "dt": 0})", "dt: must be >= 0.0001"},
        // A nanosecond step ran for ever at 0 % (a second of painting is a billion steps).
        BadCase{"dt tiny", "{" CANVAS "," ROBOT "," DENSITY R"(, "dt": 1e-9})", "dt: must be >= 0.0001 and <= 0.1"},
        // K = 1.7e308 overflowed the coverage sums: every robot's pose NaN, a blank PNG, exit 0.
        BadCase{"K huge", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 1], "K": 1.7e308}]})",
                "densities[0].K: must be >= 0 and <= 1000000"},
        BadCase{"robot pigments", "{" CANVAS R"(, "robots": [{"x": 1, "y": 1, "pigments": "CX"}], )" DENSITY "}",
                "robots[0].pigments"},
        BadCase{"robot missing y", "{" CANVAS R"(, "robots": [{"x": 1, "pigments": "C"}], )" DENSITY "}",
                "robots[0].y: missing required field"},
        BadCase{"robot outside", "{" CANVAS R"(, "robots": [{"x": 11, "y": 1, "pigments": "C"}], )" DENSITY "}",
                "robots[0]: position (11, 1) is outside the canvas"},
        BadCase{"robots and setup", "{" CANVAS "," ROBOT "," DENSITY R"(, "setup": 3})", "setup: give either robots or setup"},
        BadCase{"setup out of range", "{" CANVAS "," DENSITY R"(, "setup": 14})", "setup: must be between 1 and 13"},
        BadCase{"pixels", "{" R"("canvas": {"width_m": 10, "height_m": 10, "pixels": 3})" "," ROBOT "," DENSITY "}",
                "canvas.pixels: must be between 16 and 8192"},
        BadCase{"mode", "{" CANVAS "," ROBOT "," DENSITY R"(, "mode": "oil"})", "mode: expected \"paint\" or \"light\""},
        // The width given (perhaps by --width) and the canvas's, not only the field.
        BadCase{"trail too wide", "{" CANVAS "," ROBOT "," DENSITY R"(, "trail_width": 400})",
                "trail_width: a trail 400 paper units wide (13.3333 m) is wider than the canvas's shorter side (10 m)"},
        // The second of two "L"s won without a word.
        BadCase{"key twice", "{" CANVAS "," ROBOT "," DENSITY R"(, "L": 1, "L": 2})", "L: given twice in one object"},
        BadCase{"nested key twice", "{" CANVAS "," ROBOT R"(, "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 1], "K": 1, "K": 2}]})",
                "densities[0].K: given twice in one object"},
        // A canvas 10,000 times taller than wide would have been 2^33 pixels (the canvas refused it, unnamed).
        BadCase{"too tall", R"({"canvas": {"width_m": 10, "height_m": 100000, "pixels": 1024}, )" ROBOT "," DENSITY "}",
                "canvas: at 1024 pixels across, a 10 x 100000 m canvas would be 10240000 pixels high (1 to 8192)"},
        BadCase{"too thin", R"({"canvas": {"width_m": 100, "height_m": 0.001}, )" ROBOT "," DENSITY "}",
                "robot_radius: the canvas must be more than four robot radii (1.2 m) on its shorter side, got 100 x 0.001 m"}),
    [](const ::testing::TestParamInfo<BadCase>& param) {
        std::string n = param.param.name;
        for (char& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        return n;
    });

TEST(Scenario, UnreadablePathsNameTheFile) {
    try {
        loadScenario("/nonexistent/scenario.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.json: no such file"), std::string::npos) << e.what();
    }
    const auto dir = swarmpaint::testing::scratchDir("scenario-dir");
    EXPECT_THROW(loadScenario(dir.string()), InputError);
}

}  // namespace
}  // namespace swarmpaint::sim
