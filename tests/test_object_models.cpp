/* demos/models: handle_box, cabinet and placard with their documentation (issue 14). Each model
 * loads with the root joint a scenario gives it and its documentation is accepted by the parser,
 * the device frames and the graph factory; the handle frames and contact normals are compared
 * with values worked out by hand from the numbers in the files' comments (not read back from the
 * library); the drawer slides along +x by its joint value; the cabinet is free of self-collision
 * closed and open, and handle_box fits into the open drawer. */
#include <ompl_manip/affordance/DocumentationFrames.h>
#include <ompl_manip/affordance/GraphFactory.h>
#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/model/UrdfLoader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

using namespace ompl_manip;

namespace
{
    const std::string models = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/";
    const double drawerUpper = 0.3;  // cabinet.urdf, drawer_joint's upper limit

    model::RootJoint floatingRoot()
    {
        return model::RootJoint::floating(Eigen::Vector3d::Constant(-2.0), Eigen::Vector3d::Constant(2.0));
    }

    /* One documented model as ScenarioWorld loads it: URDF, documentation parsed against the URDF's
       links and robot name, its frames added, then the factory. */
    struct Loaded
    {
        model::DeviceConstPtr device;
        std::vector<affordance::Documentation> docs;
        std::shared_ptr<affordance::GraphFactory> factory;
    };

    struct ModelSpec
    {
        std::string name, file;  // file without extension
        model::RootJoint root;
    };

    Loaded load(const std::vector<ModelSpec> &specs)
    {
        Loaded l;
        model::DeviceBuilder builder;
        for (const auto &s : specs)
            builder.addUrdfModel(s.name, models + s.file + ".urdf", s.root);
        for (const auto &s : specs)
        {
            std::set<std::string> links;
            const std::string prefix = s.name + "/";
            for (const auto &link : builder.device().links())
                if (link.model == s.name && link.name.compare(0, prefix.size(), prefix) == 0)
                    links.insert(link.name.substr(prefix.size()));
            l.docs.push_back(affordance::parseDocumentationFile(models + s.file + ".srdf", links,
                                                                model::urdfRobotName(models + s.file + ".urdf")));
            affordance::addDocumentationFrames(builder, s.name, l.docs.back());
        }
        l.device = builder.build();
        l.factory = std::make_shared<affordance::GraphFactory>(l.device);
        for (std::size_t i = 0; i < specs.size(); ++i)
            l.factory->addDocumentation(specs[i].name, l.docs[i]);
        return l;
    }

    /* A rotation from its X and Z columns (Y = Z × X), as the handles are described. */
    Eigen::Matrix3d frameXZ(const Eigen::Vector3d &x, const Eigen::Vector3d &z)
    {
        Eigen::Matrix3d r;
        r.col(0) = x;
        r.col(1) = z.cross(x);
        r.col(2) = z;
        return r;
    }

    void expectPose(const model::Transform &actual, const Eigen::Matrix3d &r, const Eigen::Vector3d &p,
                    const std::string &what)
    {
        EXPECT_LT((actual.R - r).norm(), 1e-12) << what << ": rotation\n" << actual.R;
        EXPECT_LT((actual.p - p).norm(), 1e-12) << what << ": position " << actual.p.transpose();
    }

    const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(), ez = Eigen::Vector3d::UnitZ();

    /* The contact frames' X (outward normal) and the documentation's normal against the hand value. */
    void expectNormal(const Loaded &l, std::size_t modelIndex, const model::DeviceData &data, const std::string &model,
                      const std::string &contact, const Eigen::Vector3d &normal)
    {
        const auto &doc = l.docs[modelIndex];
        bool found = false;
        for (const auto &c : doc.contacts)
            if (c.name == contact)
            {
                found = true;
                EXPECT_LT((c.normal() - normal).norm(), 1e-12) << model << "/" << contact << ": " << c.normal().transpose();
            }
        EXPECT_TRUE(found) << model << "/" << contact;
        const auto &frame = data.framePoses[l.device->frameIndex(model + "/" + contact)];
        EXPECT_LT((frame.R.col(0) - normal).norm(), 1e-12) << model << "/" << contact << " frame X " << frame.R.col(0).transpose();
    }

