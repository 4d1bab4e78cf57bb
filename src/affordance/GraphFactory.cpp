#include "ompl_manip/affordance/GraphFactory.h"

#include <algorithm>
#include <functional>
// GCC 12's libstdc++ <regex> trips -Wmaybe-uninitialized in its own std::function moves (a known
// false positive under optimization and the sanitizers); silence it for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <regex>
#pragma GCC diagnostic pop
#include <set>
#include <stdexcept>

namespace ompl_manip
{
    namespace affordance
    {
        const char *guidanceName(Guidance guidance)
        {
            switch (guidance)
            {
                case Guidance::None:
                    return "none";
                case Guidance::States:
                    return "states";
                case Guidance::Waypoints:
                    return "waypoint";
            }
            return "?";
        }

        Guidance guidanceFromName(const std::string &name)
        {
            if (name == "none" || name == "A")
                return Guidance::None;
            if (name == "states" || name == "B")
                return Guidance::States;
            if (name == "waypoint" || name == "waypoints" || name == "C")
                return Guidance::Waypoints;
            throw std::invalid_argument("guidance \"" + name + "\" is not one of none, states, waypoint");
        }

        const char *stabilityCriterionName(StabilityCriterion criterion)
        {
            switch (criterion)
            {
                case StabilityCriterion::None:
                    return "none";
                case StabilityCriterion::CenterOfMass:
                    return "com";
                case StabilityCriterion::StaticEquilibrium:
                    return "static_equilibrium";
            }
            return "?";
        }

        StabilityCriterion stabilityCriterionFromName(const std::string &name)
        {
            if (name == "none")
                return StabilityCriterion::None;
            if (name == "com")
                return StabilityCriterion::CenterOfMass;
            if (name == "static_equilibrium")
                return StabilityCriterion::StaticEquilibrium;
            throw std::invalid_argument("stability criterion \"" + name + "\" is not one of none, com, static_equilibrium");
        }

        namespace
        {
            using constraints::ConstraintConstPtr;
            using constraints::ConstraintSet;
            using ConstraintList = std::vector<ConstraintConstPtr>;

            ConstraintSet setOf(const ConstraintList &list, const ConstraintList &levelOne = {})
            {
                ConstraintSet s;
                for (const auto &c : list)
                    s.add(c, 0);
                for (const auto &c : levelOne)
                    s.add(c, 1);
                return s;
            }

            ConstraintList join(std::initializer_list<const ConstraintList *> lists)
            {
                ConstraintList out;
                for (const ConstraintList *l : lists)
                    for (const auto &c : *l)
                        if (c && std::find(out.begin(), out.end(), c) == out.end())
                            out.push_back(c);
                return out;
            }

            ConstraintList without(const ConstraintList &list, const ConstraintList &removed)
            {
                ConstraintList out;
                for (const auto &c : list)
                    if (std::find(removed.begin(), removed.end(), c) == removed.end())
                        out.push_back(c);
                return out;
            }

            bool regexMatch(const std::string &pattern, const std::string &name)
            {
                return std::regex_match(name, std::regex(pattern, std::regex::ECMAScript));
            }
        }  // namespace

        GraphFactory::GraphFactory(model::DeviceConstPtr device) : device_(std::move(device))
        {
            if (!device_)
                throw std::invalid_argument("GraphFactory: null device");
        }

        void GraphFactory::addDocumentation(const std::string &modelName, const Documentation &doc)
        {
            if (documentation_.count(modelName))
            {
                const std::string file = doc.file.empty() ? "<documentation of '" + modelName + "'>" : doc.file;
                throw DocumentationError(file + ": model '" + modelName + "' already has a documentation (" +
                                         documentation_.at(modelName).file + ")");
            }
            // Only look-ups: the frames were added while building the device.
            DocumentationFrames frames = documentationFrames(*device_, modelName, doc);
            for (std::size_t i = 0; i < doc.grippers.size(); ++i)
            {
                const std::string name = modelName + "/" + doc.grippers[i].name;
                grippers_.push_back({name, modelName, frames.grippers[i], doc.grippers[i].clearance});
                gripperNames_.push_back(name);
            }
            for (std::size_t i = 0; i < doc.handles.size(); ++i)
            {
                const Handle &h = doc.handles[i];
                const std::string name = modelName + "/" + h.name;
                handles_.push_back({name, modelName, frames.handles[i], h.clearance, h.type});
                handleNames_.push_back(name);
            }
            if (hasFreeRoot(modelName) && doc.handles.empty() && !doc.contacts.empty())
            {
                // A standing robot: its contacts are where it touches the environment, not supports.
                for (std::size_t i = 0; i < doc.contacts.size(); ++i)
                    stance_.push_back({modelName + "/" + doc.contacts[i].name, modelName, frames.contacts[i],
                                       contactPoints(*device_, modelName, doc.contacts[i])});
            }
            else
            {
                auto &polygons = contacts_[modelName];
                polygons.insert(polygons.end(), frames.contacts.begin(), frames.contacts.end());
            }
            documentation_[modelName] = doc;
        }

