#include "physics/distance.h"

#include "physics/bullet_convert.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

namespace gw::sim {

static ClosestPoints convexPair(
    const btConvexShape &a, const btTransform &ta, const btConvexShape &b, const btTransform &tb)
{
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa;
    btGjkPairDetector gjk(&a, &b, &simplex, &epa);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = ta;
    input.m_transformB = tb;
    input.m_maximumDistanceSquared = BT_LARGE_FLOAT;
    btPointCollector result;
    gjk.getClosestPoints(input, result, nullptr);
    ClosestPoints out;
    if (!result.m_hasResult)
        return out;
    out.distance = result.m_distance;
    out.normalOnB = fromBullet(result.m_normalOnBInWorld);
    out.onB = fromBullet(result.m_pointInWorld);
    out.onA = out.onB + out.distance * out.normalOnB;
    return out;
}

ClosestPoints closestPoints(
    const btCollisionShape &a, const btTransform &ta, const btCollisionShape &b, const btTransform &tb)
{
    if (a.isCompound()) {
        const auto &compound = static_cast<const btCompoundShape &>(a);
        ClosestPoints best;
        for (int i = 0; i < compound.getNumChildShapes(); ++i) {
            const ClosestPoints c
                = closestPoints(*compound.getChildShape(i), ta * compound.getChildTransform(i), b, tb);
            if (c.distance < best.distance)
                best = c;
        }
        return best;
    }
    if (b.isCompound()) {
        const auto &compound = static_cast<const btCompoundShape &>(b);
        ClosestPoints best;
        for (int i = 0; i < compound.getNumChildShapes(); ++i) {
            const ClosestPoints c
                = closestPoints(a, ta, *compound.getChildShape(i), tb * compound.getChildTransform(i));
            if (c.distance < best.distance)
                best = c;
        }
        return best;
    }
    if (!a.isConvex() || !b.isConvex())
        return {};
    return convexPair(static_cast<const btConvexShape &>(a), ta, static_cast<const btConvexShape &>(b), tb);
}

} // namespace gw::sim