    void setFloating(const model::Device &d, Eigen::VectorXd &q, const std::string &model, const Eigen::Vector3d &p,
                     const Eigen::Quaterniond &r = Eigen::Quaterniond::Identity())
    {
        const auto &j = d.joints()[d.jointIndex(model + "/root_joint")];
        q.segment<3>(j.iq) = p;
        q.segment<4>(j.iq + 3) = r.coeffs();
    }
}  // namespace

TEST(ObjectModels, HandleBoxHandlesAndContacts)
{
    const Loaded l = load({{"box", "handle_box", floatingRoot()}});
    ASSERT_EQ(l.docs[0].handles.size(), 5u);
    ASSERT_EQ(l.docs[0].contacts.size(), 6u);
    EXPECT_EQ(l.factory->objects(), std::vector<std::string>{"box"});
    model::DeviceData data(*l.device);
    // Object at a general pose: frames follow it rigidly.
    Eigen::VectorXd q = l.device->configurationSpace().neutral();
    const Eigen::Quaterniond rot(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    const Eigen::Vector3d at(0.3, -0.2, 0.5);
    setFloating(*l.device, q, "box", at, rot);
    l.device->forwardKinematics(q, data);
    const Eigen::Matrix3d R = rot.toRotationMatrix();
    // Palm 0.03 behind the grasp frame, 5 mm clear of the face: half-size - 0.025 from the centre.
    const double palm = 0.03, gap = 0.005;
    auto expectHandle = [&](const std::string &h, const Eigen::Vector3d &x, const Eigen::Vector3d &z, const Eigen::Vector3d &p) {
        expectPose(data.framePoses[l.device->frameIndex("box/" + h)], R * frameXZ(x, z), at + R * p, "box/" + h);
    };
    expectHandle("top", -ez, ex, Eigen::Vector3d(0, 0, 0.05 + gap - palm));
    expectHandle("px", -ex, ey, Eigen::Vector3d(0.03 + gap - palm, 0, 0));
    expectHandle("mx", ex, ey, Eigen::Vector3d(-(0.03 + gap - palm), 0, 0));
    expectHandle("py", -ey, ex, Eigen::Vector3d(0, 0.03 + gap - palm, 0));
    expectHandle("my", ey, ex, Eigen::Vector3d(0, -(0.03 + gap - palm), 0));
    // The pads (Z) close across 0.06 m with a 0.09 m opening, the approach (X) goes into the box.
    for (const auto &h : l.docs[0].handles)
        EXPECT_EQ(h.type, affordance::HandleType::Fixed) << h.name;

    l.device->forwardKinematics(l.device->configurationSpace().neutral(), data);
    expectNormal(l, 0, data, "box", "bottom", -ez);
    expectNormal(l, 0, data, "box", "top_face", ez);
    expectNormal(l, 0, data, "box", "px_face", ex);
    expectNormal(l, 0, data, "box", "mx_face", -ex);
    expectNormal(l, 0, data, "box", "py_face", ey);
    expectNormal(l, 0, data, "box", "my_face", -ey);
    // Each contact lies on its face: the frame origin (centroid) at the face centre.
    const std::vector<std::pair<std::string, Eigen::Vector3d>> centres = {
        {"bottom", {0, 0, -0.05}}, {"top_face", {0, 0, 0.05}}, {"px_face", {0.03, 0, 0}},
        {"mx_face", {-0.03, 0, 0}}, {"py_face", {0, 0.03, 0}},  {"my_face", {0, -0.03, 0}}};
    for (const auto &c : centres)
        EXPECT_LT((data.framePoses[l.device->frameIndex("box/" + c.first)].p - c.second).norm(), 1e-12) << c.first;
}

TEST(ObjectModels, CabinetDrawerHandleAndContacts)
{
    const Loaded l = load({{"cabinet", "cabinet", model::RootJoint::fixed()}});
    const model::Device &d = *l.device;
    ASSERT_EQ(d.joints()[d.jointIndex("cabinet/drawer_joint")].type, model::JointType::Prismatic);
    model::DeviceData data(d);
    // Drawer frame at (0.02, 0, 0.415) when closed; the bar's middle at (0.245, 0, 0.09) in it.
    const Eigen::Vector3d handleClosed(0.02 + 0.245, 0, 0.415 + 0.09);
    for (const double s : {0.0, 0.1, 0.2345, drawerUpper})
    {
        const Eigen::VectorXd q = d.configuration({{"cabinet/drawer_joint", s}});
        d.forwardKinematics(q, data);
        const std::string what = "drawer at " + std::to_string(s);
        expectPose(data.framePoses[d.frameIndex("cabinet/drawer_handle")], frameXZ(-ex, ez), handleClosed + s * ex,
                   "cabinet/drawer_handle, " + what);
        // drawer_bottom: centroid of x -0.105..0.11 in the drawer frame, on its z = 0.
        EXPECT_LT((data.framePoses[d.frameIndex("cabinet/drawer_bottom")].p -
                   Eigen::Vector3d(0.02 + 0.0025 + s, 0, 0.415))
                      .norm(),
                  1e-12)
            << what;
        expectNormal(l, 0, data, "cabinet", "drawer_bottom", ez);
        expectNormal(l, 0, data, "cabinet", "top", ez);
        EXPECT_LT((data.framePoses[d.frameIndex("cabinet/top")].p - Eigen::Vector3d(0, 0, 0.62)).norm(), 1e-12);
    }
}

TEST(ObjectModels, PlacardHandlesAndFoot)
{
    const Loaded l = load({{"placard", "placard", floatingRoot()}});
    const model::Device &d = *l.device;
    model::DeviceData data(d);
    d.forwardKinematics(d.configurationSpace().neutral(), data);
    // Both on the pole's axis, 0.15 m apart, approached from +x, pads across the pole.
    const auto &upper = data.framePoses[d.frameIndex("placard/upper")];
    const auto &lower = data.framePoses[d.frameIndex("placard/lower")];
    expectPose(upper, frameXZ(-ex, ey), Eigen::Vector3d(0, 0, 0.075), "placard/upper");
    expectPose(lower, frameXZ(-ex, ey), Eigen::Vector3d(0, 0, -0.075), "placard/lower");
    EXPECT_NEAR((upper.p - lower.p).norm(), 0.15, 1e-12);
    expectNormal(l, 0, data, "placard", "foot", -ez);
    EXPECT_LT((data.framePoses[d.frameIndex("placard/foot")].p - Eigen::Vector3d(0, 0, -0.26)).norm(), 1e-12);
}

TEST(ObjectModels, CabinetSelfCollisionFree)
{
    // The drawer and the body are joined by the prismatic joint, and the collision scene never
    // tests adjacent links (nor does cabinet.srdf). To test their geometry against each other all
    // the same, the cabinet is loaded twice at the same place: "a"'s drawer against "b"'s body
    // (and the other way round) is a pair of links of different models, which the scene tests.
    const Loaded l = load({{"a", "cabinet", model::RootJoint::fixed()}, {"b", "cabinet", model::RootJoint::fixed()}});
    const model::Device &d = *l.device;
    auto scene = std::make_shared<collision::CollisionScene>(l.device);
    scene->disableCollision("a/drawer", "b/drawer");  // the same drawer twice
    ASSERT_FALSE(scene->isDisabled(d.linkIndex("a/drawer"), d.linkIndex("b/base_link")));
    collision::CollisionChecker checker(scene);
    for (const double s : {0.0, 0.5 * drawerUpper, drawerUpper})
    {
        collision::CollisionReport report;
        EXPECT_TRUE(checker.isValid(d.configuration({{"a/drawer_joint", s}, {"b/drawer_joint", s}}), &report))
            << "drawer at " << s << ": " << report.message;
    }
    // The pair is really tested: pushed 1 cm further in than closed, the drawer's back hits the
    // body's back wall (1 cm gap). The joint bounds stop the configuration first, so this is
    // checked on the link poses directly.
    model::DeviceData data(d);
    d.forwardKinematics(d.configuration({{"a/drawer_joint", 0.0}, {"b/drawer_joint", 0.0}}), data);
    EXPECT_TRUE(checker.isCollisionFree(data));
    const model::Transform shift(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.015, 0, 0));
    data.linkPoses[d.linkIndex("a/drawer")] = shift * data.linkPoses[d.linkIndex("a/drawer")];
    EXPECT_FALSE(checker.isCollisionFree(data));
}

