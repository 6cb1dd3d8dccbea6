#include "swarmpaint/robots/swarm_world.hpp"

#include "swarmpaint/core/assert.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

namespace swarmpaint::robots {
namespace {

constexpr std::uint16_t kWallCategory = 0x0001;
constexpr std::uint16_t kRobotCategory = 0x0002;

// Box2D moves a body at most b2_maxTranslation (2 m) per step; stay well
// under it so a fast robot is never silently slowed down.
constexpr double kMaxTranslationPerStep = 0.5 * static_cast<double>(b2_maxTranslation);   // metres

b2Vec2 toB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

}  // namespace

struct SwarmWorld::Impl {
    b2World world{b2Vec2(0.0f, 0.0f)};
    b2Body* walls = nullptr;
    std::vector<b2Body*> bodies;
};

SwarmWorld::SwarmWorld(const SwarmWorldDef& def, std::span<const Pose> initial)
    : m_def(def), m_impl(std::make_unique<Impl>()) {
    SP_ASSERT(def.robotRadius > 0.0, "robot radius must be positive");
    SP_ASSERT(def.arena.width() > 2.0 * def.robotRadius && def.arena.height() > 2.0 * def.robotRadius,
              "arena must be wider than a robot");
    b2BodyDef wallDef;
    wallDef.type = b2_staticBody;
    m_impl->walls = m_impl->world.CreateBody(&wallDef);
    const Vec2 a = def.arena.min, c = def.arena.max;
    const Vec2 corners[4] = {a, Vec2(c.x(), a.y()), c, Vec2(a.x(), c.y())};
    for (int k = 0; k < 4; ++k) {
        b2EdgeShape edge;
        edge.SetTwoSided(toB2(corners[k]), toB2(corners[(k + 1) % 4]));
        b2FixtureDef fd;
        fd.shape = &edge;
        fd.friction = 0.0f;
        fd.filter.categoryBits = kWallCategory;
        fd.filter.maskBits = kRobotCategory;
        m_impl->walls->CreateFixture(&fd);
    }
    reset(initial);
}

SwarmWorld::~SwarmWorld() = default;

void SwarmWorld::reset(std::span<const Pose> poses) {
    for (b2Body* b : m_impl->bodies) m_impl->world.DestroyBody(b);
    m_impl->bodies.clear();
    m_poses.assign(poses.begin(), poses.end());
    const double r = m_def.robotRadius;
    for (Pose& p : m_poses) {
        // A robot starting on or beyond a wall is put just inside it.
        p.position.x() = std::clamp(p.position.x(), m_def.arena.min.x() + r, m_def.arena.max.x() - r);
        p.position.y() = std::clamp(p.position.y(), m_def.arena.min.y() + r, m_def.arena.max.y() - r);
        p.heading = wrapAngle(p.heading);

        b2BodyDef bd;
        bd.type = b2_dynamicBody;
        bd.position = toB2(p.position);
        // The heading is ours (kept in double, integrated exactly); Box2D
        // only resolves positions. Frictionless discs exert no torque.
        bd.fixedRotation = true;
        bd.allowSleep = false;
        b2Body* body = m_impl->world.CreateBody(&bd);
        b2CircleShape disc;
        disc.m_radius = static_cast<float>(r);
        b2FixtureDef fd;
        fd.shape = &disc;
        fd.density = 1.0f;
        fd.friction = 0.0f;
        fd.restitution = 0.0f;
        fd.filter.categoryBits = kRobotCategory;
        fd.filter.maskBits = m_def.collisions ? (kWallCategory | kRobotCategory) : kWallCategory;
        body->CreateFixture(&fd);
        m_impl->bodies.push_back(body);
    }
}

void SwarmWorld::step(std::span<const UnicycleCommand> commands, double dt) {
    SP_ASSERT(commands.size() == m_poses.size(), "one command per robot");
    SP_ASSERT(dt > 0.0, "time step must be positive");
    double fastest = 0.0;
    for (const auto& c : commands) fastest = std::max(fastest, std::abs(c.speed));
    // Split the step when the fastest robot would move too far for Box2D.
    const int substeps = std::max(1, static_cast<int>(std::ceil(fastest * dt / kMaxTranslationPerStep)));
    const double h = dt / substeps;
    for (int s = 0; s < substeps; ++s) {
        for (std::size_t i = 0; i < m_poses.size(); ++i) {
            const auto& c = commands[i];
            // Drive along the mid-step heading: second-order accurate arcs.
            const double mid = m_poses[i].heading + 0.5 * c.turnRate * h;
            m_impl->bodies[i]->SetLinearVelocity(toB2(c.speed * Vec2(std::cos(mid), std::sin(mid))));
        }
        m_impl->world.Step(static_cast<float>(h), m_def.velocityIterations, m_def.positionIterations);
        for (std::size_t i = 0; i < m_poses.size(); ++i) {
            const b2Vec2 p = m_impl->bodies[i]->GetPosition();
            m_poses[i].position = Vec2(static_cast<double>(p.x), static_cast<double>(p.y));
            m_poses[i].heading = wrapAngle(m_poses[i].heading + commands[i].turnRate * h);
        }
    }
}

}  // namespace swarmpaint::robots
