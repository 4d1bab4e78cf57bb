/* affordance::GraphFactory (thesis Alg. 4.1–4.4, Tables 3.1, 4.1, 4.2): the graphs built for
 * documented worlds have exactly the expected states, way-point states and transitions (names,
 * counts, which state a motion lies in, which constraints it keeps), for the three guidance
 * options; rules remove what they forbid; an object held by two grippers and an articulated
 * object (a drawer) get the reduced way-point chain of Sec. 4.2.2. Documentation is given as
 * structs here (the XML parser has its own suite). */
#include <ompl_manip/affordance/GraphFactory.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <type_traits>
#include <utility>

using namespace ompl_manip;
using affordance::Guidance;
using testing::HasSubstr;

namespace
{
    const std::string models = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models";

    affordance::ContactSurface square(const std::string &name, const std::string &link, double half, double z, bool up)
    {
        affordance::ContactSurface c;
        c.name = name;
        c.link = link;
        c.vertices = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
        if (!up)
            std::reverse(c.vertices.begin(), c.vertices.end());
        return c;
    }

    affordance::Handle handle(const std::string &name, affordance::HandleType type, double z = 0.0)
    {
        affordance::Handle h;
        h.name = name;
        h.link = "base_link";
        h.pose = model::Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, z));
        h.clearance = 0.03;
        h.type = type;
        return h;
    }

    /** The models of World, without any frame of their documentation. */
    model::DeviceBuilder worldModels()
    {
        model::DeviceBuilder builder;
        builder.addUrdfModel("table", models + "/table.urdf",
                             model::RootJoint::fixed(model::Transform::fromXyzRpy({0.2, 0, 0.75}, {0, 0, 0})));
        builder.addUrdfModel("ur5", models + "/ur5.urdf",
                             model::RootJoint::fixed(model::Transform::fromXyzRpy({-0.25, 0, 0.75}, {0, 0, 3.14159})));
        builder.addUrdfModel("box", models + "/box.urdf", model::RootJoint::floating({-1, -1, 0.5}, {1, 1, 2}));
        return builder;
    }

    /** The UR5-like arm, a table and a box on it; one gripper, `handles` on the box, one contact
        surface under the box and one on the table. The documentation's frames are added while
        building the device; the factory only looks them up. */
    struct World
    {
        std::vector<std::pair<std::string, affordance::Documentation>> documentation;
        model::DeviceConstPtr device;
        std::shared_ptr<affordance::GraphFactory> factory;

        explicit World(std::vector<affordance::Handle> handles, bool secondGripper = false)
        {
            affordance::Documentation ur5;
            ur5.file = "ur5.srdf";
            affordance::Gripper g;
            g.name = "gripper";
            g.link = "gripper_link";
            g.pose = model::Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.07, 0, 0));
            g.clearance = 0.04;
            ur5.grippers.push_back(g);
            if (secondGripper)
            {
                g.name = "wrist";
                g.link = "wrist_2_link";
                ur5.grippers.push_back(g);
            }
            affordance::Documentation box;
            box.file = "box.srdf";
            box.handles = std::move(handles);
            box.contacts.push_back(square("bottom", "base_link", 0.02, -0.03, false));
            affordance::Documentation table;
            table.file = "table.srdf";
            table.contacts.push_back(square("top", "base_link", 0.5, 0.0, true));
            documentation = {{"ur5", ur5}, {"box", box}, {"table", table}};

            model::DeviceBuilder builder = worldModels();
            for (const auto &d : documentation)
                affordance::addDocumentationFrames(builder, d.first, d.second);
            device = builder.build();
            factory = std::make_shared<affordance::GraphFactory>(device);
            for (const auto &d : documentation)
                factory->addDocumentation(d.first, d.second);
        }

        graph::ConstraintGraphPtr build(Guidance guidance, bool cf = true) const
        {
            affordance::GraphFactoryOptions o;
            o.guidance = guidance;
            o.crossedFoliation = cf;
            return factory->build(o);
        }
    };

    std::vector<std::string> stateNames(const graph::ConstraintGraph &g)
    {
        std::vector<std::string> out;
        for (std::size_t i = 0; i < g.stateCount(); ++i)
            out.push_back(g.state(static_cast<int>(i)).name);
        return out;
    }

    std::set<std::string> transitionNames(const graph::ConstraintGraph &g)
    {
        std::set<std::string> out;
        for (std::size_t i = 0; i < g.transitionCount(); ++i)
            out.insert(g.transition(static_cast<int>(i)).name);
        return out;
    }

    const graph::GraphTransition &transition(const graph::ConstraintGraph &g, const std::string &name)
    {
        const int t = g.findTransition(name);
        if (t < 0)
            throw std::runtime_error("no transition '" + name + "'");
        return g.transition(t);
    }

    std::string stateOfTransition(const graph::ConstraintGraph &g, const std::string &name)
    {
        return g.state(transition(g, name).state).name;
    }

    /** Names of the constraints of a set, sorted. */
    std::vector<std::string> names(const constraints::ConstraintSet &s)
    {
        std::vector<std::string> out;
        for (std::size_t i = 0; i < s.size(); ++i)
            out.push_back(s.constraint(i)->name());
        std::sort(out.begin(), out.end());
        return out;
    }

    /** The UR5-like arm's gripper, at the origin of gripper_link. */
    affordance::Documentation ur5Documentation()
    {
        affordance::Documentation ur5;
        affordance::Gripper g;
        g.name = "gripper";
        g.link = "gripper_link";
        g.clearance = 0.04;
        ur5.grippers.push_back(g);
        return ur5;
    }

    template <typename F>
    std::string errorMessage(F f)
    {
        try
        {
            f();
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no exception";
        return "";
    }

    const std::string G = "ur5/gripper > box/handle";
    const std::string R = "ur5/gripper < box/handle";
}  // namespace

