#pragma once
// The robots' physical world: a Box2D 2.4 world in metres with zero gravity,
// one dynamic disc body per robot and four static walls around the arena.
// Each step sets every body's velocity from its unicycle command (Box2D keeps
// nothing between steps but contacts), steps the world at a fixed dt, and
// reads the poses back. Contacts keep robots from overlapping and from
// leaving the arena. Box2D caps motion at 2 m and π/2 rad per step; the
// world checks that the commanded motion stays below both.

#include "swarmpaint/robots/unicycle.hpp"
#include "swarmpaint/core/types.hpp"

#include <memory>
#include <span>
#include <vector>

namespace swarmpaint::robots {

struct SwarmWorldDef {
    Rect arena;                       // walls on its four sides, metres
    double robotRadius = 0.3;         // disc radius, metres, > 0 (Box2D is happiest at 0.1–10 m)
    bool collisions = true;           // false: robots pass through each other (walls still hold)
    int velocityIterations = 8;       // Box2D solver iterations
    int positionIterations = 3;
};

class SwarmWorld {
public:
    // Poses outside the arena are moved inside it (by the robot's radius).
    SwarmWorld(const SwarmWorldDef& def, std::span<const Pose> initial);
    ~SwarmWorld();
    SwarmWorld(const SwarmWorld&) = delete;
    SwarmWorld& operator=(const SwarmWorld&) = delete;

    std::size_t size() const { return m_poses.size(); }
    const std::vector<Pose>& poses() const { return m_poses; }
    const SwarmWorldDef& def() const { return m_def; }

    // Advances dt seconds (> 0) with one command per robot.
    void step(std::span<const UnicycleCommand> commands, double dt);

    // Replaces the robots (keeps the arena), e.g. when the swarm is edited.
    void reset(std::span<const Pose> poses);

private:
    struct Impl;
    SwarmWorldDef m_def;
    std::unique_ptr<Impl> m_impl;
    std::vector<Pose> m_poses;
};

}  // namespace swarmpaint::robots