        void GraphFactory::addRule(const Rule &rule)
        {
            for (const std::string *p : {&rule.gripper, &rule.handle})
            {
                try
                {
                    std::regex r(*p, std::regex::ECMAScript);
                }
                catch (const std::regex_error &e)
                {
                    throw std::invalid_argument("GraphFactory: rule pattern \"" + *p +
                                                "\" is not a regular expression: " + e.what());
                }
            }
            rules_.push_back(rule);
        }

        void GraphFactory::setRules(std::vector<Rule> rules)
        {
            rules_.clear();
            for (const auto &r : rules)
                addRule(r);
        }

        std::vector<std::string> GraphFactory::objects() const
        {
            std::vector<std::string> out;
            for (const auto &h : handles_)
                if (std::find(out.begin(), out.end(), h.model) == out.end())
                    out.push_back(h.model);
            return out;
        }

        bool GraphFactory::allowed(const std::string &gripper, const std::string &handle) const
        {
            const auto g = std::find_if(grippers_.begin(), grippers_.end(),
                                        [&](const GripperEntry &e) { return e.name == gripper; });
            const auto h = std::find_if(handles_.begin(), handles_.end(),
                                        [&](const HandleEntry &e) { return e.name == handle; });
            if (g == grippers_.end() || h == handles_.end() || g->model == h->model)
                return false;
            for (const auto &r : rules_)
                if (regexMatch(r.gripper, gripper) && regexMatch(r.handle, handle))
                    return r.allow;
            return true;
        }

        const Documentation &GraphFactory::documentation(const std::string &model) const
        {
            const auto it = documentation_.find(model);
            if (it == documentation_.end())
                throw std::invalid_argument("GraphFactory: no documentation for model '" + model + "'");
            return it->second;
        }

        std::string GraphFactory::stateName(const std::vector<std::pair<std::string, std::string>> &grasps) const
        {
            std::vector<const std::pair<std::string, std::string> *> byGripper(grippers_.size(), nullptr);
            std::set<std::string> handles;
            for (const auto &gh : grasps)
            {
                const auto g = std::find_if(grippers_.begin(), grippers_.end(),
                                            [&](const GripperEntry &e) { return e.name == gh.first; });
                if (g == grippers_.end())
                    throw std::invalid_argument("GraphFactory: unknown gripper \"" + gh.first + "\"");
                if (std::find(handleNames_.begin(), handleNames_.end(), gh.second) == handleNames_.end())
                    throw std::invalid_argument("GraphFactory: unknown handle \"" + gh.second + "\"");
                auto &slot = byGripper[static_cast<std::size_t>(g - grippers_.begin())];
                if (slot)
                    throw std::invalid_argument("GraphFactory: gripper \"" + gh.first + "\" holds two handles (\"" +
                                                slot->second + "\" and \"" + gh.second + "\")");
                if (!handles.insert(gh.second).second)
                    throw std::invalid_argument("GraphFactory: handle \"" + gh.second + "\" is held by two grippers");
                if (!allowed(gh.first, gh.second))
                    throw std::invalid_argument("GraphFactory: the rules forbid the grasp \"" + gh.first + " > " +
                                                gh.second + "\"");
                slot = &gh;
            }
            std::string name;
            for (const auto *gh : byGripper)
                if (gh)
                    name += (name.empty() ? "" : ", ") + gh->first + " > " + gh->second;
            return name.empty() ? "free" : name;
        }

        bool GraphFactory::standing(const std::string &modelName) const
        {
            for (const auto &c : stance_)
                if (c.model == modelName)
                    return true;
            return false;
        }

        std::vector<std::string> GraphFactory::stanceContacts() const
        {
            std::vector<std::string> out;
            for (const auto &c : stance_)
                out.push_back(c.name);
            return out;
        }