TEST(GraphFactory, NoGuidanceGraphHasTheBareStatesAndTransitions)
{
    World w({handle("handle", affordance::HandleType::Axial)});
    std::vector<std::string> order;
    affordance::GraphFactoryOptions o;
    o.guidance = Guidance::None;
    auto g = w.factory->build(o, &order);
    // Created by increasing number of grasps, registered so that the grasp state comes first.
    EXPECT_EQ(order, (std::vector<std::string>{"free", G}));
    EXPECT_EQ(stateNames(*g), (std::vector<std::string>{G, "free"}));
    EXPECT_EQ(transitionNames(*g), (std::set<std::string>{"loop | free", "loop | " + G, G, R, G + " (cf)", R + " (cf)",
                                                          "foliation | grasp " + G + " | " + G, "foliation | placement box | free"}));
    EXPECT_EQ(stateOfTransition(*g, G), "free");
    EXPECT_EQ(stateOfTransition(*g, R), G);
    EXPECT_EQ(g->state(g->findState("free")).constraints.size(), 1u);  // placement of the box
    EXPECT_EQ(names(g->state(g->findState(G)).constraints), (std::vector<std::string>{G}));
    EXPECT_EQ(names(transition(*g, "loop | free").parametrization), (std::vector<std::string>{"box | placement param"}));
    EXPECT_EQ(names(transition(*g, "loop | " + G).parametrization), (std::vector<std::string>{G + " | param"}));
    // Each copy crosses its own pair's foliation: the grasp's parametrization over the grasp state, the
    // box's placement over free; foliations admit no motion (no state lists them as outgoing).
    EXPECT_EQ(transition(*g, G + " (cf)").crossing, g->findTransition("foliation | grasp " + G + " | " + G));
    EXPECT_EQ(transition(*g, R + " (cf)").crossing, g->findTransition("foliation | placement box | free"));
    EXPECT_EQ(names(transition(*g, "foliation | grasp " + G + " | " + G).parametrization), (std::vector<std::string>{G + " | param"}));
    EXPECT_EQ(names(transition(*g, "foliation | placement box | free").parametrization), (std::vector<std::string>{"box | placement param"}));
    for (const char *name : {"foliation | placement box | free"})
    {
        const auto &f = transition(*g, name);
        EXPECT_TRUE(f.foliation && f.internal);
        const auto &out = g->state(f.state).outgoing;
        EXPECT_EQ(std::count(out.begin(), out.end(), g->findTransition(name)), 0);
    }
    // Without crossed foliation only the four plain transitions remain.
    EXPECT_EQ(w.build(Guidance::None, false)->transitionCount(), 4u);
}

