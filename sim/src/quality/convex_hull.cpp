#include "quality/convex_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <limits>
#include <memory>

namespace gw::sim {

Hull convexHull(const Eigen::MatrixXd &points, bool wantVertices)
{
    Hull hull;
    const int dim = static_cast<int>(points.rows());
    const int count = static_cast<int>(points.cols());
    if (count <= dim)
        return hull;
    std::vector<coordT> coordinates(points.data(), points.data() + points.size()); // column-major: one point each
    qhT context;
    qhT *qh = &context;
    // qhull reports degenerate inputs on its error stream; they are an answer here, not noise.
    std::unique_ptr<FILE, int (*)(FILE *)> quiet(std::fopen("/dev/null", "w"), &std::fclose);
    qh_zero(qh, quiet.get());
    char options[] = "qhull Qt";
    const int status = qh_new_qhull(qh, dim, count, coordinates.data(), False, options, nullptr, quiet.get());
    if (status == 0) {
        hull.valid = true;
        hull.minOffset = std::numeric_limits<double>::infinity();
        facetT *facet;
        FORALLfacets
        {
            hull.minOffset = std::min(hull.minOffset, -facet->offset);
        }
        qh_getarea(qh, qh->facet_list);
        hull.volume = qh->totvol;
        if (wantVertices) {
            vertexT *vertex;
            FORALLvertices
            {
                hull.vertices.push_back(qh_pointid(qh, vertex->point));
            }
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    return hull;
}

} // namespace gw::sim