        constraints::ConstraintPtr GraphFactory::stabilityConstraint(const std::vector<std::string> &contacts,
                                                                     StabilityCriterion criterion) const
        {
            if (contacts.empty())
                throw std::invalid_argument("GraphFactory::stabilityConstraint: no contact");
            std::vector<const StanceEntry *> entries;
            for (const auto &name : contacts)
            {
                const auto it = std::find_if(stance_.begin(), stance_.end(), [&](const StanceEntry &e) { return e.name == name; });
                if (it == stance_.end())
                    throw std::invalid_argument("GraphFactory: \"" + name + "\" is not a contact of a standing robot");
                if (!entries.empty() && it->model != entries.front()->model)
                    throw std::invalid_argument("GraphFactory: contacts \"" + entries.front()->name + "\" and \"" + name +
                                                "\" are on two robots");
                entries.push_back(&*it);
            }
            const std::string robot = entries.front()->model;
            const int root = device_->joints()[static_cast<std::size_t>(device_->jointIndex(robot + "/root_joint"))].childLink;
            std::string label;
            std::vector<stability::ContactPoint> points;
            for (const StanceEntry *e : entries)
            {
                label += (label.empty() ? "" : ", ") + e->name;
                points.insert(points.end(), e->points.begin(), e->points.end());
            }
            switch (criterion)
            {
                case StabilityCriterion::None:
                    return nullptr;
                case StabilityCriterion::CenterOfMass:
                    if (entries.size() == 2)
                        return std::make_shared<constraints::Constraint>(
                            std::make_shared<stability::ComAboveLine>("com above line | " + label, device_, root,
                                                                      entries[0]->points, entries[1]->points),
                            std::vector<bool>{}, stability::comAboveLineComparisons());
                    return std::make_shared<constraints::Constraint>(
                        std::make_shared<stability::ComAboveCenter>("com above centre | " + label, device_, root, points));
                case StabilityCriterion::StaticEquilibrium:
                    return std::make_shared<constraints::Constraint>(
                        std::make_shared<stability::StaticEquilibrium>("static equilibrium | " + label, device_, root, points));
            }
            return nullptr;
        }

        std::string GraphFactory::stateName(const std::vector<std::pair<std::string, std::string>> &grasps,
                                            const std::vector<std::string> &stance) const
        {
            const std::string base = stateName(grasps);
            if (stance_.empty())
            {
                if (!stance.empty())
                    throw std::invalid_argument("GraphFactory: a stance (\"" + stance.front() +
                                                "\", ...) is given but no model stands on contacts");
                return base;
            }
            std::vector<bool> in(stance_.size(), false);
            for (const auto &name : stance)
            {
                const auto it = std::find_if(stance_.begin(), stance_.end(), [&](const StanceEntry &e) { return e.name == name; });
                if (it == stance_.end())
                    throw std::invalid_argument("GraphFactory: unknown stance contact \"" + name + "\"");
                auto k = static_cast<std::size_t>(it - stance_.begin());
                if (in[k])
                    throw std::invalid_argument("GraphFactory: stance contact \"" + name + "\" is given twice");
                in[k] = true;
            }
            std::string contacts;
            std::set<std::string> standingModels, touching;
            for (std::size_t k = 0; k < stance_.size(); ++k)
            {
                standingModels.insert(stance_[k].model);
                if (in[k])
                {
                    contacts += (contacts.empty() ? "" : ", ") + stance_[k].name;
                    touching.insert(stance_[k].model);
                }
            }
            for (const auto &m : standingModels)
                if (!touching.count(m))
                    throw std::invalid_argument("GraphFactory: the stance gives no contact of the standing robot '" + m + "'");
            return base + " @ " + contacts;
        }

        bool GraphFactory::hasFreeRoot(const std::string &modelName) const
        {
            const int j = device_->findJoint(modelName + "/root_joint");
            if (j < 0)
                return false;
            const auto type = device_->joints()[static_cast<std::size_t>(j)].type;
            return type == model::JointType::Floating || type == model::JointType::Planar;
        }

        bool GraphFactory::placeable(const std::string &object) const
        {
            return hasFreeRoot(object) && !standing(object);
        }

        GraspConstraints GraphFactory::graspConstraints(const std::string &gripper, const std::string &handle) const
        {
            const auto g = std::find_if(grippers_.begin(), grippers_.end(),
                                        [&](const GripperEntry &e) { return e.name == gripper; });
            if (g == grippers_.end())
                throw std::invalid_argument("GraphFactory: unknown gripper \"" + gripper + "\"");
            const auto h = std::find_if(handles_.begin(), handles_.end(),
                                        [&](const HandleEntry &e) { return e.name == handle; });
            if (h == handles_.end())
                throw std::invalid_argument("GraphFactory: unknown handle \"" + handle + "\"");
            return makeGraspConstraints(device_, gripper + " > " + handle, g->frame, h->frame, h->type,
                                        g->clearance + h->clearance);
        }

        PlacementConstraints GraphFactory::placementConstraints(const std::string &object, double margin) const
        {
            if (!placeable(object))
                return {};
            const auto own = contacts_.find(object);
            if (own == contacts_.end() || own->second.empty())
                throw std::invalid_argument("GraphFactory: object '" + object +
                                            "' has a free root joint but no contact surface to be placed on");
            std::vector<ContactPolygon> supports;
            for (const auto &m : contacts_)
                if (m.first != object)
                    supports.insert(supports.end(), m.second.begin(), m.second.end());
            if (supports.empty())
                throw std::invalid_argument("GraphFactory: object '" + object +
                                            "' has no support: no other model documents a contact surface");
            return makePlacementConstraints(device_, object, own->second, supports, margin);
        }