TEST(GraphFactory, StatesGuidanceHasTheWaypointStatesOfTable41AsPlainStates)
{
    World w({handle("handle", affordance::HandleType::Axial)});
    auto g = w.build(Guidance::States);
    // Priority: the grasp way-points and the grasp state, then the pre-grasp way-point, then free.
    EXPECT_EQ(stateNames(*g), (std::vector<std::string>{G + " | intersec", G + " | preplace", G, G + " | pregrasp", "free"}));
    for (std::size_t i = 0; i < g->stateCount(); ++i)
        EXPECT_FALSE(g->state(static_cast<int>(i)).waypoint);
    const std::set<std::string> expected = {"loop | free", "loop | " + G,  G + " | 01", G + " | 12", G + " | 23",
                                            G + " | 34",   R + " | 43",    R + " | 32", R + " | 21", R + " | 10",
                                            G + " | 01 (cf)", R + " | 43 (cf)", "foliation | grasp " + G + " | " + G, "foliation | placement box | free"};
    EXPECT_EQ(transitionNames(*g), expected);
    for (std::size_t i = 0; i < g->transitionCount(); ++i)
        EXPECT_EQ(g->transition(static_cast<int>(i)).internal, g->transition(static_cast<int>(i)).foliation);
    // Table 4.1: validation constraints of the way-point states.
    EXPECT_EQ(names(g->state(g->findState(G + " | pregrasp")).constraints),
              (std::vector<std::string>{"box | placement", G + " | pregrasp"}));
    EXPECT_EQ(names(g->state(g->findState(G + " | intersec")).constraints),
              (std::vector<std::string>{"box | placement", G}));
    EXPECT_EQ(names(g->state(g->findState(G + " | preplace")).constraints),
              (std::vector<std::string>{"box | preplacement", G}));
    // Table 4.2: the state each step lies in and what it keeps constant.
    for (const char *t : {" | 01", " | 12"})
        EXPECT_EQ(stateOfTransition(*g, G + t), "free") << t;
    for (const char *t : {" | 23", " | 34"})
        EXPECT_EQ(stateOfTransition(*g, G + t), G) << t;
    for (const char *t : {" | 43", " | 32"})
        EXPECT_EQ(stateOfTransition(*g, R + t), G) << t;
    for (const char *t : {" | 21", " | 10"})
        EXPECT_EQ(stateOfTransition(*g, R + t), "free") << t;
    EXPECT_EQ(names(transition(*g, G + " | 01").parametrization), (std::vector<std::string>{"box | placement param"}));
    EXPECT_EQ(names(transition(*g, G + " | 12").parametrization),
              (std::vector<std::string>{"box | placement param", G + " | param"}));
    EXPECT_EQ(names(transition(*g, G + " | 23").parametrization),
              (std::vector<std::string>{"box | placement param", G + " | param"}));
    EXPECT_EQ(names(transition(*g, G + " | 34").parametrization), (std::vector<std::string>{G + " | param"}));
    EXPECT_EQ(names(transition(*g, R + " | 43").parametrization), (std::vector<std::string>{G + " | param"}));
    EXPECT_EQ(g->state(transition(*g, G + " | 23").destination).name, G + " | preplace");
}

