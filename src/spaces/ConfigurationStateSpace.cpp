#include "ompl_manip/spaces/ConfigurationStateSpace.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <cstring>

namespace ompl_manip
{
    namespace spaces
    {
        namespace
        {
            constexpr double pi = boost::math::constants::pi<double>();

            /* Default projection: the first (at most 3) velocity coordinates of q ⊖ neutral. */
            class TangentProjection : public ompl::base::ProjectionEvaluator
            {
            public:
                explicit TangentProjection(const ConfigurationStateSpace *space)
                  : ompl::base::ProjectionEvaluator(space)
                  , space_(space)
                  , neutral_(space->configurationSpace().neutral())
                  , dim_(std::min(3, space->configurationSpace().nv()))
                {
                }
                unsigned int getDimension() const override
                {
                    return dim_;
                }
                void defaultCellSizes() override
                {
                    cellSizes_.assign(dim_, 0.1);
                }
                void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
                {
                    Eigen::VectorXd v(space_->configurationSpace().nv());
                    space_->configurationSpace().difference(neutral_, space_->configuration(state), v);
                    projection = v.head(dim_);
                }

            private:
                const ConfigurationStateSpace *space_;
                Eigen::VectorXd neutral_;
                unsigned int dim_;
            };
        }  // namespace

        ConfigurationStateSampler::ConfigurationStateSampler(const ompl::base::StateSpace *space)
          : ompl::base::StateSampler(space)
          , cs_(space->as<ConfigurationStateSpace>()->configurationSpace())
          , v_(cs_.nv())
        {
        }

        void ConfigurationStateSampler::sampleUniform(ompl::base::State *state)
        {
            cs_.sampleUniform(rng_, space_->as<ConfigurationStateSpace>()->configuration(state));
        }

        void ConfigurationStateSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                                                          double distance)
        {
            const auto *space = space_->as<ConfigurationStateSpace>();
            for (int i = 0; i < v_.size(); ++i)
                v_[i] = rng_.uniformReal(-distance, distance);
            auto q = space->configuration(state);
            cs_.integrate(space->configuration(near), v_, q);
            cs_.enforceBounds(q);
        }

        void ConfigurationStateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean,
                                                       double stdDev)
        {
            const auto *space = space_->as<ConfigurationStateSpace>();
            for (int i = 0; i < v_.size(); ++i)
                v_[i] = rng_.gaussian(0.0, stdDev);
            auto q = space->configuration(state);
            cs_.integrate(space->configuration(mean), v_, q);
            cs_.enforceBounds(q);
        }

        ConfigurationStateSpace::ConfigurationStateSpace(ConfigurationSpaceConstPtr space) : space_(std::move(space))
        {
            if (!space_ || space_->nq() == 0)
                throw ompl::Exception("ConfigurationStateSpace: empty configuration space");
            setName("Configuration" + getName());
        }

        void ConfigurationStateSpace::setConfiguration(ompl::base::State *state,
                                                       const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            if (q.size() != space_->nq())
                throw ompl::Exception("ConfigurationStateSpace::setConfiguration: expected " +
                                      std::to_string(space_->nq()) + " values, got " + std::to_string(q.size()));
            configuration(state) = q;
        }

        unsigned int ConfigurationStateSpace::getDimension() const
        {
            return static_cast<unsigned int>(space_->nv());
        }

        double ConfigurationStateSpace::getMaximumExtent() const
        {
            return space_->maximumExtent();
        }

        double ConfigurationStateSpace::getMeasure() const
        {
            double m = 1.0;
            for (const auto &c : space_->components())
            {
                for (int i = 0; i < c.lower.size(); ++i)
                    m *= c.upper[i] - c.lower[i];
                if (c.type == model::ComponentType::SO2 || c.type == model::ComponentType::Planar)
                    m *= 2.0 * pi;
                if (c.type == model::ComponentType::SO3 || c.type == model::ComponentType::SE3)
                    m *= pi * pi;  // the measure OMPL's SO3StateSpace reports
            }
            return m;
        }

        void ConfigurationStateSpace::enforceBounds(ompl::base::State *state) const
        {
            space_->enforceBounds(configuration(state));
        }

        bool ConfigurationStateSpace::satisfiesBounds(const ompl::base::State *state) const
        {
            return space_->satisfiesBounds(configuration(state), 1e-9);
        }

        void ConfigurationStateSpace::copyState(ompl::base::State *destination, const ompl::base::State *source) const
        {
            std::memcpy(destination->as<StateType>()->values, source->as<StateType>()->values,
                        sizeof(double) * space_->nq());
        }

        double ConfigurationStateSpace::distance(const ompl::base::State *state1, const ompl::base::State *state2) const
        {
            return space_->distance(configuration(state1), configuration(state2));
        }

        unsigned int ConfigurationStateSpace::getSerializationLength() const
        {
            return sizeof(double) * space_->nq();
        }

        void ConfigurationStateSpace::serialize(void *serialization, const ompl::base::State *state) const
        {
            // Not getSerializationLength(): derived spaces append their own fields after q.
            std::memcpy(serialization, state->as<StateType>()->values, sizeof(double) * space_->nq());
        }

        void ConfigurationStateSpace::deserialize(ompl::base::State *state, const void *serialization) const
        {
            std::memcpy(state->as<StateType>()->values, serialization, sizeof(double) * space_->nq());
        }

        bool ConfigurationStateSpace::equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const
        {
            return space_->distance(configuration(state1), configuration(state2)) < 1e-12;
        }

        void ConfigurationStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                                  ompl::base::State *state) const
        {
            space_->interpolate(configuration(from), configuration(to), t, configuration(state));
        }

        ompl::base::StateSamplerPtr ConfigurationStateSpace::allocDefaultStateSampler() const
        {
            return std::make_shared<ConfigurationStateSampler>(this);
        }

        void ConfigurationStateSpace::allocValues(StateType *state) const
        {
            state->values = new double[space_->nq()];
            space_->neutral(Map(state->values, space_->nq()));
        }

        void ConfigurationStateSpace::freeValues(StateType *state) const
        {
            delete[] state->values;
            state->values = nullptr;
        }

        ompl::base::State *ConfigurationStateSpace::allocState() const
        {
            auto *state = new StateType();
            allocValues(state);
            return state;
        }

        void ConfigurationStateSpace::freeState(ompl::base::State *state) const
        {
            auto *s = static_cast<StateType *>(state);
            freeValues(s);
            delete s;
        }

        double *ConfigurationStateSpace::getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const
        {
            return index < static_cast<unsigned int>(space_->nq()) ? state->as<StateType>()->values + index : nullptr;
        }

        void ConfigurationStateSpace::printState(const ompl::base::State *state, std::ostream &out) const
        {
            out << "Configuration [" << configuration(state).transpose() << "]" << std::endl;
        }

        void ConfigurationStateSpace::printSettings(std::ostream &out) const
        {
            out << "Configuration state space '" << getName() << "': nq = " << space_->nq() << ", nv = " << space_->nv()
                << std::endl;
            for (const auto &c : space_->components())
            {
                out << "  " << c.name << ": " << model::componentTypeName(c.type);
                if (c.lower.size() > 0)
                    out << " bounds [" << c.lower.transpose() << "] .. [" << c.upper.transpose() << "]";
                out << std::endl;
            }
        }

        void ConfigurationStateSpace::registerProjections()
        {
            registerDefaultProjection(std::make_shared<TangentProjection>(this));
        }
    }  // namespace spaces
}  // namespace ompl_manip
