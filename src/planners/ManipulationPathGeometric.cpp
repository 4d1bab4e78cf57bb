#include "ompl_manip/planners/ManipulationPathGeometric.h"

#include <stdexcept>

namespace ompl_manip
{
    namespace planners
    {
        ManipulationPathGeometric::ManipulationPathGeometric(const ompl::base::SpaceInformationPtr &si,
                                                             const ManipulationPath &path, double step)
          : ompl::geometric::PathGeometric(si), manipulation_(std::make_shared<const ManipulationPath>(path)), step_(step)
        {
            if (!si || si->getStateSpace() != path.space())
                throw std::invalid_argument("ManipulationPathGeometric: the space information is not on the "
                                            "manipulation path's GraphStateSpace");
            made_ = step > 0.0 ? path.densify(step) : path.interpolationPoints();
            path.appendStates(made_, *this);
        }

        bool ManipulationPathGeometric::matchesSegments() const
        {
            if (getStateCount() != made_.size())
                return false;
            const graph::GraphStateSpace &space = *manipulation_->space();
            for (std::size_t i = 0; i < made_.size(); ++i)
            {
                const auto q = space.configuration(getState(i));
                const Eigen::VectorXd &m = made_[i].q;
                if (q.size() != m.size())
                    return false;
                for (Eigen::Index k = 0; k < m.size(); ++k)
                    if (!(q[k] == m[k]))
                        return false;
            }
            return true;
        }
    }  // namespace planners
}  // namespace ompl_manip