TEST(GraphFactory, WaypointGuidanceChainsTheStepsInFourWaypointTransitions)
{
    World w({handle("handle", affordance::HandleType::Axial)});
    auto g = w.build(Guidance::Waypoints);
    EXPECT_EQ(g->stateCount(), 5u);
    std::set<std::string> waypointStates;
    for (std::size_t i = 0; i < g->stateCount(); ++i)
        if (g->state(static_cast<int>(i)).waypoint)
            waypointStates.insert(g->state(static_cast<int>(i)).name);
    EXPECT_EQ(waypointStates, (std::set<std::string>{G + " | pregrasp", G + " | intersec", G + " | preplace"}));
    EXPECT_EQ(g->transitionCount(), 18u);  // 2 loops, 8 steps, 2 crossed-foliation steps, 4 way-point transitions, 2 foliations
    std::set<std::string> choosable;
    for (std::size_t i = 0; i < g->transitionCount(); ++i)
        if (!g->transition(static_cast<int>(i)).internal)
            choosable.insert(g->transition(static_cast<int>(i)).name);
    EXPECT_EQ(choosable, (std::set<std::string>{"loop | free", "loop | " + G, G, R, G + " (cf)", R + " (cf)"}));
    auto chainNames = [&](const std::string &name) {
        std::vector<std::string> out;
        for (int c : transition(*g, name).chain)
            out.push_back(g->transition(c).name);
        return out;
    };
    EXPECT_EQ(chainNames(G), (std::vector<std::string>{G + " | 01", G + " | 12", G + " | 23", G + " | 34"}));
    EXPECT_EQ(chainNames(R), (std::vector<std::string>{R + " | 43", R + " | 32", R + " | 21", R + " | 10"}));
    EXPECT_EQ(chainNames(G + " (cf)"), (std::vector<std::string>{G + " | 01 (cf)", G + " | 12", G + " | 23", G + " | 34"}));
    EXPECT_EQ(chainNames(R + " (cf)"), (std::vector<std::string>{R + " | 43 (cf)", R + " | 32", R + " | 21", R + " | 10"}));
    EXPECT_EQ(transition(*g, G + " | 01 (cf)").crossing, g->findTransition("foliation | grasp " + G + " | " + G));
    EXPECT_EQ(transition(*g, R + " | 43 (cf)").crossing, g->findTransition("foliation | placement box | free"));
    EXPECT_EQ(g->state(transition(*g, G).origin).name, "free");
    EXPECT_EQ(g->state(transition(*g, G).destination).name, G);
}

TEST(GraphFactory, FixedHandleHasNoGraspFoliationToCross)
{
    World w({handle("handle", affordance::HandleType::Fixed)});
    auto g = w.build(Guidance::None);
    // The grasp state has no parametrization: only the release crosses (the placement foliation).
    EXPECT_EQ(transitionNames(*g), (std::set<std::string>{"loop | free", "loop | " + G, G, R, R + " (cf)", "foliation | placement box | free"}));
    EXPECT_TRUE(transition(*g, "loop | " + G).parametrization.empty());
}

TEST(GraphFactory, RulesRemoveTheForbiddenPairs)
{
    World w({handle("handle", affordance::HandleType::Axial), handle("lid", affordance::HandleType::Fixed, 0.03)});
    EXPECT_EQ(w.build(Guidance::None)->stateCount(), 3u);  // free, > handle, > lid
    w.factory->addRule({"ur5/.*", "box/lid", false});
    EXPECT_FALSE(w.factory->allowed("ur5/gripper", "box/lid"));
    EXPECT_TRUE(w.factory->allowed("ur5/gripper", "box/handle"));
    auto g = w.build(Guidance::None);
    EXPECT_EQ(stateNames(*g), (std::vector<std::string>{G, "free"}));
    for (const auto &t : transitionNames(*g))
        EXPECT_EQ(t.find("lid"), std::string::npos) << t;
    // The first matching rule decides: allowing everything first keeps the lid.
    w.factory->setRules({{".*", ".*", true}, {"ur5/.*", "box/lid", false}});
    EXPECT_EQ(w.build(Guidance::None)->stateCount(), 3u);
    // Forbidding every pair leaves the free state and its loop.
    w.factory->setRules({{".*", ".*", false}});
    auto none = w.build(Guidance::Waypoints);
    EXPECT_EQ(stateNames(*none), (std::vector<std::string>{"free"}));
    EXPECT_EQ(none->transitionCount(), 1u);
    EXPECT_THROW(w.factory->addRule({"ur5/(", ".*", true}), std::invalid_argument);
}