TEST(ObjectModels, HandleBoxFitsInTheDrawerClosedAndOpen)
{
    const Loaded l = load({{"cabinet", "cabinet", model::RootJoint::fixed()}, {"box", "handle_box", floatingRoot()}});
    const model::Device &d = *l.device;
    auto scene = std::make_shared<collision::CollisionScene>(l.device);
    collision::CollisionChecker checker(scene);
    // The drawer's inside bottom accepts the box: a placement on a moving support.
    // Placed objects rest `margin` above their support (the factory's default), as in a graph.
    const double margin = affordance::GraphFactoryOptions().placementMargin;
    ASSERT_GT(margin, 0.0);
    const auto placement = l.factory->placementConstraints("box", margin);
    ASSERT_TRUE(placement.placement && placement.function);
    ASSERT_EQ(placement.function->supportPolygons().size(), 2u);

    // Drawer bottom (drawer frame z = 0) at (0.02 + s, 0, 0.415), closed (s = 0, the drawer
    // scenario's start) and open; the contact polygon x -0.105..0.11, y ±0.14 in it. The box's
    // contact centroid on each vertex and at the centre, resting on its bottom (centre 0.05 +
    // margin above) or on its +x face (0.03 + margin above, lying along x after a turn about y),
    // turned by 0 or 45° about z: no collision.
    const std::vector<Eigen::Vector2d> spots = {{0.0025, 0}, {-0.105, -0.14}, {0.11, -0.14}, {0.11, 0.14}, {-0.105, 0.14}};
    constraints::FunctionWorkspace ws;
    for (const double s : {0.0, drawerUpper})
    for (const auto &spot : spots)
        for (const double yaw : {0.0, M_PI / 4})
            for (const bool lying : {false, true})
            {
                const Eigen::Quaterniond r = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, ez)) *
                                             (lying ? Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, ey))
                                                    : Eigen::Quaterniond::Identity());
                const double height = (lying ? 0.03 : 0.05) + margin;
                Eigen::VectorXd q = d.configuration({{"cabinet/drawer_joint", s}});
                setFloating(d, q, "box", Eigen::Vector3d(0.02 + s + spot.x(), spot.y(), 0.415 + height), r);
                collision::CollisionReport report;
                const std::string what = "drawer at " + std::to_string(s) + ", box at (" + std::to_string(spot.x()) + ", " + std::to_string(spot.y()) +
                                         ") yaw " + std::to_string(yaw) + (lying ? " lying" : " upright");
                EXPECT_TRUE(checker.isValid(q, &report)) << what << ": " << report.message;
                // It is placed on drawer_bottom (the second support), face to face, inside.
                const auto c = placement.function->closestContact(q, ws);
                EXPECT_EQ(placement.function->supportPolygons()[static_cast<std::size_t>(c.support)].name,
                          "cabinet/drawer_bottom")
                    << what;
                EXPECT_TRUE(c.inside) << what;
                EXPECT_NEAR(c.v.x(), margin, 1e-9) << what;
                EXPECT_LT(c.omega.tail<2>().norm(), 1e-9) << what;
            }
    // Control: the box pushed 2 cm into the drawer's +y wall collides.
    const double s = drawerUpper;
    const Eigen::Vector3d drawer(0.02 + s, 0, 0.415);
    Eigen::VectorXd q = d.configuration({{"cabinet/drawer_joint", s}});
    setFloating(d, q, "box", drawer + Eigen::Vector3d(0, 0.21 - 0.03 + 0.02, 0.05 + margin));
    EXPECT_FALSE(checker.isValid(q));
}
