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

        namespace
        {
            using constraints::ConstraintConstPtr;
            using constraints::ConstraintSet;
            using ConstraintList = std::vector<ConstraintConstPtr>;

            ConstraintSet setOf(const ConstraintList &list)
            {
                ConstraintSet s;
                for (const auto &c : list)
                    s.add(c, 0);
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
            auto &polygons = contacts_[modelName];
            polygons.insert(polygons.end(), frames.contacts.begin(), frames.contacts.end());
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

        bool GraphFactory::placeable(const std::string &object) const
        {
            const int j = device_->findJoint(object + "/root_joint");
            if (j < 0)
                return false;
            const auto type = device_->joints()[static_cast<std::size_t>(j)].type;
            return type == model::JointType::Floating || type == model::JointType::Planar;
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
                int grasps{0};
                ConstraintList validation, parametrization;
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

            // Alg. 4.1: every allowed injective mapping, by increasing number of grasps.
            std::vector<StateInfo> states;
            std::map<std::vector<int>, std::size_t> stateIndex;
            auto makeState = [&](const std::vector<int> &handleOf) {  // Alg. 4.2
                StateInfo s;
                s.handleOf = handleOf;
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
                for (const auto &o : objectInfo)
                    if (!held.count(o.first))
                    {
                        const ConstraintList v = o.second.validation(), p = o.second.parametrization();
                        s.validation.insert(s.validation.end(), v.begin(), v.end());
                        s.parametrization.insert(s.parametrization.end(), p.begin(), p.end());
                    }
                stateIndex[handleOf] = states.size();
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
                            makeState(handleOf);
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
                    const auto it0 = stateIndex.find(f0);
                    if (it0 == stateIndex.end())
                        continue;  // the smaller mapping is forbidden by the rules
                    const StateInfo &s0 = states[it0->second];
                    const auto h = static_cast<std::size_t>(s1.handleOf[g]);
                    const std::string pair = pairName(g, h);
                    const std::string release = grippers_[g].name + " < " + handles_[h].name;
                    const std::string context = s0.grasps ? " : " + s0.name : "";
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
                        w.validation = std::move(validation);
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

            // Register states by decreasing number of grasps, way-point states before the state they
            // are included in (Sec. 3.1.1: the first added wins).
            std::vector<const StateInfo *> order;
            for (const auto &w : waypointStates)
                order.push_back(&w);
            for (const auto &s : states)
                order.push_back(&s);
            std::stable_sort(order.begin(), order.end(), [](const StateInfo *a, const StateInfo *b) {
                return a->grasps > b->grasps;
            });
            auto graph = std::make_shared<graph::ConstraintGraph>(
                std::shared_ptr<const model::ConfigurationSpace>(device_, &device_->configurationSpace()));
            for (const StateInfo *s : order)
                graph->addState(s->name, setOf(s->validation), s->waypoint);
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