TEST(GraphFactory, TwoGrippersOnOneObjectUseThePregraspOnlyChain)
{
    World w({handle("handle", affordance::HandleType::Axial), handle("lid", affordance::HandleType::Fixed, 0.03)},
            true);
    std::vector<std::string> order;
    affordance::GraphFactoryOptions o;
    o.guidance = Guidance::Waypoints;
    auto g = w.factory->build(o, &order);
    // 1 free + 2 × 2 single grasps + 2 double grasps.
    ASSERT_EQ(order.size(), 7u);
    EXPECT_EQ(order.front(), "free");
    const std::string both = "ur5/gripper > box/handle, ur5/wrist > box/lid";
    EXPECT_EQ(order[5], both);
    EXPECT_EQ(g->state(0).name.find(", ") != std::string::npos, true);  // double grasps first
    // From "gripper holds the handle" to both: the box is already held, so no placement steps.
    const std::string second = "ur5/wrist > box/lid";
    const std::string context = " : " + G;
    const int t = g->findTransition(second + context);
    ASSERT_GE(t, 0);
    std::vector<std::string> chain;
    for (int c : g->transition(t).chain)
        chain.push_back(g->transition(c).name);
    EXPECT_EQ(chain, (std::vector<std::string>{second + " | 01" + context, second + " | 12" + context}));
    EXPECT_EQ(g->state(g->transition(g->transition(t).chain[0]).destination).name, second + " | pregrasp" + context);
    EXPECT_EQ(g->findState(second + " | intersec" + context), -1);
    // Both grasp parametrizations (the fixed lid has none) are kept in the double-grasp state.
    EXPECT_EQ(names(transition(*g, "loop | " + both).parametrization), (std::vector<std::string>{G + " | param"}));
    EXPECT_EQ(names(g->state(g->findState(both)).constraints),
              (std::vector<std::string>{G, "ur5/wrist > box/lid"}));
}

