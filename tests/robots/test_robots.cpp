// Unicycle conversion and the Box2D world.
#include "swarmpaint/robots/swarm_world.hpp"
#include "swarmpaint/robots/unicycle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swarmpaint::robots {
namespace {

constexpr double kPi = std::numbers::pi;
const UnicycleLimits kLimits{4.0, 30.0};

TEST(Unicycle, ForwardVelocityDrivesStraight) {
    const auto c = toUnicycle(Vec2(1.5, 0.0), 0.0, 2.0, kLimits);
    EXPECT_DOUBLE_EQ(c.speed, 1.5);
    EXPECT_DOUBLE_EQ(c.turnRate, 0.0);
}

TEST(Unicycle, SidewaysVelocityTurnsAtOneOverL) {
    for (double L : {1.0, 3.0, 5.0}) {
        const auto c = toUnicycle(Vec2(0.0, 2.0), 0.0, L, kLimits);
        EXPECT_NEAR(c.speed, 0.0, 1e-15);
        EXPECT_DOUBLE_EQ(c.turnRate, 2.0 / L);
    }
    // Facing +y, a velocity along -x is a left (counter-clockwise) turn.
    const auto c = toUnicycle(Vec2(-1.0, 0.0), kPi / 2, 1.0, kLimits);
    EXPECT_NEAR(c.turnRate, 1.0, 1e-12);
}

TEST(Unicycle, CommandsSaturate) {
    const auto c = toUnicycle(Vec2(100.0, 100.0), 0.0, 0.5, kLimits);
    EXPECT_DOUBLE_EQ(c.speed, 4.0);
    EXPECT_DOUBLE_EQ(c.turnRate, 30.0);
    const auto d = toUnicycle(Vec2(-100.0, -100.0), 0.0, 0.5, kLimits);
    EXPECT_DOUBLE_EQ(d.speed, -4.0);
    EXPECT_DOUBLE_EQ(d.turnRate, -30.0);
}

TEST(Unicycle, ArcIntegrationClosesACircle) {
    Pose p{Vec2(1.0, 2.0), 0.3};
    const UnicycleCommand cmd{2.0, 1.0};   // radius 2 m, period 2π s
    const int steps = 1000;
    for (int k = 0; k < steps; ++k) p = integrateUnicycle(p, cmd, 2.0 * kPi / steps);
    EXPECT_NEAR(p.position.x(), 1.0, 1e-9);
    EXPECT_NEAR(p.position.y(), 2.0, 1e-9);
    EXPECT_NEAR(wrapAngle(p.heading - 0.3), 0.0, 1e-9);
}

TEST(Unicycle, WrapAngleStaysInRange) {
    for (double a : {-10.0, -kPi, -1.0, 0.0, 1.0, kPi, 7.0, 100.0}) {
        const double w = wrapAngle(a);
        EXPECT_GT(w, -kPi - 1e-15);
        EXPECT_LE(w, kPi);
        EXPECT_NEAR(std::remainder(w - a, 2.0 * kPi), 0.0, 1e-12);
    }
}

SwarmWorldDef arena() {
    SwarmWorldDef d;
    d.arena = Rect{Vec2(0, 0), Vec2(10, 10)};
    d.robotRadius = 0.3;
    return d;
}

TEST(SwarmWorld, FreeRobotFollowsTheUnicycle) {
    const std::vector<Pose> start{{Vec2(3.0, 3.0), 0.2}};
    SwarmWorld w(arena(), start);
    Pose ref = start[0];
    const UnicycleCommand cmd{1.0, 0.5};
    for (int k = 0; k < 200; ++k) {
        w.step(std::vector<UnicycleCommand>{cmd}, 0.01);
        ref = integrateUnicycle(ref, cmd, 0.01);
    }
    // Box2D keeps positions in float: agreement to ~1e-5 m over 2 m of travel.
    EXPECT_NEAR(w.poses()[0].position.x(), ref.position.x(), 1e-4);
    EXPECT_NEAR(w.poses()[0].position.y(), ref.position.y(), 1e-4);
    EXPECT_NEAR(w.poses()[0].heading, ref.heading, 1e-12);
}

TEST(SwarmWorld, RobotsDoNotOverlap) {
    const std::vector<Pose> start{{Vec2(3.0, 5.0), 0.0}, {Vec2(7.0, 5.0), kPi}};
    SwarmWorld w(arena(), start);
    const std::vector<UnicycleCommand> cmds{{2.0, 0.0}, {2.0, 0.0}};
    double closest = 1e9;
    for (int k = 0; k < 300; ++k) {
        w.step(cmds, 0.01);
        closest = std::min(closest, (w.poses()[0].position - w.poses()[1].position).norm());
    }
    // Contacts are found at the start of a step, so a head-on approach can
    // overlap by up to one step of travel (2 x 2 cm); the solver then keeps
    // them apart to within Box2D's linear slop (5 mm) while they push on.
    EXPECT_GT(closest, 2 * 0.3 - 2 * 2.0 * 0.01 - 0.005);
    EXPECT_GT((w.poses()[0].position - w.poses()[1].position).norm(), 2 * 0.3 - 0.015);
}

TEST(SwarmWorld, CollisionsCanBeTurnedOff) {
    SwarmWorldDef d = arena();
    d.collisions = false;
    const std::vector<Pose> start{{Vec2(3.0, 5.0), 0.0}, {Vec2(7.0, 5.0), kPi}};
    SwarmWorld w(d, start);
    for (int k = 0; k < 150; ++k) w.step(std::vector<UnicycleCommand>{{2.0, 0.0}, {2.0, 0.0}}, 0.01);
    EXPECT_GT(w.poses()[0].position.x(), w.poses()[1].position.x());   // passed through
}

TEST(SwarmWorld, WallsKeepRobotsOnTheCanvas) {
    const std::vector<Pose> start{{Vec2(5.0, 5.0), 0.0}, {Vec2(5.0, 5.0), kPi / 2}};
    SwarmWorld w(arena(), start);
    for (int k = 0; k < 1000; ++k) w.step(std::vector<UnicycleCommand>{{4.0, 0.0}, {4.0, 0.0}}, 0.01);
    for (const auto& p : w.poses()) {
        EXPECT_GE(p.position.x(), 0.3 - 0.02);
        EXPECT_LE(p.position.x(), 10.0 - 0.3 + 0.02);
        EXPECT_GE(p.position.y(), 0.3 - 0.02);
        EXPECT_LE(p.position.y(), 10.0 - 0.3 + 0.02);
    }
}

TEST(SwarmWorld, StartOutsideIsMovedInside) {
    const std::vector<Pose> start{{Vec2(-2.0, 12.0), 0.0}, {Vec2(10.0, 0.0), 0.0}};
    SwarmWorld w(arena(), start);
    EXPECT_DOUBLE_EQ(w.poses()[0].position.x(), 0.3);
    EXPECT_DOUBLE_EQ(w.poses()[0].position.y(), 9.7);
    EXPECT_DOUBLE_EQ(w.poses()[1].position.x(), 9.7);
}

TEST(SwarmWorld, FastRobotsAreSubsteppedNotCapped) {
    // 300 m/s for 0.01 s is 3 m, above Box2D's 2 m per step cap.
    const std::vector<Pose> start{{Vec2(1.0, 5.0), 0.0}};
    SwarmWorld w(arena(), start);
    w.step(std::vector<UnicycleCommand>{{300.0, 0.0}}, 0.01);
    EXPECT_NEAR(w.poses()[0].position.x(), 4.0, 1e-4);
}

TEST(SwarmWorld, SameInputsSameOutputs) {
    auto run = [] {
        std::vector<Pose> start;
        for (int i = 0; i < 8; ++i) start.push_back({Vec2(1.0 + i, 5.0), 0.3 * i});
        SwarmWorld w(arena(), start);
        std::vector<UnicycleCommand> cmds;
        for (int i = 0; i < 8; ++i) cmds.push_back({3.0, (i % 3) - 1.0});
        for (int k = 0; k < 500; ++k) w.step(cmds, 0.01);
        return w.poses();
    };
    const auto a = run(), b = run();
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].position, b[i].position);
        EXPECT_EQ(a[i].heading, b[i].heading);
    }
}

}  // namespace
}  // namespace swarmpaint::robots
