/* ompl_manip — a scenario's world: its models loaded and checked against their documentation, the
 * collision scene, the graph factory, the start and goal configurations (tools/ScenarioWorld.h).
 */
#include "ompl_manip/tools/ScenarioWorld.h"

#include "ScenarioMessages.h"

#include "ompl_manip/collision/CollisionChecker.h"
#include "ompl_manip/constraints/Functions.h"
#include "ompl_manip/model/UrdfLoader.h"
#include "ompl_manip/planners/MRRT.h"
#include "ompl_manip/tools/ScenarioPlanners.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        using namespace detail;

        namespace
        {
            /** Tolerance of the checks on the start and goal configurations (the solver's ε). */
            constexpr double configurationTolerance = 1e-4;
            /** How far a pose may leave the plane of a planar root joint (m, and rotation matrix entries). */
            constexpr double planarTolerance = 1e-6;
        }  // namespace

        namespace
        {
            /** Errors of the world: file, key path, the key's line. */
            struct WorldErrors
            {
                const Scenario &s;

                ScenarioError operator()(const std::string &key, const std::string &what,
                                         const std::optional<std::string> &value = std::nullopt,
                                         const std::string &hint = "", const std::string &lineKey = "") const
                {
                    return ScenarioError(
                        formatError(s.file, key, what, value, hint, lineOf(s.lines, lineKey.empty() ? key : lineKey)));
                }
            };

            const ModelSpec *findModel(const Scenario &s, const std::string &name, std::size_t *index = nullptr)
            {
                for (std::size_t i = 0; i < s.models.size(); ++i)
                    if (s.models[i].name == name)
                    {
                        if (index)
                            *index = i;
                        return &s.models[i];
                    }
                return nullptr;
            }
        }  // namespace

        ScenarioWorld::ScenarioWorld(Scenario scenario) : scenario_(std::move(scenario))
        {
            // Key paths for messages when the scenario was not read from a file.
            if (scenario_.start.key.empty())
                scenario_.start.key = "start";
            for (std::size_t k = 0; k < scenario_.goals.size(); ++k)
                if (scenario_.goals[k].key.empty())
                    scenario_.goals[k].key = scenario_.goals.size() == 1 ? "goal" : "goal[" + std::to_string(k) + "]";
            for (std::size_t i = 0; i < scenario_.planners.size(); ++i)
                if (scenario_.planners[i].key.empty())
                    scenario_.planners[i].key = "planners[" + std::to_string(i) + "]";
            const Scenario &s = scenario_;
            // The planners' parameters first: building the probe planners draws from ompl::RNG's seed
            // generator, which the caller seeded.
            checkScenarioPlanners(s);
            const WorldErrors error{s};
            if (s.models.empty())
                throw error("models", "the scenario has no model");
            if (s.goals.empty())
                throw error("goal", "the scenario has no goal configuration");

            // Models, in order.
            model::DeviceBuilder builder;
            for (std::size_t i = 0; i < s.models.size(); ++i)
            {
                const ModelSpec &m = s.models[i];
                const std::string key = "models[" + std::to_string(i) + "]";
                model::RootJoint root;
                switch (m.rootJoint)
                {
                    case model::JointType::Fixed:
                        root = model::RootJoint::fixed(m.pose);
                        break;
                    case model::JointType::Planar:
                        root = model::RootJoint::planar(m.lower.head<2>(), m.upper.head<2>(), m.pose);
                        break;
                    case model::JointType::Floating:
                        root = model::RootJoint::floating(m.lower, m.upper, m.pose);
                        break;
                    default:
                        throw error(key + ".root_joint", "unsupported root joint", model::jointTypeName(m.rootJoint),
                                    "expected fixed, planar or floating");
                }
                try
                {
                    builder.addUrdfModel(m.name, m.urdf, root, m.lockedJoints);
                }
                catch (const std::exception &e)
                {
                    throw error(m.lockedJoints.empty() ? key + ".urdf" : key + ".urdf / " + key + ".locked_joints",
                                "cannot load the model", m.urdf, e.what());
                }
            }

            // Documentation: its gripper, handle and contact frames are part of the device.
            std::vector<affordance::Documentation> docs(s.models.size());
            for (std::size_t i = 0; i < s.models.size(); ++i)
            {
                const ModelSpec &m = s.models[i];
                if (m.documentation.empty())
                    continue;
                const std::string key = "models[" + std::to_string(i) + "].documentation";
                const std::string prefix = m.name + "/";
                std::set<std::string> links;
                for (const auto &link : builder.device().links())
                    if (link.model == m.name && link.name.compare(0, prefix.size(), prefix) == 0)
                        links.insert(link.name.substr(prefix.size()));
                try
                {
                    docs[i] = affordance::parseDocumentationFile(m.documentation, links, model::urdfRobotName(m.urdf));
                    affordance::addDocumentationFrames(builder, m.name, docs[i]);
                }
                catch (const std::exception &e)
                {
                    throw error(key, "invalid documentation", m.documentation, e.what());
                }
            }
            device_ = builder.build();

            // The collision step against the space it walks (OMPL: validity checking resolution =
            // step / extent, a fraction in (0, 1); PathWalker: a motion across the space within its
            // sample budget).
            {
                const double extent = device_->configurationSpace().maximumExtent();
                const std::string key = "graph.collision_step";
                const std::string hint = "the configuration space's maximum extent is " + number(extent) +
                                         ": the step must be below it and at least extent / " +
                                         number(ScenarioLimits::maxChecksPerExtent) + " = " +
                                         number(extent / ScenarioLimits::maxChecksPerExtent);
                if (!std::isfinite(extent) || !(extent > 0.0))
                    throw error("models", "the configuration space has no finite, positive extent", number(extent));
                if (!(s.collisionStep < extent))
                    throw error(key, "collision step not below the extent of the configuration space",
                                number(s.collisionStep), hint);
                if (!(s.collisionStep * ScenarioLimits::maxChecksPerExtent >= extent))
                    throw error(key, "collision step too small for the configuration space", number(s.collisionStep),
                                hint);
            }

            // The factory (it only looks the documentation's frames up), rules.
            factory_ = std::make_shared<affordance::GraphFactory>(device_);
            for (std::size_t i = 0; i < s.models.size(); ++i)
            {
                const ModelSpec &m = s.models[i];
                if (m.documentation.empty())
                    continue;
                try
                {
                    factory_->addDocumentation(m.name, docs[i]);
                }
                catch (const std::exception &e)
                {
                    throw error("models[" + std::to_string(i) + "].documentation", "invalid documentation",
                                m.documentation, e.what());
                }
            }
            factory_->setRules(s.rules);

            // Collision scene: the scenario's pairs, then the documentation's.
            try
            {
                collision_ = std::make_shared<collision::CollisionScene>(device_);
            }
            catch (const std::exception &e)
            {
                throw error("models", "cannot build the collision geometry", std::nullopt, e.what());
            }
            for (std::size_t k = 0; k < s.disabledCollisions.size(); ++k)
            {
                const std::string key = "disable_collisions[" + std::to_string(k) + "]";
                for (const std::string &link : {s.disabledCollisions[k].first, s.disabledCollisions[k].second})
                    if (device_->findLink(link) < 0)
                        throw error(key, "unknown link", link, "device links are named \"model/link\"");
                collision_->disableCollision(s.disabledCollisions[k].first, s.disabledCollisions[k].second);
            }
            for (std::size_t i = 0; i < s.models.size(); ++i)
                for (const auto &pair : docs[i].disabledCollisions)
                {
                    const std::string a = s.models[i].name + "/" + pair.first, b = s.models[i].name + "/" + pair.second;
                    if (device_->findLink(a) < 0 || device_->findLink(b) < 0)
                        throw error("models[" + std::to_string(i) + "].documentation",
                                    "disable_collisions names an unknown link", device_->findLink(a) < 0 ? a : b);
                    collision_->disableCollision(a, b);
                }

            // MRRT's transition weights name transitions of its planner's graph.
            for (const PlannerSpec &p : s.planners)
            {
                auto weights = p.parameters.find("transition_weights");
                if (p.type != "MRRT" || weights == p.parameters.end())
                    continue;
                const std::string key = p.key + ".parameters.transition_weights";
                const graph::ConstraintGraphPtr &g = graph(p.graph);
                try
                {
                    planners::MRRT::parseTransitionWeights(weights->second, "planner '" + p.name + "'", g.get());
                }
                catch (const std::exception &e)
                {
                    std::vector<std::string> names;
                    for (std::size_t t = 0; t < g->transitionCount(); ++t)
                        names.push_back(g->transition(static_cast<int>(t)).name);
                    std::string list = join(names);
                    if (list.size() > 400)
                        list = list.substr(0, 397) + "...";
                    throw error(key, "planner '" + p.name + "' (MRRT) rejects the value of 'transition_weights'",
                                weights->second,
                                std::string(e.what()) + " (the transitions of its graph '" +
                                    affordance::guidanceName(p.graph) + "': " + list + ")");
                }
            }

            // Start and goals, against the graph of the first planner's guidance, and collisions. A goal
            // that leaves joints free is a region.
            start_ = configurationOf(s.start);
            checkConfiguration(start_, s.start, false);
            for (const auto &goal : s.goals)
                if (leavesJointsFree(goal))
                {
                    goalRegions_.push_back(regionOf(goal));
                    checkRegion(goalRegions_.back(), goal);
                }
                else
                {
                    goals_.push_back(configurationOf(goal));
                    checkConfiguration(goals_.back(), goal, true);
                }
        }

        bool ScenarioWorld::leavesJointsFree(const ConfigurationSpec &spec) const
        {
            for (const auto &joint : device_->joints())
            {
                if (joint.nq == 0 || spec.joints.count(joint.name))
                    continue;
                if (spec.objects.count(joint.model) && joint.name == joint.model + "/root_joint")
                    continue;
                return true;
            }
            return false;
        }

        graph::GoalRegionDefinition ScenarioWorld::regionOf(const ConfigurationSpec &spec) const
        {
            const WorldErrors error{scenario_};
            graph::GoalRegionDefinition region;
            region.name = spec.key;
            region.reference = configurationOf(spec, &start_);  // the free joints keep the start's values
            std::vector<std::pair<std::string, std::string>> grasps;
            for (const auto &kv : spec.objects)
                if (!kv.second.grasp.empty())
                {
                    grasps.push_back(splitGrasp(kv.second.grasp));
                    if (grasps.back().second.compare(0, kv.first.size() + 1, kv.first + "/") != 0)
                        throw error(spec.key + ".objects." + kv.first + ".grasp",
                                    "the handle is not one of object '" + kv.first + "'", grasps.back().second);
                }
            try
            {
                region.state = factory_->stateName(grasps, spec.stanceGiven ? spec.stance : factory_->stanceContacts());
            }
            catch (const std::invalid_argument &e)
            {
                throw error(spec.stanceGiven ? spec.key + ".stance" : spec.key + ".objects",
                            "the grasps and stance name no state of the graph", std::nullopt, e.what());
            }
            // Locks: the joints the goal gives, the roots of the objects it places.
            auto lock = [&](int j) {
                const model::Joint &joint = device_->joints()[static_cast<std::size_t>(j)];
                const std::size_t k = region.locks.add(std::make_shared<constraints::Constraint>(
                    std::make_shared<constraints::LockedJoint>(joint.name + " | " + spec.key, device_, j)));
                region.locks.setRightHandSide(k, region.reference.segment(joint.iq, joint.nq));
                for (int i = 0; i < joint.nq; ++i)
                    region.fixed.push_back(joint.iq + i);
            };
            for (const auto &kv : spec.joints)
                lock(device_->findJoint(kv.first));
            for (const auto &kv : spec.objects)
                if (kv.second.pose)
                    lock(device_->findJoint(kv.first + "/root_joint"));
            return region;
        }

        void ScenarioWorld::checkRegion(const graph::GoalRegionDefinition &region, const ConfigurationSpec &spec)
        {
            const Scenario &s = scenario_;
            const WorldErrors error{s};
            const affordance::Guidance guidance =
                s.planners.empty() ? affordance::Guidance::Waypoints : s.planners.front().graph;
            const graph::ConstraintGraphPtr g = graph(guidance);
            const auto &q = region.reference;
            constraints::FunctionWorkspace ws;
            ompl::RNG rng;
            rng.setLocalSeed(s.seed);

            // Every placed object on a contact surface (its pose is locked: nothing else can fix it).
            for (const auto &kv : spec.objects)
            {
                if (!kv.second.pose || !kv.second.grasp.empty() || !factory_->placeable(kv.first))
                    continue;
                const affordance::PlacementConstraints pc = factory_->placementConstraints(kv.first, s.placementMargin);
                Eigen::VectorXd e(pc.placement->size());
                pc.placement->error(q, pc.placement->defaultRightHandSide(), ws, e, nullptr);
                if (e.norm() > configurationTolerance)
                    throw error(spec.key + ".objects." + kv.first, "pose \"" + poseText(*kv.second.pose) +
                                                                      "\" is off every contact surface (placement error " +
                                                                      number(e.norm()) + ")");
            }

            // Every object the goal moves within reach of an allowed grasp: a configuration within the
            // joint limits that holds it at its goal pose (the other objects where the goal puts them).
            for (const auto &kv : spec.objects)
            {
                if (!kv.second.pose || !kv.second.grasp.empty() || factory_->standing(kv.first))
                    continue;  // held at its pose (the region's own sample below shows whether it can
                               // be), or a robot that walks there on its own feet
                const int rj = device_->findJoint(kv.first + "/root_joint");
                const model::Joint &root = device_->joints()[static_cast<std::size_t>(rj)];
                if ((start_.segment(root.iq, root.nq) - q.segment(root.iq, root.nq)).norm() <= configurationTolerance)
                    continue;  // not moved
                std::vector<std::string> tried;
                bool reached = false;
                for (const auto &gripper : factory_->grippers())
                {
                    for (const auto &handle : factory_->handles())
                    {
                        if (handle.compare(0, kv.first.size() + 1, kv.first + "/") != 0 ||
                            !factory_->allowed(gripper, handle))
                            continue;
                        graph::GoalRegionDefinition hold;
                        hold.name = spec.key + ".objects." + kv.first;
                        try
                        {
                            hold.state = factory_->stateName({{gripper, handle}});
                        }
                        catch (const std::invalid_argument &)
                        {
                            continue;
                        }
                        if (g->findState(hold.state) < 0)
                            continue;
                        tried.push_back(gripper + " > " + handle);
                        hold.reference = q;
                        hold.fixed = region.fixed;
                        for (std::size_t i = 0; i < region.locks.size(); ++i)
                        {
                            const auto *lj = dynamic_cast<const constraints::LockedJoint *>(
                                region.locks.constraint(i)->function().get());
                            if (lj && lj->joint() == rj)
                            {
                                const std::size_t k = hold.locks.add(region.locks.constraint(i));
                                hold.locks.setRightHandSide(k, region.locks.rightHandSide(i));
                            }
                        }
                        graph::GoalRegionSampler sampler(g, hold);
                        Eigen::VectorXd x(q.size());
                        for (unsigned int a = 0; a < ScenarioLimits::reachAttempts && !reached; ++a)
                            reached = sampler.attempt(rng, x);
                        if (reached)
                            break;
                    }
                    if (reached)
                        break;
                }
                if (!reached)
                    throw error(spec.key + ".objects." + kv.first,
                                "pose \"" + poseText(*kv.second.pose) + "\" is out of reach of every allowed grasp",
                                std::nullopt,
                                tried.empty() ? "the rules allow no grasp of '" + kv.first + "'"
                                              : "no configuration within the joint limits holds it in " +
                                                    std::to_string(ScenarioLimits::reachAttempts) +
                                                    " attempts for each of " + join(tried));
            }

            // A collision-free configuration of the region.
            graph::GoalRegionSampler sampler(g, region);
            collision::CollisionChecker checker(collision_);
            collision::CollisionReport report, first;
            Eigen::VectorXd x(q.size());
            unsigned int projected = 0;
            for (unsigned int a = 0; a < ScenarioLimits::goalSampleAttempts; ++a)
            {
                if (!sampler.attempt(rng, x))
                    continue;
                if (checker.isValid(x, &report))
                    return;
                if (projected++ == 0)
                    first = report;
            }
            throw error(spec.key, "no configuration of the goal (state \"" + region.state + "\", the free joints drawn) found in " +
                                      std::to_string(ScenarioLimits::goalSampleAttempts) + " attempts",
                        std::nullopt,
                        projected == 0 ? "no attempt reached the goal's constraints"
                                       : std::to_string(projected) + " reached them, all in collision (first: \"" +
                                             first.firstLink + "\" and \"" + first.secondLink + "\")");
        }

        Eigen::VectorXd ScenarioWorld::configurationOf(const ConfigurationSpec &spec, const Eigen::VectorXd *base) const
        {
            const Scenario &s = scenario_;
            const WorldErrors error{s};
            const std::string &key = spec.key;
            const auto &space = device_->configurationSpace();
            for (const auto &kv : spec.joints)
            {
                const int j = device_->findJoint(kv.first);
                if (j < 0)
                    throw error(key + ".joints", "unknown joint", kv.first, "", key + ".joints." + kv.first);
                const model::Joint &joint = device_->joints()[static_cast<std::size_t>(j)];
                const std::string jkey = key + ".joints." + kv.first;
                switch (joint.type)
                {
                    case model::JointType::Revolute:
                    case model::JointType::Prismatic:
                    {
                        const auto &c = space.component(static_cast<std::size_t>(joint.component));
                        if (kv.second < c.lower[0] || kv.second > c.upper[0])
                            throw error(jkey, "value outside the joint's bounds [" + number(c.lower[0]) + ", " +
                                                  number(c.upper[0]) + "]",
                                        number(kv.second));
                        break;
                    }
                    case model::JointType::Continuous:
                        break;
                    default:
                        throw error(jkey, std::string("the joint is ") + model::jointTypeName(joint.type) +
                                              " and takes no single value",
                                    kv.first, "give the object's pose under " + key + ".objects");
                }
            }
            Eigen::VectorXd q = device_->configuration(spec.joints);
            if (base)
            {
                // The base's values, but for the joints listed (one coordinate each, checked above).
                const Eigen::VectorXd given = q;
                q = *base;
                for (const auto &kv : spec.joints)
                {
                    const model::Joint &joint = device_->joints()[static_cast<std::size_t>(device_->findJoint(kv.first))];
                    q.segment(joint.iq, joint.nq) = given.segment(joint.iq, joint.nq);
                }
            }

            // Objects with a pose first, then grasps (which may depend on them).
            for (int pass = 0; pass < 2; ++pass)
                for (const auto &kv : spec.objects)
                {
                    const std::string okey = key + ".objects." + kv.first;
                    const ModelSpec *m = findModel(s, kv.first);
                    if (!m)
                        throw error(key + ".objects", "unknown object", kv.first, "", okey);
                    if (m->rootJoint == model::JointType::Fixed)
                        throw error(okey, "the model has a fixed root joint: its pose is the model's pose", kv.first,
                                    "give it root_joint: floating or planar");
                    const ObjectPlacement &placement = kv.second;
                    if (pass == 0 && placement.pose)
                        setRootPose(q, *m, *placement.pose, okey);
                    if (pass == 0 || placement.pose)
                        continue;

                    const std::string gkey = okey + ".grasp";
                    const auto gh = splitGrasp(placement.grasp);
                    const auto &grippers = factory_->grippers();
                    const auto &handles = factory_->handles();
                    if (std::find(grippers.begin(), grippers.end(), gh.first) == grippers.end())
                        throw error(gkey, "unknown gripper", gh.first,
                                    grippers.empty() ? "no documentation declares a gripper" : "grippers: " + join(grippers));
                    if (std::find(handles.begin(), handles.end(), gh.second) == handles.end())
                        throw error(gkey, "unknown handle", gh.second,
                                    handles.empty() ? "no documentation declares a handle" : "handles: " + join(handles));
                    const std::string prefix = kv.first + "/";
                    if (gh.second.compare(0, prefix.size(), prefix) != 0)
                        throw error(gkey, "the handle is not one of object '" + kv.first + "'", gh.second);
                    if (gh.first.compare(0, prefix.size(), prefix) == 0)
                        throw error(gkey, "the gripper belongs to the object it would grasp", gh.first);
                    if (!factory_->allowed(gh.first, gh.second))
                        throw error(gkey, "the rules forbid this grasp", placement.grasp);
                    const int gf = device_->findFrame(gh.first), hf = device_->findFrame(gh.second);
                    const int rj = device_->findJoint(kv.first + "/root_joint");
                    if (gf < 0 || hf < 0 || rj < 0)
                        throw error(gkey, "the device has no frame for the grasp", placement.grasp);
                    model::DeviceData data(*device_);
                    device_->forwardKinematics(q, data);
                    const int rootLink = device_->joints()[static_cast<std::size_t>(rj)].childLink;
                    // The handle in the object's root link: exact whatever the object's inner joints
                    // (they do not move when the root does).
                    const model::Transform handleInRoot =
                        data.linkPoses[static_cast<std::size_t>(rootLink)].inverse() * data.framePoses[static_cast<std::size_t>(hf)];
                    const model::Transform root = data.framePoses[static_cast<std::size_t>(gf)] * handleInRoot.inverse();
                    setRootPose(q, *m, root, gkey);
                }
            return q;
        }

        void ScenarioWorld::setRootPose(Eigen::VectorXd &q, const ModelSpec &m, const model::Transform &pose,
                                        const std::string &key) const
        {
            const WorldErrors error{scenario_};
            const int j = device_->findJoint(m.name + "/root_joint");
            if (j < 0)
                throw error(key, "the model has no root joint", m.name);
            const model::Joint &joint = device_->joints()[static_cast<std::size_t>(j)];
            const model::Transform local = joint.origin.inverse() * pose;
            const auto &c = device_->configurationSpace().component(static_cast<std::size_t>(joint.component));
            const int iq = joint.iq;
            if (joint.type == model::JointType::Floating)
            {
                for (int k = 0; k < 3; ++k)
                    if (local.p[k] < c.lower[k] || local.p[k] > c.upper[k])
                        throw error(key, "pose outside the bounds of the root joint of '" + m.name + "' (lower " +
                                             vectorText(c.lower) + ", upper " + vectorText(c.upper) +
                                             " in the joint frame)",
                                    poseText(pose));
                Eigen::Quaterniond quat(local.R);
                quat.normalize();
                if (quat.w() < 0.0)
                    quat.coeffs() = -quat.coeffs();
                q.segment<3>(iq) = local.p;
                q.segment<4>(iq + 3) = quat.coeffs();
            }
            else if (joint.type == model::JointType::Planar)
            {
                if (std::abs(local.p.z()) > planarTolerance || std::abs(local.R(2, 2) - 1.0) > planarTolerance)
                    throw error(key, "pose not reachable by the planar root joint of '" + m.name +
                                         "' (it must lie in the joint frame's z = 0 plane, turned about its z axis)",
                                poseText(pose));
                for (int k = 0; k < 2; ++k)
                    if (local.p[k] < c.lower[k] || local.p[k] > c.upper[k])
                        throw error(key, "pose outside the bounds of the root joint of '" + m.name + "' (lower " +
                                             vectorText(c.lower) + ", upper " + vectorText(c.upper) +
                                             " in the joint frame)",
                                    poseText(pose));
                const double theta = std::atan2(local.R(1, 0), local.R(0, 0));
                q[iq] = local.p.x();
                q[iq + 1] = local.p.y();
                q[iq + 2] = std::cos(theta);
                q[iq + 3] = std::sin(theta);
            }
            else
                throw error(key, "the model has a fixed root joint", m.name);
        }

        void ScenarioWorld::checkConfiguration(const Eigen::VectorXd &q, const ConfigurationSpec &spec, bool isGoal)
        {
            const Scenario &s = scenario_;
            const WorldErrors error{s};
            const std::string &key = spec.key;
            const std::string what = isGoal ? "goal" : "start";
            const affordance::Guidance guidance =
                s.planners.empty() ? affordance::Guidance::Waypoints : s.planners.front().graph;
            const graph::ConstraintGraphPtr g = graph(guidance);

            constraints::FunctionWorkspace ws;
            if (g->stateOf(q, ws, configurationTolerance) < 0)
            {
                // Why: the objects off every contact surface (those not held by a grasp), the grasps not exact.
                // The diagnosis itself must not throw anything but the error it reports.
                auto violation = [&](const constraints::ConstraintPtr &c) -> double {
                    if (!c)
                        return 0.0;
                    try
                    {
                        Eigen::VectorXd e(c->size());
                        c->error(q, c->defaultRightHandSide(), ws, e, nullptr);
                        return e.norm();
                    }
                    catch (const std::exception &)
                    {
                        return 0.0;
                    }
                };
                std::vector<std::string> reasons;
                for (const auto &object : factory_->objects())
                {
                    auto it = spec.objects.find(object);
                    if (it != spec.objects.end() && !it->second.pose)
                    {
                        const auto gh = splitGrasp(it->second.grasp);
                        affordance::GraspConstraints gc;
                        try
                        {
                            gc = factory_->graspConstraints(gh.first, gh.second);
                        }
                        catch (const std::exception &)
                        {
                        }
                        const double e = violation(gc.grasp);
                        if (e > configurationTolerance)
                            reasons.push_back("grasp '" + it->second.grasp + "' is not satisfied (error " + number(e) + ")");
                        continue;
                    }
                    affordance::PlacementConstraints pc;
                    try
                    {
                        if (factory_->placeable(object))
                            pc = factory_->placementConstraints(object, s.placementMargin);
                    }
                    catch (const std::exception &)
                    {
                    }
                    const double e = violation(pc.placement);
                    if (e <= configurationTolerance)
                        continue;
                    const std::string okey = key + ".objects." + object;
                    const bool posed = it != spec.objects.end();
                    if (isGoal && posed)
                        throw error(okey, "pose \"" + poseText(*it->second.pose) +
                                              "\" is off every contact surface (placement error " + number(e) + ")");
                    const int line = lineOf(s.lines, okey);
                    reasons.push_back("object '" + object + "' is off every contact surface (placement error " + number(e) +
                                      (!posed      ? std::string(", its pose is not given")
                                       : line > 0 ? ", " + okey + " at line " + std::to_string(line)
                                                  : ", " + okey) +
                                      ")");
                }
                if (!factory_->stanceContacts().empty())
                    reasons.push_back("or a standing robot is not on its contacts (" +
                                      join(factory_->stanceContacts(), ", ") + ") at the placement margin (" +
                                      number(s.placementMargin) + " m), or not statically stable by graph.stability (" +
                                      affordance::stabilityCriterionName(s.stability) + ")");
                throw error(key, what + " satisfies no state of the graph", std::nullopt,
                            reasons.empty() ? "every object is placed or held; check the rules" : join(reasons, "; "));
            }

            collision::CollisionChecker checker(collision_);
            collision::CollisionReport report;
            if (!checker.isValid(q, &report))
            {
                if (report.inCollision)
                    throw error(key, what + " is in collision: \"" + report.firstLink + "\" and \"" + report.secondLink +
                                         "\" collide");
                throw error(key, what + " is not valid", std::nullopt, report.message);
            }
        }

        const graph::ConstraintGraphPtr &ScenarioWorld::graph(affordance::Guidance guidance)
        {
            auto it = graphs_.find(guidance);
            if (it != graphs_.end())
                return it->second;
            affordance::GraphFactoryOptions options;
            options.guidance = guidance;
            options.crossedFoliation = scenario_.crossedFoliation;
            options.placementMargin = scenario_.placementMargin;
            options.stability = scenario_.stability;
            graph::ConstraintGraphPtr g;
            try
            {
                g = factory_->build(options);
            }
            catch (const std::exception &e)
            {
                throw WorldErrors{scenario_}("graph", std::string("cannot build the constraint graph"),
                                             std::string(affordance::guidanceName(guidance)), e.what());
            }
            return graphs_.emplace(guidance, std::move(g)).first->second;
        }

        ManipulationProblem ScenarioWorld::problem(affordance::Guidance guidance)
        {
            ManipulationProblem p;
            p.name = scenario_.name;
            p.device = device_;
            p.collision = collision_;
            p.graph = graph(guidance);
            p.start = start_;
            p.goals = goals_;
            p.goalRegions = goalRegions_;
            p.collisionStep = scenario_.collisionStep;
            p.projectorSettings.maxPointsPerUnitLength = scenario_.maxPointsPerUnitLength;
            return p;
        }
    }  // namespace tools
}  // namespace ompl_manip