TEST(GraphFactory, ArticulatedObjectIsAlwaysPlaced)
{
    // A drawer: fixed root, a prismatic joint, a handle on the sliding link, no contact surface.
    model::DeviceBuilder builder;
    builder.addUrdfModel("ur5", models + "/ur5.urdf");
    builder.addUrdfModelFromString(
        "drawer",
        "<robot name='drawer'><link name='base_link'/><link name='slide'>"
        "<collision><geometry><box size='0.2 0.2 0.05'/></geometry></collision></link>"
        "<joint name='slide_joint' type='prismatic'><parent link='base_link'/><child link='slide'/>"
        "<axis xyz='1 0 0'/><limit lower='0' upper='0.3' effort='1' velocity='1'/></joint></robot>",
        model::RootJoint::fixed(model::Transform::fromXyzRpy({0.5, 0, 0.5}, {0, 0, 0})));
    const affordance::Documentation ur5 = ur5Documentation();
    affordance::Documentation drawer;
    drawer.file = "drawer.srdf";
    affordance::Handle h = handle("knob", affordance::HandleType::Fixed);
    h.link = "slide";
    drawer.handles.push_back(h);
    affordance::addDocumentationFrames(builder, "ur5", ur5);
    affordance::addDocumentationFrames(builder, "drawer", drawer);
    const auto device = builder.build();
    affordance::GraphFactory factory(device);
    factory.addDocumentation("ur5", ur5);
    factory.addDocumentation("drawer", drawer);
    EXPECT_FALSE(factory.placeable("drawer"));
    affordance::GraphFactoryOptions o;
    o.guidance = Guidance::Waypoints;
    auto gr = factory.build(o);
    const std::string K = "ur5/gripper > drawer/knob", KR = "ur5/gripper < drawer/knob";
    EXPECT_EQ(stateNames(*gr), (std::vector<std::string>{K, K + " | pregrasp", "free"}));
    EXPECT_TRUE(gr->state(gr->findState("free")).constraints.empty());  // the drawer is always "placed"
    EXPECT_EQ(names(transition(*gr, "loop | free").parametrization),
              (std::vector<std::string>{"drawer/slide_joint | locked"}));
    // Grasp fixed: nothing to cross into. The release's first step (| 21) moves in free, whose leaf
    // already holds the drawer's joint: crossing the drawer's positions could only meet its own leaf,
    // so the way-point graph has no crossed-foliation copy at all.
    EXPECT_EQ(transitionNames(*gr), (std::set<std::string>{"loop | free", "loop | " + K, K + " | 01", K + " | 12",
                                                           KR + " | 21", KR + " | 10", K, KR}));
    EXPECT_EQ(stateOfTransition(*gr, K + " | 12"), "free");  // the drawer stays still while grasping
    // Without guidance the release moves in the grasp state (the drawer held, its joint free): it
    // crosses the drawer's positions over free.
    o.guidance = Guidance::None;
    auto bare = factory.build(o);
    EXPECT_EQ(transitionNames(*bare), (std::set<std::string>{"loop | free", "loop | " + K, K, KR, KR + " (cf)",
                                                             "foliation | placement drawer | free"}));
    EXPECT_EQ(names(transition(*bare, "foliation | placement drawer | free").parametrization),
              (std::vector<std::string>{"drawer/slide_joint | locked"}));
}

TEST(GraphFactory, InconsistentDocumentationIsRejected)
{
    model::DeviceBuilder builder;
    builder.addUrdfModel("box", models + "/box.urdf", model::RootJoint::floating({-1, -1, 0}, {1, 1, 1}));
    builder.addUrdfModel("ur5", models + "/ur5.urdf");
    affordance::Documentation bad;
    bad.file = "box.srdf";
    affordance::Handle h = handle("handle", affordance::HandleType::Axial);
    h.link = "lid_link";
    bad.handles.push_back(h);
    bad.contacts.push_back(square("bottom", "base_link", 0.02, -0.03, false));  // good, checked before adding
    const std::size_t frames = builder.device().frames().size();
    try
    {
        affordance::addDocumentationFrames(builder, "box", bad);
        FAIL() << "unknown link accepted";
    }
    catch (const affordance::DocumentationError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("box.srdf"));
        EXPECT_THAT(e.what(), HasSubstr("<handle name=\"handle\">"));
        EXPECT_THAT(e.what(), HasSubstr("lid_link"));
    }
    // Nothing added by the rejected file.
    EXPECT_EQ(builder.device().findFrame("box/handle"), -1);
    EXPECT_EQ(builder.device().findFrame("box/bottom"), -1);
    EXPECT_EQ(builder.device().frames().size(), frames);
    try
    {
        affordance::addDocumentationFrames(builder, "crate", affordance::Documentation());
        FAIL() << "unknown model accepted";
    }
    catch (const affordance::DocumentationError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("crate"));
    }
    // A name used twice, a gripper named after a link (its frame exists), a clearance <= 0.
    affordance::Documentation twice = ur5Documentation();
    twice.file = "ur5.srdf";
    twice.grippers.push_back(twice.grippers.front());
    EXPECT_THAT(errorMessage([&] { affordance::addDocumentationFrames(builder, "ur5", twice); }),
                HasSubstr("name used twice"));
    affordance::Documentation clash = ur5Documentation();
    clash.grippers.front().name = "wrist_3_link";
    EXPECT_THAT(errorMessage([&] { affordance::addDocumentationFrames(builder, "ur5", clash); }),
                HasSubstr("\"ur5/wrist_3_link\" is already used"));
    affordance::Documentation noClearance = ur5Documentation();
    noClearance.grippers.front().clearance = 0.0;
    EXPECT_THAT(errorMessage([&] { affordance::addDocumentationFrames(builder, "ur5", noClearance); }),
                HasSubstr("clearance"));
    EXPECT_EQ(builder.device().frames().size(), frames);

    // A floating object with a handle but no contact surface cannot be placed.
    affordance::Documentation noContact;
    noContact.file = "box.srdf";
    noContact.handles.push_back(handle("handle", affordance::HandleType::Axial));
    const affordance::Documentation ur5 = ur5Documentation();
    affordance::addDocumentationFrames(builder, "box", noContact);
    affordance::addDocumentationFrames(builder, "ur5", ur5);
    const auto device = builder.build();
    affordance::GraphFactory factory(device);
    factory.addDocumentation("box", noContact);
    factory.addDocumentation("ur5", ur5);
    try
    {
        factory.build();
        FAIL() << "placeable object without contact accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("'box'"));
        EXPECT_THAT(e.what(), HasSubstr("contact surface"));
    }
    EXPECT_THROW(factory.addDocumentation("ur5", ur5), affordance::DocumentationError);  // twice
    EXPECT_THROW(factory.addDocumentation("crate", affordance::Documentation()), affordance::DocumentationError);
}

