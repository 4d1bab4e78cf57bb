/* ompl_manip tests — convex hulls in the plane, for support-polygon checks computed independently
 * of the library (the stability tests and the humanoid model's tests). Header-only, Eigen only. */
#ifndef OMPL_MANIP_TESTS_SUPPORT_PLANAR_HULL_
#define OMPL_MANIP_TESTS_SUPPORT_PLANAR_HULL_

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace ompl_manip_tests
{
    /** Convex hull (counter-clockwise) of points in the plane, Andrew's monotone chain. */
    inline std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p)
    {
        std::sort(p.begin(), p.end(), [](const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
            return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
        });
        auto cross = [](const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
            return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
        };
        std::vector<Eigen::Vector2d> h(2 * p.size());
        std::size_t k = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
                --k;
            h[k++] = p[i];
        }
        for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;)
        {
            while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0)
                --k;
            h[k++] = p[i];
        }
        h.resize(k - 1);
        return h;
    }

    /** Signed distance of a point to the nearest edge of a counter-clockwise convex polygon:
        positive inside, negative outside. */
    inline double insideMargin(const std::vector<Eigen::Vector2d> &hull, const Eigen::Vector2d &x)
    {
        double margin = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < hull.size(); ++i)
        {
            const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()], e = (b - a).normalized();
            margin = std::min(margin, e.x() * (x - a).y() - e.y() * (x - a).x());
        }
        return margin;
    }
}  // namespace ompl_manip_tests

#endif
