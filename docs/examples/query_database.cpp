// A robot program's first use of a Graspwright database (docs/library.md): open it, describe an
// object's mesh, ask for the k nearest entries and print the best one's grasp as a robot executes
// it: the wrist in the object's frame, the closed joints, the finger path and the contact forces.
//
//   query_database DB OBJECT [K]
//
// DB is a database folder (or .gwdb.xml), OBJECT a mesh, a URDF or an object description.
#include <model/bodies/object.h>
#include <model/core/errors.h>
#include <model/database/database.h>
#include <model/kinematics/pose.h>
#include <model/matching/descriptor.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

void printPose(const char *what, const Eigen::Isometry3d &pose)
{
    const Eigen::Vector3d xyz = pose.translation(), rpy = gw::model::rpyFromRotation(pose.linear());
    std::printf("%s xyz %.4f %.4f %.4f m, rpy %.4f %.4f %.4f rad\n", what, xyz.x(), xyz.y(), xyz.z(), rpy.x(), rpy.y(),
        rpy.z());
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: query_database DB OBJECT [K]\n");
        return 2;
    }
    try {
        const gw::model::Database db = gw::model::Database::open(argv[1]);
        const gw::model::GraspObject object = gw::model::loadObject(argv[2]);
        const std::vector<float> descriptor
            = gw::model::describeObject(object, gw::model::descriptorMethod(db.options().descriptor));
        gw::model::QueryOptions options;
        options.k = argc > 3 ? std::atoi(argv[3]) : 5;
        const gw::model::QueryResult result = db.query(descriptor, options);
        std::printf("database %s for hand %s: %zu entries\n", db.name().c_str(), db.handName().c_str(), db.size());
        for (const gw::model::QueryHit &hit : result.hits)
            std::printf(
                "  %-16s distance %.4f, %zu grasps\n", hit.entry.name.c_str(), hit.distance, hit.entry.grasps.size());
        for (const gw::model::QueryHit &hit : result.hits) {
            if (hit.entry.grasps.empty())
                continue;
            const gw::model::Grasp &grasp = hit.entry.grasps.front();
            std::printf("best grasp: '%s' of %s (%s, %s)\n", grasp.name.c_str(), hit.entry.name.c_str(),
                grasp.type.c_str(), grasp.provenance.method.c_str());
            printPose("wrist", grasp.wrist);
            for (const auto &[joint, value] : grasp.joints)
                std::printf("joint %s %.4f\n", joint.c_str(), value);
            for (const gw::model::GraspWaypoint &w : grasp.path)
                std::printf("waypoint %s at %.2f s, %zu joints\n", w.phase.c_str(), w.time, w.joints.size());
            for (const gw::model::GraspContact &c : grasp.contacts)
                std::printf("contact %s at %.4f %.4f %.4f, %.2f N\n", c.finger.c_str(), c.point.x(), c.point.y(),
                    c.point.z(), c.force);
            if (grasp.validation)
                std::printf("validation: %s %s\n", grasp.validation->passed ? "passed" : "failed",
                    grasp.validation->reason.c_str());
            return 0;
        }
        std::printf("no entry near it has a grasp\n");
        return 1;
    } catch (const std::exception &e) { // LoadError and SaveError say FILE:LINE:COLUMN: sentence
        std::fprintf(stderr, "query_database: %s\n", e.what());
        return 1;
    }
}