// ==================================================================== the device is built once

TEST(GraphFactory, DocumentationFramesExistRightAfterBuild)
{
    const World w({handle("handle", affordance::HandleType::Axial, 0.01)});
    // Straight from the builder, before any factory: every gripper, handle and contact frame.
    model::DeviceBuilder builder = worldModels();
    for (const auto &d : w.documentation)
        affordance::addDocumentationFrames(builder, d.first, d.second);
    const model::DeviceConstPtr device = builder.build();
    static_assert(std::is_same<decltype(builder.build()), model::DeviceConstPtr>::value, "");
    const auto &frames = device->frames();
    const auto frameOf = [&](const std::string &name) -> const model::Frame & {
        const int f = device->findFrame(name);
        EXPECT_GE(f, 0) << name;
        return frames.at(static_cast<std::size_t>(std::max(f, 0)));
    };
    const model::Frame &gripper = frameOf("ur5/gripper");
    EXPECT_EQ(gripper.link, device->linkIndex("ur5/gripper_link"));
    EXPECT_TRUE(gripper.placement.isApprox(w.documentation[0].second.grippers[0].pose));
    const model::Frame &boxHandle = frameOf("box/handle");
    EXPECT_EQ(boxHandle.link, device->linkIndex("box/base_link"));
    EXPECT_TRUE(boxHandle.placement.p.isApprox(Eigen::Vector3d(0, 0, 0.01)));
    const model::Frame &bottom = frameOf("box/bottom");
    EXPECT_EQ(bottom.link, device->linkIndex("box/base_link"));
    EXPECT_TRUE(bottom.placement.p.isApprox(Eigen::Vector3d(0, 0, -0.03)));
    EXPECT_TRUE(bottom.placement.R.col(0).isApprox(Eigen::Vector3d(0, 0, -1)));  // outward normal: down
    EXPECT_EQ(frameOf("table/top").link, device->linkIndex("table/base_link"));
    // The same frames, at the same indices, in the World's device.
    for (const char *name : {"ur5/gripper", "box/handle", "box/bottom", "table/top"})
        EXPECT_EQ(w.device->findFrame(name), device->findFrame(name)) << name;
    EXPECT_EQ(w.device->frames().size(), frames.size());
    // The frames the factory uses are these.
    const auto gc = w.factory->graspConstraints("ur5/gripper", "box/handle");
    EXPECT_TRUE(gc.grasp && gc.pregrasp && gc.parametrization);
    const auto pc = w.factory->placementConstraints("box", 0.002);
    ASSERT_TRUE(pc.function);
    ASSERT_EQ(pc.function->objectPolygons().size(), 1u);
    EXPECT_EQ(pc.function->objectPolygons()[0].frame, device->findFrame("box/bottom"));
    EXPECT_EQ(pc.function->supportPolygons()[0].frame, device->findFrame("table/top"));
}