        namespace
        {
            /** What an object contributes when nobody holds it. */
            struct ObjectInfo
            {
                std::string name;
                bool placeable{false};
                PlacementConstraints placement;
                ConstraintList lockedJoints;  ///< articulations held still
                ConstraintList validation() const
                {
                    return placement.placement ? ConstraintList{placement.placement} : ConstraintList{};
                }
                ConstraintList parametrization() const
                {
                    ConstraintList l;
                    if (placement.parametrization)
                        l.push_back(placement.parametrization);
                    l.insert(l.end(), lockedJoints.begin(), lockedJoints.end());
                    return l;
                }
            };

            struct StateInfo
            {
                std::string name;
                std::vector<int> handleOf;  ///< per gripper: the handle it holds, -1 if none
                std::vector<bool> stance;   ///< per stance contact: whether it touches
                int grasps{0};
                int contacts{0};
                ConstraintList validation, parametrization;
                ConstraintList stability;  ///< at level 1, below the contacts (Sec. 2.3.2)
                bool waypoint{false};
            };

            struct TransitionInfo
            {
                std::string name, origin, destination, state;
                ConstraintList parametrization;
                double weight{1.0};
            };
        }  // namespace

        graph::ConstraintGraphPtr GraphFactory::build(const GraphFactoryOptions &options,
                                                      std::vector<std::string> *creationOrder) const
        {
            if (!(options.placementMargin >= 0.0))
                throw std::invalid_argument("GraphFactory: placement margin " + std::to_string(options.placementMargin) +
                                            " is not >= 0");
            const std::size_t nG = grippers_.size(), nH = handles_.size();

            // Objects (models with handles).
            std::map<std::string, ObjectInfo> objectInfo;
            for (const auto &name : objects())
            {
                ObjectInfo o;
                o.name = name;
                o.placeable = placeable(name);
                if (o.placeable)
                    o.placement = placementConstraints(name, options.placementMargin);
                const int root = device_->findJoint(name + "/root_joint");
                for (std::size_t j = 0; j < device_->joints().size(); ++j)
                {
                    const auto &joint = device_->joints()[j];
                    if (joint.model == name && joint.nq > 0 && static_cast<int>(j) != root)
                        o.lockedJoints.push_back(std::make_shared<constraints::Constraint>(
                            std::make_shared<constraints::LockedJoint>(joint.name + " | locked", device_,
                                                                       static_cast<int>(j))));
                }
                objectInfo[name] = o;
            }

            // One set of grasp constraints per allowed pair, shared by every state and transition.
            std::map<std::pair<std::size_t, std::size_t>, GraspConstraints> grasp;
            for (std::size_t g = 0; g < nG; ++g)
                for (std::size_t h = 0; h < nH; ++h)
                    if (allowed(grippers_[g].name, handles_[h].name))
                        grasp[{g, h}] = graspConstraints(grippers_[g].name, handles_[h].name);
            auto pairName = [&](std::size_t g, std::size_t h) { return grippers_[g].name + " > " + handles_[h].name; };

            // Stance contacts: each placed on the environment's surfaces (the models with a fixed root).
            const std::size_t nC = stance_.size();
            if (nC > 16)
                throw std::invalid_argument("GraphFactory: " + std::to_string(nC) +
                                            " stance contacts; at most 16 (the stances are every subset)");
            std::vector<PlacementConstraints> stancePlacement(nC);
            std::vector<std::string> robots;
            std::vector<std::size_t> robotOf(nC);
            if (nC > 0)
            {
                std::vector<ContactPolygon> ground;
                for (const auto &m : contacts_)
                    if (!placeable(m.first))
                        ground.insert(ground.end(), m.second.begin(), m.second.end());
                for (std::size_t c = 0; c < nC; ++c)
                {
                    if (ground.empty())
                        throw std::invalid_argument("GraphFactory: standing robot '" + stance_[c].model +
                                                    "' has nothing to stand on: no model with a fixed root documents a "
                                                    "contact surface");
                    stancePlacement[c] = makePlacementConstraints(device_, stance_[c].name, {stance_[c].polygon}, ground,
                                                                  options.placementMargin);
                    auto r = std::find(robots.begin(), robots.end(), stance_[c].model);
                    if (r == robots.end())
                        r = robots.insert(robots.end(), stance_[c].model);
                    robotOf[c] = static_cast<std::size_t>(r - robots.begin());
                }
            }
            // Every subset of the stance contacts with at least one contact per standing robot (the
            // single empty stance without standing robots), by decreasing number of contacts.
            std::vector<std::vector<bool>> stances;
            for (unsigned long mask = 0; mask < (1ul << nC); ++mask)
            {
                std::vector<bool> in(nC, false);
                std::vector<bool> touches(robots.size(), false);
                for (std::size_t c = 0; c < nC; ++c)
                    if (mask & (1ul << c))
                    {
                        in[c] = true;
                        touches[robotOf[c]] = true;
                    }
                if (std::find(touches.begin(), touches.end(), false) == touches.end())
                    stances.push_back(in);
            }
            std::stable_sort(stances.begin(), stances.end(), [](const std::vector<bool> &a, const std::vector<bool> &b) {
                return std::count(a.begin(), a.end(), true) > std::count(b.begin(), b.end(), true);
            });
            // One stability constraint per robot and set of touching contacts, shared.
            std::map<std::vector<bool>, ConstraintList> stabilityOf;
            auto stabilityList = [&](const std::vector<bool> &in) {
                auto it = stabilityOf.find(in);
                if (it != stabilityOf.end())
                    return it->second;
                ConstraintList list;
                for (std::size_t r = 0; r < robots.size(); ++r)
                {
                    std::vector<std::string> names;
                    for (std::size_t c = 0; c < nC; ++c)
                        if (in[c] && robotOf[c] == r)
                            names.push_back(stance_[c].name);
                    if (auto k = stabilityConstraint(names, options.stability))
                        list.push_back(k);
                }
                stabilityOf[in] = list;
                return list;
            };
            auto stanceSuffix = [&](const std::vector<bool> &in) {
                if (nC == 0)
                    return std::string();
                std::string out;
                for (std::size_t c = 0; c < nC; ++c)
                    if (in[c])
                        out += (out.empty() ? "" : ", ") + stance_[c].name;
                return " @ " + out;
            };

            // Alg. 4.1: every allowed injective mapping, by increasing number of grasps.
            std::vector<StateInfo> states;
            std::map<std::pair<std::vector<int>, std::vector<bool>>, std::size_t> stateIndex;
            auto makeState = [&](const std::vector<int> &handleOf, const std::vector<bool> &stance) {  // Alg. 4.2
                StateInfo s;
                s.handleOf = handleOf;
                s.stance = stance;
                std::set<std::string> held;
                for (std::size_t g = 0; g < nG; ++g)
                    if (handleOf[g] >= 0)
                    {
                        const auto h = static_cast<std::size_t>(handleOf[g]);
                        s.name += (s.grasps ? ", " : "") + pairName(g, h);
                        ++s.grasps;
                        held.insert(handles_[h].model);
                        const auto &gc = grasp.at({g, h});
                        s.validation.push_back(gc.grasp);
                        if (gc.parametrization)
                            s.parametrization.push_back(gc.parametrization);
                    }
                if (s.grasps == 0)
                    s.name = "free";
                s.name += stanceSuffix(stance);
                for (const auto &o : objectInfo)
                    if (!held.count(o.first))
                    {
                        const ConstraintList v = o.second.validation(), p = o.second.parametrization();
                        s.validation.insert(s.validation.end(), v.begin(), v.end());
                        s.parametrization.insert(s.parametrization.end(), p.begin(), p.end());
                    }
                for (std::size_t c = 0; c < nC; ++c)
                    if (stance[c])
                    {
                        ++s.contacts;
                        s.validation.push_back(stancePlacement[c].placement);
                        s.parametrization.push_back(stancePlacement[c].parametrization);
                    }
                if (nC > 0)
                    s.stability = stabilityList(stance);
                stateIndex[{handleOf, stance}] = states.size();
                states.push_back(std::move(s));
            };
            for (std::size_t k = 0; k <= std::min(nG, nH); ++k)
            {
                // Subsets of k grippers in lexicographic order, then injective mappings to handles.
                std::vector<bool> pick(nG, false);
                std::fill(pick.begin(), pick.begin() + static_cast<long>(k), true);
                do
                {
                    std::vector<std::size_t> chosen;
                    for (std::size_t g = 0; g < nG; ++g)
                        if (pick[g])
                            chosen.push_back(g);
                    std::vector<int> handleOf(nG, -1);
                    std::vector<bool> used(nH, false);
                    // Depth-first over the chosen grippers.
                    std::function<void(std::size_t)> assign = [&](std::size_t i) {
                        if (i == chosen.size())
                        {
                            for (const auto &stance : stances)
                                makeState(handleOf, stance);
                            return;
                        }
                        const std::size_t g = chosen[i];
                        for (std::size_t h = 0; h < nH; ++h)
                            if (!used[h] && grasp.count({g, h}))
                            {
                                used[h] = true;
                                handleOf[g] = static_cast<int>(h);
                                assign(i + 1);
                                handleOf[g] = -1;
                                used[h] = false;
                            }
                    };
                    assign(0);
                } while (std::prev_permutation(pick.begin(), pick.end()));
            }
            if (creationOrder)
            {
                creationOrder->clear();
                for (const auto &s : states)
                    creationOrder->push_back(s.name);
            }

            // Transitions (Alg. 4.3, 4.4), collected by name and added once the states are.
            std::vector<TransitionInfo> transitions, foliations;
            std::vector<std::pair<std::string, std::pair<std::string, std::string>>> crossed;  // name, (base, crossing)
            std::vector<std::pair<std::string, std::vector<std::string>>> waypoints;             // name, chain
            std::vector<StateInfo> waypointStates;
            const bool asStates = options.guidance == Guidance::States;
            auto loopName = [](const StateInfo &s) { return "loop | " + s.name; };
            for (const auto &s : states)
                transitions.push_back({loopName(s), s.name, s.name, s.name, s.parametrization, options.loopWeight});

            for (const auto &s1 : states)
                for (std::size_t g = 0; g < nG; ++g)
                {
                    if (s1.handleOf[g] < 0)
                        continue;
                    std::vector<int> f0 = s1.handleOf;
                    f0[g] = -1;
                    const auto it0 = stateIndex.find({f0, s1.stance});
                    if (it0 == stateIndex.end())
                        continue;  // the smaller mapping is forbidden by the rules
                    const StateInfo &s0 = states[it0->second];
                    const auto h = static_cast<std::size_t>(s1.handleOf[g]);
                    const std::string pair = pairName(g, h);
                    const std::string release = grippers_[g].name + " < " + handles_[h].name;
                    const std::string context = s0.grasps || nC > 0 ? " : " + s0.name : "";
                    const std::string forward = pair + context, backward = release + context;
                    const double w = options.transitionWeight;
                    const GraspConstraints &gc = grasp.at({g, h});
                    const ObjectInfo &object = objectInfo.at(handles_[h].model);
                    bool heldBefore = false;
                    for (std::size_t g2 = 0; g2 < nG; ++g2)
                        heldBefore = heldBefore || (s0.handleOf[g2] >= 0 &&
                                                    handles_[static_cast<std::size_t>(s0.handleOf[g2])].model == object.name);
                    const ConstraintList placeParam = heldBefore ? ConstraintList{} : object.parametrization();
                    const ConstraintList graspParam =
                        gc.parametrization ? ConstraintList{gc.parametrization} : ConstraintList{};
                    // Crossed foliations (Sec. 3.2.3) of this pair only: a grasp crosses the foliation of
                    // how h sits in g (graspParam, over S1), a release that of where the object rests
                    // (placeParam, over S0) — not the whole loop of S1 or S0, whose leaf also fixes
                    // every other object: with several objects, a component could then only meet a
                    // leaf on which all of them already are where the other component has them. A
                    // copy is made only where that foliation is not trivial and the first step's own
                    // leaf does not already fix it (then the crossing could only meet its own leaf).
                    const std::string graspFoliation = "foliation | grasp " + pair + " | " + s1.name;
                    const std::string placeFoliation = "foliation | placement " + object.name + " | " + s0.name;
                    auto crossing = [&](const ConstraintList &cross, const ConstraintList &own) {
                        return options.crossedFoliation && !cross.empty() && !without(cross, own).empty();
                    };
                    auto addFoliation = [&](const std::string &name, const std::string &state, const ConstraintList &p) {
                        for (const auto &f : foliations)
                            if (f.name == name)
                                return;
                        foliations.push_back({name, state, state, state, p, 0.0});
                    };

                    if (options.guidance == Guidance::None)
                    {
                        transitions.push_back({forward, s0.name, s1.name, s0.name, s0.parametrization, w});
                        transitions.push_back({backward, s1.name, s0.name, s1.name, s1.parametrization, w});
                        if (crossing(graspParam, s0.parametrization))
                        {
                            addFoliation(graspFoliation, s1.name, graspParam);
                            crossed.push_back({forward + " (cf)", {forward, graspFoliation}});
                        }
                        if (crossing(placeParam, s1.parametrization))
                        {
                            addFoliation(placeFoliation, s0.name, placeParam);
                            crossed.push_back({backward + " (cf)", {backward, placeFoliation}});
                        }
                        continue;
                    }

                    // Way-point states of Table 4.1 and transitions of Table 4.2.
                    const bool placementSteps = object.placeable && !heldBefore;
                    const ConstraintList place = heldBefore ? ConstraintList{} : object.validation();
                    const ConstraintList subValidation = without(s0.validation, place);
                    const ConstraintList subParam = without(s0.parametrization, placeParam);
                    const ConstraintList pregraspList{gc.pregrasp}, graspList{gc.grasp};

                    auto addWaypointState = [&](const std::string &suffix, ConstraintList validation) {
                        StateInfo w;
                        w.name = pair + " | " + suffix + context;
                        w.grasps = s0.grasps + (suffix == "pregrasp" ? 0 : 1);
                        w.contacts = s0.contacts;
                        w.validation = std::move(validation);
                        w.stability = s0.stability;  // the same stance as S0 and S1
                        w.waypoint = !asStates;
                        waypointStates.push_back(w);
                        return w.name;
                    };
                    // Step i → j of Table 4.2, named after the way-point transition it belongs to.
                    auto add = [&](const std::string &suffix, const std::string &from, const std::string &to,
                                   const std::string &in, const ConstraintList &param) {
                        const bool grasping = suffix == "01" || suffix == "12" || suffix == "23" || suffix == "34";
                        const std::string name = (grasping ? pair : release) + " | " + suffix + context;
                        transitions.push_back({name, from, to, in, param, w});
                        return name;
                    };
                    const ConstraintList allParam = join({&graspParam, &placeParam, &subParam});
                    std::vector<std::string> chain0, chain1;
                    std::string first0, first1;  // the steps that get crossed-foliation copies
                    if (placementSteps)
                    {
                        const ConstraintList preplace{object.placement.preplacement};
                        const std::string w1 = addWaypointState("pregrasp", join({&subValidation, &pregraspList, &place}));
                        const std::string w2 = addWaypointState("intersec", join({&subValidation, &graspList, &place}));
                        const std::string w3 = addWaypointState("preplace", join({&subValidation, &graspList, &preplace}));
                        chain0 = {add("01", s0.name, w1, s0.name, s0.parametrization),
                                  add("12", w1, w2, s0.name, allParam), add("23", w2, w3, s1.name, allParam),
                                  add("34", w3, s1.name, s1.name, s1.parametrization)};
                        chain1 = {add("43", s1.name, w3, s1.name, s1.parametrization),
                                  add("32", w3, w2, s1.name, allParam), add("21", w2, w1, s0.name, allParam),
                                  add("10", w1, s0.name, s0.name, s0.parametrization)};
                    }
                    else
                    {
                        const std::string w1 = addWaypointState("pregrasp", join({&s0.validation, &pregraspList}));
                        const ConstraintList param = join({&graspParam, &s0.parametrization});
                        chain0 = {add("01", s0.name, w1, s0.name, s0.parametrization),
                                  add("12", w1, s1.name, s0.name, param)};
                        chain1 = {add("21", s1.name, w1, s0.name, param),
                                  add("10", w1, s0.name, s0.name, s0.parametrization)};
                    }
                    first0 = chain0.front();
                    first1 = chain1.front();
                    // The first steps' own leaves: "01" on S0's; "43" on S1's, or "21" on the grasp's and S0's.
                    const bool crossS1 = crossing(graspParam, s0.parametrization);
                    const bool crossS0 =
                        crossing(placeParam, placementSteps ? s1.parametrization : join({&graspParam, &s0.parametrization}));
                    std::vector<std::string> cross0 = chain0, cross1 = chain1;
                    if (crossS1)
                    {
                        addFoliation(graspFoliation, s1.name, graspParam);
                        cross0.front() = first0 + " (cf)";
                        crossed.push_back({cross0.front(), {first0, graspFoliation}});
                    }
                    if (crossS0)
                    {
                        addFoliation(placeFoliation, s0.name, placeParam);
                        cross1.front() = first1 + " (cf)";
                        crossed.push_back({cross1.front(), {first1, placeFoliation}});
                    }
                    if (!asStates)
                    {
                        waypoints.push_back({forward, chain0});
                        waypoints.push_back({backward, chain1});
                        if (crossS1)
                            waypoints.push_back({forward + " (cf)", cross0});
                        if (crossS0)
                            waypoints.push_back({backward + " (cf)", cross1});
                    }
                }

            // Stance transitions: lift a contact c from S1 to S0 = S1 minus c, land it back (same grasps).
            for (const auto &s1 : states)
                for (std::size_t c = 0; c < nC; ++c)
                {
                    if (!s1.stance[c])
                        continue;
                    std::vector<bool> in0 = s1.stance;
                    in0[c] = false;
                    const auto it0 = stateIndex.find({s1.handleOf, in0});
                    if (it0 == stateIndex.end())
                        continue;  // c is its robot's last contact
                    const StateInfo &s0 = states[it0->second];
                    const std::string contact = stance_[c].name, context = " : " + s0.name;
                    const std::string lift = contact + " lift" + context, land = contact + " land" + context;
                    const double w = options.transitionWeight;
                    const ConstraintList where{stancePlacement[c].parametrization};
                    const std::string foliation = "foliation | stance " + contact + " | " + s1.name;
                    const bool cross = options.crossedFoliation && !without(where, s0.parametrization).empty();
                    auto addFoliation = [&]() {
                        for (const auto &f : foliations)
                            if (f.name == foliation)
                                return;
                        foliations.push_back({foliation, s1.name, s1.name, s1.name, where, 0.0});
                    };
                    if (options.guidance == Guidance::None)
                    {
                        transitions.push_back({lift, s1.name, s0.name, s1.name, s1.parametrization, w});
                        transitions.push_back({land, s0.name, s1.name, s0.name, s0.parametrization, w});
                        if (cross)
                        {
                            addFoliation();
                            crossed.push_back({land + " (cf)", {land, foliation}});
                        }
                        continue;
                    }
                    // Way-points: both contacts down and stable on S0's; c at its pre-placement distance.
                    StateInfo intersec, presupport;
                    intersec.name = contact + " | intersec" + context;
                    intersec.handleOf = s1.handleOf;
                    intersec.grasps = s1.grasps;
                    intersec.contacts = s1.contacts;
                    intersec.validation = s1.validation;
                    intersec.stability = s0.stability;
                    intersec.waypoint = !asStates;
                    presupport.name = contact + " | presupport" + context;
                    presupport.handleOf = s0.handleOf;
                    presupport.grasps = s0.grasps;
                    presupport.contacts = s0.contacts;
                    presupport.validation = s0.validation;
                    presupport.validation.push_back(stancePlacement[c].preplacement);
                    presupport.stability = s0.stability;
                    presupport.waypoint = !asStates;
                    waypointStates.push_back(intersec);
                    waypointStates.push_back(presupport);
                    const ConstraintList kept = join({&s0.parametrization, &where});
                    auto step = [&](const std::string &base, const std::string &suffix, const std::string &from,
                                    const std::string &to, const std::string &in, const ConstraintList &param) {
                        const std::string name = contact + " " + base + " | " + suffix + context;
                        transitions.push_back({name, from, to, in, param, w});
                        return name;
                    };
                    const std::vector<std::string> up = {
                        step("lift", "01", s1.name, intersec.name, s1.name, s1.parametrization),
                        step("lift", "12", intersec.name, presupport.name, s0.name, kept),
                        step("lift", "23", presupport.name, s0.name, s0.name, s0.parametrization)};
                    const std::vector<std::string> down = {
                        step("land", "32", s0.name, presupport.name, s0.name, s0.parametrization),
                        step("land", "21", presupport.name, intersec.name, s0.name, kept),
                        step("land", "10", intersec.name, s1.name, s1.name, s1.parametrization)};
                    std::vector<std::string> downCrossed = down;
                    if (cross)
                    {
                        addFoliation();
                        downCrossed.front() = down.front() + " (cf)";
                        crossed.push_back({downCrossed.front(), {down.front(), foliation}});
                    }
                    if (!asStates)
                    {
                        waypoints.push_back({lift, up});
                        waypoints.push_back({land, down});
                        if (cross)
                            waypoints.push_back({land + " (cf)", downCrossed});
                    }
                }

            // Register states by decreasing number of grasps, way-point states before the state they
            // are included in (Sec. 3.1.1: the first added wins); among equal grasps, by decreasing
            // number of stance contacts (both feet down before one).
            std::vector<const StateInfo *> order;
            for (const auto &w : waypointStates)
                order.push_back(&w);
            for (const auto &s : states)
                order.push_back(&s);
            std::stable_sort(order.begin(), order.end(), [](const StateInfo *a, const StateInfo *b) {
                return a->grasps != b->grasps ? a->grasps > b->grasps : a->contacts > b->contacts;
            });
            auto graph = std::make_shared<graph::ConstraintGraph>(
                std::shared_ptr<const model::ConfigurationSpace>(device_, &device_->configurationSpace()));
            for (const StateInfo *s : order)
                graph->addState(s->name, setOf(s->validation, s->stability), s->waypoint);
            for (const auto &t : transitions)
                graph->addTransition(t.name, t.origin, t.destination, t.state, setOf(t.parametrization), t.weight);
            for (const auto &f : foliations)
                graph->addFoliation(f.name, graph->findState(f.state), setOf(f.parametrization));
            for (const auto &c : crossed)
                graph->addCrossedFoliationTransition(c.first, graph->findTransition(c.second.first),
                                                     graph->findTransition(c.second.second),
                                                     options.transitionWeight);
            for (const auto &wp : waypoints)
            {
                std::vector<int> chain;
                for (const auto &n : wp.second)
                    chain.push_back(graph->findTransition(n));
                graph->addWaypointTransition(wp.first, chain, options.transitionWeight);
            }
            graph->validate();
            return graph;
        }
    }  // namespace affordance
}  // namespace ompl_manip
