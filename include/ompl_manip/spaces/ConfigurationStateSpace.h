/* ompl_manip — an ompl::base::StateSpace over a model::ConfigurationSpace.
 *
 * A state is the contiguous configuration vector q (nq doubles): revolute,
 * prismatic, SO(2), planar and SO(3)/SE(3) joints in one space, with the
 * Lie-group distance, interpolation and sampling of ConfigurationSpace. The
 * manifold dimension reported to OMPL is nv.
 */
#ifndef OMPL_MANIP_SPACES_CONFIGURATION_STATE_SPACE_
#define OMPL_MANIP_SPACES_CONFIGURATION_STATE_SPACE_

#include "ompl_manip/model/ConfigurationSpace.h"

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <Eigen/Core>

namespace ompl_manip
{
    namespace spaces
    {
        OMPL_CLASS_FORWARD(ConfigurationStateSpace);
        using ConfigurationSpaceConstPtr = std::shared_ptr<const model::ConfigurationSpace>;

        /** \brief Uniform, uniform-near and Gaussian sampling through ConfigurationSpace. */
        class ConfigurationStateSampler : public ompl::base::StateSampler
        {
        public:
            explicit ConfigurationStateSampler(const ompl::base::StateSpace *space);
            void sampleUniform(ompl::base::State *state) override;
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;
            /** \brief Seed this sampler's generator (reproducible runs of planners in several threads). */
            void setLocalSeed(std::uint_fast32_t seed)
            {
                rng_.setLocalSeed(seed);
            }

        private:
            const model::ConfigurationSpace &cs_;
            Eigen::VectorXd v_;
        };

        class ConfigurationStateSpace : public ompl::base::StateSpace
        {
        public:
            /** \brief A configuration q: nq() contiguous doubles. */
            class StateType : public ompl::base::State
            {
            public:
                double *values{nullptr};
            };

            using Map = Eigen::Map<Eigen::VectorXd>;
            using ConstMap = Eigen::Map<const Eigen::VectorXd>;

            explicit ConfigurationStateSpace(ConfigurationSpaceConstPtr space);
            ~ConfigurationStateSpace() override = default;

            const model::ConfigurationSpace &configurationSpace() const
            {
                return *space_;
            }
            const ConfigurationSpaceConstPtr &configurationSpacePtr() const
            {
                return space_;
            }

            /** \brief The configuration of a state, as an Eigen vector view. */
            Map configuration(ompl::base::State *state) const
            {
                return Map(state->as<StateType>()->values, space_->nq());
            }
            ConstMap configuration(const ompl::base::State *state) const
            {
                return ConstMap(state->as<StateType>()->values, space_->nq());
            }
            void setConfiguration(ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &q) const;

            unsigned int getDimension() const override;
            double getMaximumExtent() const override;
            double getMeasure() const override;
            void enforceBounds(ompl::base::State *state) const override;
            bool satisfiesBounds(const ompl::base::State *state) const override;
            void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;
            double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;
            unsigned int getSerializationLength() const override;
            void serialize(void *serialization, const ompl::base::State *state) const override;
            void deserialize(ompl::base::State *state, const void *serialization) const override;
            /** \brief Same configuration: distance below 1e-12 (a quaternion and its opposite are equal). */
            bool equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const override;
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;
            ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
            ompl::base::State *allocState() const override;
            void freeState(ompl::base::State *state) const override;
            double *getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const override;
            void printState(const ompl::base::State *state, std::ostream &out) const override;
            void printSettings(std::ostream &out) const override;
            void registerProjections() override;

        protected:
            /** \brief Give a newly allocated state its q (neutral configuration) / release it: for
                derived spaces whose state types extend StateType. */
            void allocValues(StateType *state) const;
            void freeValues(StateType *state) const;

            ConfigurationSpaceConstPtr space_;
        };
    }  // namespace spaces
}  // namespace ompl_manip

#endif