TEST(GraphFactory, FactoryNeverChangesTheDevice)
{
    model::DeviceBuilder builder = worldModels();
    const World reference({handle("handle", affordance::HandleType::Axial)});
    for (const auto &d : reference.documentation)
        affordance::addDocumentationFrames(builder, d.first, d.second);
    const model::DeviceConstPtr device = builder.build();
    const model::Device *address = device.get();
    std::vector<std::string> before;
    for (const auto &f : device->frames())
        before.push_back(f.name);
    const int nq = device->nq();

    affordance::GraphFactory factory(device);
    for (const auto &d : reference.documentation)
        factory.addDocumentation(d.first, d.second);
    for (Guidance g : {Guidance::None, Guidance::States, Guidance::Waypoints})
    {
        affordance::GraphFactoryOptions o;
        o.guidance = g;
        EXPECT_GT(factory.build(o)->stateCount(), 1u);
    }
    factory.graspConstraints("ur5/gripper", "box/handle");
    factory.placementConstraints("box", 0.002);

    EXPECT_EQ(factory.device().get(), address);
    EXPECT_EQ(factory.device(), device);
    std::vector<std::string> after;
    for (const auto &f : device->frames())
        after.push_back(f.name);
    EXPECT_EQ(after, before);
    EXPECT_EQ(device->nq(), nq);
    // And the factory holds the device read-only.
    static_assert(std::is_same<std::decay_t<decltype(factory.device())>, model::DeviceConstPtr>::value, "");
}

TEST(GraphFactory, MissingFrameIsNamed)
{
    // The device built without the documentation's frames: the factory says which frame is missing.
    const World reference({handle("handle", affordance::HandleType::Axial)});
    const model::DeviceConstPtr bare = worldModels().build();
    affordance::GraphFactory factory(bare);
    std::string msg = errorMessage([&] { factory.addDocumentation("ur5", reference.documentation[0].second); });
    EXPECT_THAT(msg, HasSubstr("ur5.srdf"));
    EXPECT_THAT(msg, HasSubstr("<gripper name=\"gripper\">"));
    EXPECT_THAT(msg, HasSubstr("\"ur5/gripper\""));
    EXPECT_THAT(msg, HasSubstr("addDocumentationFrames"));
    msg = errorMessage([&] { factory.addDocumentation("box", reference.documentation[1].second); });
    EXPECT_THAT(msg, HasSubstr("\"box/handle\""));
    affordance::Documentation contactOnly;
    contactOnly.file = "table.srdf";
    contactOnly.contacts = reference.documentation[2].second.contacts;
    msg = errorMessage([&] { factory.addDocumentation("table", contactOnly); });
    EXPECT_THAT(msg, HasSubstr("table.srdf"));
    EXPECT_THAT(msg, HasSubstr("'table/top'"));
    EXPECT_TRUE(factory.grippers().empty());
    EXPECT_TRUE(factory.handles().empty());

    // A frame of that name that is not the documented one (another placement) is refused too.
    model::DeviceBuilder builder = worldModels();
    builder.addFrame("ur5/gripper", "ur5/gripper_link", model::Transform());
    affordance::GraphFactory other(builder.build());
    msg = errorMessage([&] { other.addDocumentation("ur5", reference.documentation[0].second); });
    EXPECT_THAT(msg, HasSubstr("\"ur5/gripper\""));
    EXPECT_THAT(msg, HasSubstr("not the documented one"));
}
