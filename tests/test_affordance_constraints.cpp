/* Tests of affordance/ManipulationConstraints.h (thesis Sec. 4.1.1–4.1.2, Eq. 4.1–4.11) on small
 * devices built from URDF strings, with values computed by hand from the frame conventions:
 *  (a) contact polygons and the placement function: the polygon frames and 2-D vertices; a box
 *      resting on a table (value zero, parametrization = position and yaw on the table), lifted,
 *      tilted, off an edge, off a corner; the closest pair among two object polygons and two
 *      supports; makePlacementConstraints (names, right-hand sides, δ); bad input;
 *  (b) Jacobians of both outputs against central finite differences on the Lie group, in the
 *      three regions of the support's plane (inside, edge, vertex), and with the support on a
 *      prismatic "drawer" (the drawer's column, values that follow the drawer);
 *  (c) grasp constraints for every handle type: exact grasp, free rotation / translation along
 *      the handle's Z, pre-grasp at δ along the gripper's X, parametrization rows, and the error
 *      Jacobians against finite differences. */
#include <ompl_manip/affordance/ManipulationConstraints.h>
#include <ompl_manip/constraints/Constraint.h>
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/graph/ConstraintGraph.h>
#include <ompl_manip/model/Device.h>

#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using namespace ompl_manip;
using namespace ompl_manip::affordance;
using constraints::Constraint;
using constraints::FunctionWorkspace;
using model::Device;
using model::DeviceBuilder;
using model::DeviceConstPtr;
using model::RootJoint;
using model::Transform;
using testing::HasSubstr;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();
    const double s2 = std::sqrt(2.0);
    constexpr double kExact = 1e-9;   // values computed by hand
    constexpr double kStep = 1e-6;    // finite-difference step
    constexpr double kRelTol = 1e-5;  // ‖J - J_fd‖_F ≤ kRelTol · max(1, ‖J‖_F)
    constexpr double kHalf = 0.05;    // half side of the box

    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;
    using V3 = Eigen::Vector3d;
    using V2 = Eigen::Vector2d;

    Eigen::Matrix3d Raxis(const V3 &axis, double a)
    {
        return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
    }
    Eigen::Matrix3d Rz(double a)
    {
        return Raxis(V3::UnitZ(), a);
    }
    Eigen::Matrix3d Rx(double a)
    {
        return Raxis(V3::UnitX(), a);
    }
    Transform translation(const V3 &p)
    {
        return Transform(Eigen::Matrix3d::Identity(), p);
    }
    Transform rotation(const Eigen::Matrix3d &R)
    {
        return Transform(R, V3::Zero());
    }

    std::string bodyUrdf(const std::string &robot)
    {
        return "<robot name='" + robot + "'><link name='base_link'><inertial><mass value='1'/>"
               "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link></robot>";
    }

    /* A cabinet whose "drawer" link slides along the cabinet's x axis, 0.5 m above its base. */
    const char *kCabinetUrdf = R"(<robot name="cabinet">
  <link name="base_link"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="drawer"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="slide" type="prismatic">
    <parent link="base_link"/><child link="drawer"/>
    <origin xyz="0 0 0.5"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.4" effort="1" velocity="1"/>
  </joint>
</robot>)";

    /* A square of side 2h centred at (cx, cy) at height z: `up`, counter-clockwise seen from +Z
       (normal +Z) from the vertex (+h, +h); else clockwise (normal -Z) from (-h, -h). */
    ContactSurface square(const std::string &name, const std::string &link, double cx, double cy, double z,
                          double h, bool up, double clearance = 0.0)
    {
        ContactSurface s;
        s.name = name;
        s.link = link;
        s.clearance = clearance;
        if (up)  // first vertex (+h, +h)
            s.vertices = {V3(cx + h, cy + h, z), V3(cx - h, cy + h, z), V3(cx - h, cy - h, z), V3(cx + h, cy - h, z)};
        else  // first vertex (-h, -h), clockwise from above
            s.vertices = {V3(cx - h, cy - h, z), V3(cx - h, cy + h, z), V3(cx + h, cy + h, z), V3(cx + h, cy - h, z)};
        return s;
    }

    /* The q coordinates of the floating root joint of the model whose root link is `link`. */
    int rootIndex(const Device &d, const std::string &link)
    {
        return d.joints()[d.links()[d.linkIndex(link)].parentJoint].iq;
    }
    int rootVelocityIndex(const Device &d, const std::string &link)
    {
        return d.joints()[d.links()[d.linkIndex(link)].parentJoint].iv;
    }
    void setBody(const Device &d, Vec &q, const std::string &link, const Transform &T)
    {
        const int iq = rootIndex(d, link);
        q.segment<3>(iq) = T.p;
        q.segment<4>(iq + 3) = Eigen::Quaterniond(T.R).coeffs();
    }

    Vec valueAt(const constraints::DifferentiableFunction &f, FunctionWorkspace &ws, const Vec &q)
    {
        Vec v(f.outputSize());
        f.compute(q, ws, v, nullptr);
        return v;
    }
    Mat jacobianAt(const constraints::DifferentiableFunction &f, FunctionWorkspace &ws, const Vec &q)
    {
        Vec v(f.outputSize());
        Mat J(f.outputDerivativeSize(), f.inputDerivativeSize());
        Eigen::Ref<Mat> r(J);
        f.compute(q, ws, v, &r);
        return J;
    }

    /* Central differences of a vector-valued map of q along q ⊕ ±h e_k. */
    Mat fdJacobian(const model::ConfigurationSpace &space, const Vec &q, int rows,
                   const std::function<Vec(const Vec &)> &f)
    {
        Mat J(rows, space.nv());
        Vec dq = Vec::Zero(space.nv()), qp(space.nq()), qm(space.nq());
        for (int k = 0; k < space.nv(); ++k)
        {
            dq.setZero();
            dq[k] = kStep;
            space.integrate(q, dq, qp);
            dq[k] = -kStep;
            space.integrate(q, dq, qm);
            J.col(k) = (f(qp) - f(qm)) / (2.0 * kStep);
        }
        return J;
    }

    ::testing::AssertionResult sameJacobian(const Mat &J, const Mat &Jfd, const std::string &what)
    {
        const double err = (J - Jfd).norm() / std::max(1.0, J.norm());
        if (err <= kRelTol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << what << ": relative Jacobian error " << err << "\nJ =\n"
                                             << J << "\nJ_fd =\n"
                                             << Jfd;
    }

    ::testing::AssertionResult functionJacobianMatches(const constraints::DifferentiableFunction &f,
                                                       const model::ConfigurationSpace &space, const Vec &q)
    {
        FunctionWorkspace ws, fdws;
        return sameJacobian(jacobianAt(f, ws, q),
                            fdJacobian(space, q, f.outputSize(), [&](const Vec &x) { return valueAt(f, fdws, x); }),
                            f.name());
    }

    Vec errorAt(const Constraint &c, FunctionWorkspace &ws, const Vec &q, Mat *J = nullptr)
    {
        Vec e(c.size());
        if (J)
        {
            J->resize(c.size(), c.function()->inputDerivativeSize());
            Eigen::Ref<Mat> r(*J);
            c.error(q, c.defaultRightHandSide(), ws, e, &r);
        }
        else
            c.error(q, c.defaultRightHandSide(), ws, e, nullptr);
        return e;
    }

    ::testing::AssertionResult errorJacobianMatches(const Constraint &c, const model::ConfigurationSpace &space,
                                                    const Vec &q)
    {
        FunctionWorkspace ws, fdws;
        Mat J;
        errorAt(c, ws, q, &J);
        return sameJacobian(J, fdJacobian(space, q, c.size(), [&](const Vec &x) { return errorAt(c, fdws, x); }),
                            c.name());
    }

    template <typename A, typename B>
    ::testing::AssertionResult near(const A &actual, const B &expected, double tol = kExact)
    {
        const Mat a = actual, b = expected;
        if (a.rows() == b.rows() && a.cols() == b.cols() && (a - b).cwiseAbs().maxCoeff() <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "\n  actual\n" << a << "\n  expected\n" << b;
    }
    Vec vec(std::initializer_list<double> values)
    {
        Vec v(values.size());
        int i = 0;
        for (double x : values)
            v[i++] = x;
        return v;
    }

    /* Runs f, expects a std::invalid_argument, returns its message. */
    template <typename F>
    std::string invalidArgument(F &&f)
    {
        try
        {
            f();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no std::invalid_argument";
        return "";
    }

    /* ------------------------------------------------------------------ the table scene
       A table (fixed at (0.2, -0.1, 0)) whose top is a 1 m square at z = 0.8 (normal +Z, first
       vertex at (+0.5, +0.5)), a shelf (fixed at (2, 0, 0)) whose top is a 0.6 m square at
       z = 1.2, and a floating 0.1 m box with a bottom square (normal -Z, first vertex (-h, -h))
       and a top square (normal +Z, first vertex (+h, +h)).

       Frames by hand. Table top: origin (0.2, -0.1, 0.8), X = (0, 0, 1), Y = (1, 1, 0)/√2,
       Z = X × Y = (-1, 1, 0)/√2; a world offset (dx, dy) from its centre has (y, z) coordinates
       ((dx + dy)/√2, (dy - dx)/√2). Box bottom, in the box: origin (0, 0, -h), X = (0, 0, -1),
       Y = (-1, -1, 0)/√2, Z = (-1, 1, 0)/√2; turned by π about Z it is (0, 0, 1), (1, 1, 0)/√2,
       (-1, 1, 0)/√2: the table top's axes. So with the box upright and yawed by θ, R = Rx(θ) in
       the table frame, ω = (θ, 0, 0). */
    struct TableScene
    {
        DeviceConstPtr device;
        ContactPolygon table, shelf, boxBottom, boxTop;
        V3 tableCentre{0.2, -0.1, 0.8};
        V3 shelfCentre{2.0, 0.0, 1.2};

        TableScene()
        {
            DeviceBuilder builder = models();
            table = addContactPolygon(builder, "table", square("top", "base_link", 0.0, 0.0, 0.8, 0.5, true, 0.05));
            shelf = addContactPolygon(builder, "shelf", square("top", "base_link", 0.0, 0.0, 1.2, 0.3, true, 0.1));
            boxBottom = addContactPolygon(builder, "box",
                                          square("bottom", "base_link", 0.0, 0.0, -kHalf, kHalf, false, 0.02));
            boxTop = addContactPolygon(builder, "box", square("top", "base_link", 0.0, 0.0, kHalf, kHalf, true, 0.03));
            device = builder.build();
        }

        /* The scene's models, without any contact frame. */
        static DeviceBuilder models()
        {
            DeviceBuilder builder;
            builder.addUrdfModelFromString("table", bodyUrdf("table"), RootJoint::fixed(translation({0.2, -0.1, 0.0})));
            builder.addUrdfModelFromString("shelf", bodyUrdf("shelf"), RootJoint::fixed(translation({2.0, 0.0, 0.0})));
            builder.addUrdfModelFromString("box", bodyUrdf("box"),
                                           RootJoint::floating(V3::Constant(-5.0), V3::Constant(5.0)));
            return builder;
        }

        const model::ConfigurationSpace &space() const
        {
            return device->configurationSpace();
        }

        /* The box with its bottom centroid at `bottom` (world) and rotation R about its origin. */
        Vec boxAt(const V3 &bottom, const Eigen::Matrix3d &R = Eigen::Matrix3d::Identity()) const
        {
            Vec q = space().neutral();
            setBody(*device, q, "box/base_link", Transform(R, bottom - R * V3(0.0, 0.0, -kHalf)));
            return q;
        }

        /* Upright box (yaw θ) resting on the table at the world offset (dx, dy) from the table's
           centre, its bottom `gap` above the top. */
        Vec onTable(double dx, double dy, double gap = 0.0, double yaw = 0.0) const
        {
            return boxAt(tableCentre + V3(dx, dy, gap), Rz(yaw));
        }

        std::shared_ptr<PlacementFunction> function(PlacementFunction::Output output,
                                                    std::vector<ContactPolygon> objects = {},
                                                    std::vector<ContactPolygon> supports = {}) const
        {
            if (objects.empty())
                objects = {boxBottom};
            if (supports.empty())
                supports = {table};
            return std::make_shared<PlacementFunction>("box | test", device, objects, supports, output);
        }
    };

    /* (y, z) coordinates in the table frame of a world offset (dx, dy). */
    V2 tableYZ(double dx, double dy)
    {
        return V2((dx + dy) / s2, (dy - dx) / s2);
    }
}  // namespace

// ==================================================================== (a) polygons and values

TEST(ContactPolygon, FrameAndVertices)
{
    TableScene s;
    const auto &frames = s.device->frames();
    EXPECT_EQ(s.table.name, "table/top");
    EXPECT_EQ(s.boxBottom.name, "box/bottom");
    EXPECT_EQ(s.table.frame, s.device->frameIndex("table/top"));
    EXPECT_EQ(frames[s.table.frame].link, s.device->linkIndex("table/base_link"));
    EXPECT_EQ(frames[s.boxBottom.frame].link, s.device->linkIndex("box/base_link"));
    EXPECT_DOUBLE_EQ(s.table.clearance, 0.05);

    // Table top: origin at the centroid, X the normal, Y towards the first vertex, Z = X × Y.
    const Transform &T = frames[s.table.frame].placement;
    EXPECT_TRUE(near(T.p, V3(0, 0, 0.8)));
    EXPECT_TRUE(near(T.R.col(0), V3(0, 0, 1)));
    EXPECT_TRUE(near(T.R.col(1), V3(1, 1, 0) / s2));
    EXPECT_TRUE(near(T.R.col(2), V3(-1, 1, 0) / s2));
    ASSERT_EQ(s.table.vertices.size(), 4u);
    const double r = 1.0 / s2;  // the half diagonal
    EXPECT_TRUE(near(s.table.vertices[0], V2(r, 0)));
    EXPECT_TRUE(near(s.table.vertices[1], V2(0, r)));
    EXPECT_TRUE(near(s.table.vertices[2], V2(-r, 0)));
    EXPECT_TRUE(near(s.table.vertices[3], V2(0, -r)));

    // Box bottom: normal -Z (outward, down), Y towards (-h, -h).
    const Transform &B = frames[s.boxBottom.frame].placement;
    EXPECT_TRUE(near(B.p, V3(0, 0, -kHalf)));
    EXPECT_TRUE(near(B.R.col(0), V3(0, 0, -1)));
    EXPECT_TRUE(near(B.R.col(1), V3(-1, -1, 0) / s2));
    EXPECT_TRUE(near(B.R.col(2), V3(-1, 1, 0) / s2));
    const double rb = kHalf * s2;
    ASSERT_EQ(s.boxBottom.vertices.size(), 4u);
    EXPECT_TRUE(near(s.boxBottom.vertices[0], V2(rb, 0)));
    EXPECT_TRUE(near(s.boxBottom.vertices[1], V2(0, rb)));
    EXPECT_TRUE(near(s.boxBottom.vertices[2], V2(-rb, 0)));
    EXPECT_TRUE(near(s.boxBottom.vertices[3], V2(0, -rb)));

    // On the built device, the polygon is looked up: the same frame and vertices.
    const std::size_t n = frames.size();
    const ContactSurface top = square("top", "base_link", 0.0, 0.0, 0.8, 0.5, true, 0.05);
    const ContactPolygon again = contactPolygon(*s.device, "table", top);
    EXPECT_EQ(again.frame, s.table.frame);
    EXPECT_EQ(s.device->frames().size(), n);
    ASSERT_EQ(again.vertices.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_TRUE(near(again.vertices[i], s.table.vertices[i]));
    // A contact whose frame was not added while building: the error names the frame.
    const ContactSurface side = square("side", "base_link", 0, 0, 1.0, 0.2, true);
    EXPECT_THAT(invalidArgument([&] { contactPolygon(*s.device, "shelf", side); }), HasSubstr("no frame 'shelf/side'"));
    // The same name with another polygon.
    EXPECT_THROW(contactPolygon(*s.device, "table", square("top", "base_link", 0.0, 0.0, 0.9, 0.5, true)),
                 std::invalid_argument);

    // While building, a second call reuses the frame.
    DeviceBuilder b = TableScene::models();
    const ContactPolygon first = addContactPolygon(b, "table", top);
    const std::size_t m = b.device().frames().size();
    const ContactPolygon second = addContactPolygon(b, "table", top);
    EXPECT_EQ(second.frame, first.frame);
    EXPECT_EQ(b.device().frames().size(), m);

    // Bad input.
    ContactSurface two = square("two", "base_link", 0, 0, 0, 0.1, true);
    two.vertices.resize(2);
    EXPECT_THAT(invalidArgument([&] { addContactPolygon(b, "table", two); }), HasSubstr("table/two"));
    EXPECT_THROW(addContactPolygon(b, "table", square("x", "no_link", 0, 0, 0, 0.1, true)), std::invalid_argument);
    // A contact named after a link: the frame "table/base_link" exists and is not the contact's.
    EXPECT_THAT(invalidArgument([&] {
                    addContactPolygon(b, "table", square("base_link", "base_link", 0, 0, 0.8, 0.5, true));
                }),
                HasSubstr("table/base_link"));
    // The same name with another polygon.
    EXPECT_THROW(addContactPolygon(b, "table", square("top", "base_link", 0.0, 0.0, 0.9, 0.5, true)),
                 std::invalid_argument);
    ContactSurface warped = square("warped", "base_link", 0, 0, 0.8, 0.5, true);
    warped.vertices[2].z() += 0.01;
    EXPECT_THAT(invalidArgument([&] { addContactPolygon(b, "table", warped); }), HasSubstr("planar"));
    EXPECT_EQ(b.device().findFrame("table/warped"), -1) << "a refused polygon adds no frame";
    EXPECT_EQ(b.device().frames().size(), m);
}

TEST(PlacementFunction, RestingInsideWithYaw)
{
    TableScene s;
    const auto place = s.function(PlacementFunction::Output::Placement);
    const auto param = s.function(PlacementFunction::Output::Parametrization);
    EXPECT_EQ(place->outputSize(), 5);
    EXPECT_EQ(param->outputSize(), 3);
    FunctionWorkspace ws;
    const double dx = 0.13, dy = -0.21, yaw = 0.7;
    const V2 c = tableYZ(dx, dy);

    Vec q = s.onTable(dx, dy, 0.0, yaw);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0, 0, 0, 0, 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), yaw})));
    ClosestContact cc = place->closestContact(q, ws);
    EXPECT_TRUE(cc.inside);
    EXPECT_EQ(cc.object, 0);
    EXPECT_EQ(cc.support, 0);
    EXPECT_NEAR(cc.distance, 0.0, kExact);
    EXPECT_TRUE(near(cc.v, V3(0, c.x(), c.y())));
    EXPECT_TRUE(near(cc.omega, V3(yaw, 0, 0)));
    EXPECT_TRUE(near(cc.closest, c));

    // With a gap, and a yaw beyond π/2 (negative yaw too).
    q = s.onTable(dx, dy, 0.004, -2.5);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0.004, 0, 0, 0, 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), -2.5})));

    // Lifted by h: v_x = h, the rest unchanged.
    const double h = 0.23;
    q = s.onTable(dx, dy, h, yaw);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({h, 0, 0, 0, 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), yaw})));
    EXPECT_NEAR(place->closestContact(q, ws).distance, h, kExact);
    // Below the table top (sunk in): v_x < 0, distance |v_x|.
    q = s.onTable(dx, dy, -0.02, yaw);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({-0.02, 0, 0, 0, 0})));
    EXPECT_NEAR(place->closestContact(q, ws).distance, 0.02, kExact);
}

TEST(PlacementFunction, Tilted)
{
    // The box turned by α about the world x axis (about its own origin, h above the table top).
    // In the table frame the world x axis is (0, 1/√2, -1/√2), so ω = α (0, 1/√2, -1/√2); the
    // bottom centroid goes to the origin + Rx(α) (0, 0, -h) = (0, h sin α, -h cos α).
    TableScene s;
    const auto place = s.function(PlacementFunction::Output::Placement);
    const auto param = s.function(PlacementFunction::Output::Parametrization);
    FunctionWorkspace ws;
    const double dx = -0.1, dy = 0.2, alpha = 0.12;
    Vec q = s.space().neutral();
    setBody(*s.device, q, "box/base_link", Transform(Rx(alpha), s.tableCentre + V3(dx, dy, kHalf)));
    const V2 c = tableYZ(dx, dy + kHalf * std::sin(alpha));
    EXPECT_TRUE(near(valueAt(*place, ws, q),
                     vec({kHalf * (1.0 - std::cos(alpha)), 0, 0, alpha / s2, -alpha / s2})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), 0.0})));
    EXPECT_TRUE(near(place->closestContact(q, ws).omega, V3(0, alpha / s2, -alpha / s2)));

    // Tilt and yaw together: R = R_Sᵀ Rx(α) Rz(θ) R_S = Raxis(x_S, α) Rx(θ) with x_S the world
    // x axis in S; compare with the log computed by Eigen.
    const double yaw = 0.4;
    setBody(*s.device, q, "box/base_link", Transform(Rx(alpha) * Rz(yaw), s.tableCentre + V3(dx, dy, kHalf)));
    const Eigen::AngleAxisd aa(Raxis(V3(0, 1, -1), alpha) * Rx(yaw));
    const V3 omega = aa.angle() * aa.axis();
    const Vec v = valueAt(*place, ws, q);
    EXPECT_NEAR(v[3], omega.y(), kExact);
    EXPECT_NEAR(v[4], omega.z(), kExact);
    EXPECT_NEAR(valueAt(*param, ws, q)[2], omega.x(), kExact);
}

TEST(PlacementFunction, OffAnEdgeAndOffACorner)
{
    TableScene s;
    const auto place = s.function(PlacementFunction::Output::Placement);
    const auto param = s.function(PlacementFunction::Output::Parametrization);
    FunctionWorkspace ws;

    // Beyond the edge x = +0.5 of the table: the closest point is (0.5, 0.1), the vector from it
    // (0.2, 0) in the world, ((0.2)/√2, (-0.2)/√2) in the table's (y, z).
    const double gap = 0.01;
    Vec q = s.onTable(0.7, 0.1, gap, 0.3);
    V2 d = tableYZ(0.2, 0.0), c = tableYZ(0.5, 0.1);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({gap, d.x(), d.y(), 0, 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), 0.3})));
    ClosestContact cc = place->closestContact(q, ws);
    EXPECT_FALSE(cc.inside);
    EXPECT_NEAR(cc.distance, std::sqrt(gap * gap + 0.04), kExact);
    EXPECT_TRUE(near(cc.closest, c));

    // Beyond the edge y = -0.5.
    q = s.onTable(-0.25, -0.9, 0.0);
    d = tableYZ(0.0, -0.4);
    c = tableYZ(-0.25, -0.5);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0, d.x(), d.y(), 0, 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), 0})));

    // Near the corner (+0.5, +0.5): the vector from the corner, (0.2, 0.3) in the world.
    q = s.onTable(0.7, 0.8, gap);
    d = tableYZ(0.2, 0.3);
    c = tableYZ(0.5, 0.5);
    EXPECT_TRUE(near(c, V2(1.0 / s2, 0.0)));  // the first vertex
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({gap, d.x(), d.y(), 0, 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), 0})));
    cc = place->closestContact(q, ws);
    EXPECT_FALSE(cc.inside);
    EXPECT_NEAR(cc.distance, std::sqrt(gap * gap + 0.13), kExact);

    // Near the corner (-0.5, +0.5).
    q = s.onTable(-0.6, 0.55, 0.0);
    d = tableYZ(-0.1, 0.05);
    c = tableYZ(-0.5, 0.5);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0, d.x(), d.y(), 0, 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), 0})));

    // Just inside the edge: inside, zero in-plane rows.
    q = s.onTable(0.49, 0.3, 0.0);
    EXPECT_TRUE(place->closestContact(q, ws).inside);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0, 0, 0, 0, 0})));
}

TEST(PlacementFunction, ClosestPairOfSeveral)
{
    TableScene s;
    const auto place = s.function(PlacementFunction::Output::Placement, {s.boxBottom, s.boxTop}, {s.table, s.shelf});
    const auto param =
        s.function(PlacementFunction::Output::Parametrization, {s.boxBottom, s.boxTop}, {s.table, s.shelf});
    FunctionWorkspace ws;

    // On the table: (bottom, table).
    Vec q = s.onTable(0.1, 0.05, 0.0, 0.2);
    ClosestContact cc = place->closestContact(q, ws);
    EXPECT_EQ(cc.object, 0);
    EXPECT_EQ(cc.support, 0);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0, 0, 0, 0, 0})));

    // On the shelf at the offset (0.1, 0.05) from its centre: (bottom, shelf).
    q = s.boxAt(s.shelfCentre + V3(0.1, 0.05, 0.0));
    cc = place->closestContact(q, ws);
    EXPECT_EQ(cc.object, 0);
    EXPECT_EQ(cc.support, 1);
    EXPECT_TRUE(cc.inside);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0, 0, 0, 0, 0})));
    const V2 c = tableYZ(0.1, 0.05);  // the shelf's axes are the table's
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({c.x(), c.y(), 0})));

    // Between them, at (1.25, 0, 1.0) (the bottom polygon only: the top one, facing up, would be
    // nearer the shelf): the table (offset (1.05, 0.1), 0.55 beyond its edge x = 0.7, 0.2 below)
    // is at √(0.2² + 0.55²), the shelf (0.2 above, 0.45 beyond its edge x = 1.7) at
    // √(0.2² + 0.45²): the shelf.
    const auto bottomOnly = s.function(PlacementFunction::Output::Placement, {s.boxBottom}, {s.table, s.shelf});
    q = s.boxAt(V3(1.25, 0.0, 1.0));
    cc = bottomOnly->closestContact(q, ws);
    EXPECT_EQ(cc.support, 1);
    EXPECT_FALSE(cc.inside);
    EXPECT_NEAR(cc.distance, std::sqrt(0.04 + 0.45 * 0.45), kExact);
    const V2 d = tableYZ(-0.45, 0.0);
    EXPECT_TRUE(near(valueAt(*bottomOnly, ws, q), vec({-0.2, d.x(), d.y(), 0, 0})));
    // Nearer the table: the table (0.4 beyond its edge, the shelf 0.6).
    q = s.boxAt(V3(1.1, 0.0, 1.0));
    EXPECT_EQ(bottomOnly->closestContact(q, ws).support, 0);
    EXPECT_NEAR(bottomOnly->closestContact(q, ws).distance, std::sqrt(0.04 + 0.4 * 0.4), kExact);
    // With the top polygon too, the top one (0.1 below the shelf) is the closest.
    cc = place->closestContact(s.boxAt(V3(1.25, 0.0, 1.0)), ws);
    EXPECT_EQ(cc.object, 1);
    EXPECT_EQ(cc.support, 1);
    EXPECT_NEAR(cc.distance, std::sqrt(0.01 + 0.45 * 0.45), kExact);

    // Upside down on the table: the top polygon, whose turned frame is Rx(π/2) from the table's
    // (its Y is (1, 1, 0)/√2 in the box, (1, -1, 0)/√2 after Rx(π), so -Y = the table's Z).
    // boxAt places the bottom centroid, now 2h above the top one.
    q = s.boxAt(s.tableCentre + V3(0.1, 0.05, 2.0 * kHalf), Rx(pi));
    cc = place->closestContact(q, ws);
    EXPECT_EQ(cc.object, 1);
    EXPECT_NEAR(cc.distance, 0.0, kExact);
    EXPECT_TRUE(near(valueAt(*place, ws, q), vec({0, 0, 0, 0, 0})));
    const V2 ct = tableYZ(0.1, 0.05);
    EXPECT_TRUE(near(valueAt(*param, ws, q), vec({ct.x(), ct.y(), pi / 2})));
}

// A placement parametrization gives coordinates in the frame of the closest support: the box at
// the same offset from the table's centre and from the shelf's has the same value on both (the
// shelf's axes are the table's). The leaf piece (the closest pair) tells them apart; the function
// restricted to a piece measures against that pair wherever the box is.
TEST(PlacementFunction, LeafPieceTellsTheSupportWhereValuesAlias)
{
    TableScene s;
    const auto param = s.function(PlacementFunction::Output::Parametrization, {s.boxBottom}, {s.table, s.shelf});
    FunctionWorkspace ws;
    const Vec onTable = s.onTable(0.1, 0.05), onShelf = s.boxAt(s.shelfCentre + V3(0.1, 0.05, 0.0));
    const V2 c = tableYZ(0.1, 0.05);
    EXPECT_TRUE(near(valueAt(*param, ws, onTable), vec({c.x(), c.y(), 0})));
    EXPECT_TRUE(near(valueAt(*param, ws, onShelf), vec({c.x(), c.y(), 0})));
    // Pairs are numbered object × support, support fastest: (bottom, table) 0, (bottom, shelf) 1.
    EXPECT_EQ(param->leafPiece(onTable, ws), 0);
    EXPECT_EQ(param->leafPiece(onShelf, ws), 1);
    constraints::ConstraintSet set;
    set.add(std::make_shared<Constraint>(param));
    EXPECT_EQ(set.leafPieces(onTable, ws), std::vector<int>{0});
    EXPECT_EQ(set.leafPieces(onShelf, ws), std::vector<int>{1});

    const auto onShelfOnly = param->restrictedToLeafPiece(1);
    ASSERT_TRUE(onShelfOnly);
    EXPECT_TRUE(near(valueAt(*onShelfOnly, ws, onShelf), valueAt(*param, ws, onShelf)));
    // On the table, the restriction still measures against the shelf: the box's centroid clamped to
    // the shelf's square, far from the table's value.
    EXPECT_GT((valueAt(*onShelfOnly, ws, onTable) - valueAt(*param, ws, onTable)).norm(), 0.1);
    EXPECT_TRUE(near(valueAt(*param->restrictedToLeafPiece(0), ws, onTable), valueAt(*param, ws, onTable)));
    EXPECT_FALSE(param->restrictedToLeafPiece(-1));
    EXPECT_FALSE(param->restrictedToLeafPiece(2));
}

// The same on a graph: a state "placed" (on the table or the shelf) and its loop, parametrized by
// where the box lies. Equal leaf values on two supports are not one leaf, and a target projected
// onto the leaf of a configuration on the shelf lands on the shelf even from the table, where the
// unrestricted parametrization already has the leaf's value.
TEST(PlacementFunction, LeavesOnTwoSupportsAreDistinctInTheGraph)
{
    const auto param = [](const PlacementConstraints &c) { return c.parametrization->function(); };
    TableScene s;
    const PlacementConstraints pc = makePlacementConstraints(s.device, "box", {s.boxBottom}, {s.table, s.shelf}, 0.0);
    auto graph = std::make_shared<graph::ConstraintGraph>(
        std::shared_ptr<const model::ConfigurationSpace>(s.device, &s.device->configurationSpace()));
    constraints::ConstraintSet validation, parametrization;
    validation.add(pc.placement);
    parametrization.add(pc.parametrization);
    const int placed = graph->addState("placed", validation);
    const int loop = graph->addTransition("slide", placed, placed, placed, parametrization);
    FunctionWorkspace ws;
    const Vec onTable = s.onTable(0.1, 0.05), onShelf = s.boxAt(s.shelfCentre + V3(0.1, 0.05, 0.0));
    ASSERT_TRUE(graph->contains(placed, onTable, ws));
    ASSERT_TRUE(graph->contains(placed, onShelf, ws));
    EXPECT_TRUE(near(graph->leafOf(loop, onTable, ws), graph->leafOf(loop, onShelf, ws)));
    EXPECT_FALSE(graph->sameLeaf(loop, onTable, onShelf, ws));
    EXPECT_TRUE(graph->sameLeaf(loop, onShelf, onShelf, ws));
    EXPECT_FALSE(graph->admits(loop, {onShelf, onTable}, ws));

    // From the box in the air at (1.1, 0, 1.0), nearer the table (0.4 m beyond its edge, the shelf
    // 0.6 m: ClosestPairOfSeveral), where the unrestricted parametrization would put it.
    graph::TransitionProjector tp(*graph, loop);
    tp.setLeafFrom(onShelf);
    Vec q = s.boxAt(V3(1.1, 0.0, 1.0));
    ASSERT_EQ(param(pc)->leafPiece(q, ws), 0);
    ASSERT_EQ(tp.projectTarget(q), constraints::SolverStatus::Success);
    EXPECT_TRUE(graph->sameLeaf(loop, onShelf, q, ws));
    // The box at the shelf's pose (its root coordinates), not left on the table.
    EXPECT_LT(s.space().distance(q, onShelf), 1e-6);
}

TEST(PlacementFunction, BadInput)
{
    TableScene s;
    using Output = PlacementFunction::Output;
    EXPECT_THAT(invalidArgument([&] { PlacementFunction("f1", s.device, {}, {s.table}, Output::Placement); }),
                HasSubstr("f1"));
    EXPECT_THAT(invalidArgument([&] { PlacementFunction("f2", s.device, {s.boxBottom}, {}, Output::Placement); }),
                HasSubstr("f2"));
    ContactPolygon bad = s.table;
    bad.frame = 1000;
    std::string msg =
        invalidArgument([&] { PlacementFunction("f3", s.device, {s.boxBottom}, {bad}, Output::Placement); });
    EXPECT_THAT(msg, HasSubstr("f3"));
    EXPECT_THAT(msg, HasSubstr("table/top"));
    bad = s.boxBottom;
    bad.vertices.resize(2);
    msg = invalidArgument([&] { PlacementFunction("f4", s.device, {bad}, {s.table}, Output::Parametrization); });
    EXPECT_THAT(msg, HasSubstr("f4"));
    EXPECT_THAT(msg, HasSubstr("box/bottom"));
    bad = s.table;
    std::swap(bad.vertices[1], bad.vertices[2]);  // a bow tie
    msg = invalidArgument([&] { PlacementFunction("f5", s.device, {s.boxBottom}, {bad}, Output::Placement); });
    EXPECT_THAT(msg, HasSubstr("f5"));
    EXPECT_THAT(msg, HasSubstr("table/top"));
    bad = s.table;
    bad.vertices.insert(bad.vertices.begin() + 1, V2(0.1, 0.1));  // a reflex vertex
    msg = invalidArgument([&] { PlacementFunction("f5", s.device, {s.boxBottom}, {bad}, Output::Placement); });
    EXPECT_THAT(msg, HasSubstr("convex"));
    EXPECT_THROW(PlacementFunction("f6", nullptr, {s.boxBottom}, {s.table}, Output::Placement), std::invalid_argument);
    EXPECT_THROW(makePlacementConstraints(nullptr, "box", {s.boxBottom}, {s.table}, 0.0), std::invalid_argument);
}

TEST(PlacementConstraints, NamesRightHandSidesAndErrors)
{
    TableScene s;
    const double margin = 0.002;
    const PlacementConstraints pc =
        makePlacementConstraints(s.device, "box", {s.boxBottom, s.boxTop}, {s.table, s.shelf}, margin);
    ASSERT_TRUE(pc.placement && pc.preplacement && pc.parametrization && pc.function);
    EXPECT_EQ(pc.placement->name(), "box | placement");
    EXPECT_EQ(pc.preplacement->name(), "box | preplacement");
    EXPECT_EQ(pc.parametrization->name(), "box | placement param");
    EXPECT_EQ(pc.placement->function(), pc.function);
    EXPECT_EQ(pc.function->output(), PlacementFunction::Output::Placement);
    EXPECT_EQ(pc.placement->size(), 5);
    EXPECT_EQ(pc.preplacement->size(), 5);
    EXPECT_EQ(pc.parametrization->size(), 3);
    EXPECT_EQ(pc.function->objectPolygons().size(), 2u);
    EXPECT_EQ(pc.function->supportPolygons().size(), 2u);
    // δ = max object clearance (0.03) + max support clearance (0.1).
    const double delta = 0.13;
    EXPECT_TRUE(near(pc.placement->defaultRightHandSide(), vec({margin, 0, 0, 0, 0})));
    EXPECT_TRUE(near(pc.preplacement->defaultRightHandSide(), vec({margin + delta, 0, 0, 0, 0})));
    EXPECT_TRUE(near(pc.parametrization->defaultRightHandSide(), vec({0, 0, 0})));

    FunctionWorkspace ws;
    // Resting `margin` above the table: placement satisfied, pre-placement off by -δ.
    Vec q = s.onTable(0.1, -0.2, margin, 0.5);
    EXPECT_TRUE(near(errorAt(*pc.placement, ws, q), vec({0, 0, 0, 0, 0})));
    EXPECT_TRUE(near(errorAt(*pc.preplacement, ws, q), vec({-delta, 0, 0, 0, 0})));
    const V2 c = tableYZ(0.1, -0.2);
    EXPECT_TRUE(near(errorAt(*pc.parametrization, ws, q), vec({c.x(), c.y(), 0.5})));
    // δ higher: the pre-placement is satisfied.
    q = s.onTable(0.1, -0.2, margin + delta, 0.5);
    EXPECT_TRUE(near(errorAt(*pc.preplacement, ws, q), vec({0, 0, 0, 0, 0})));
    EXPECT_TRUE(near(errorAt(*pc.placement, ws, q), vec({delta, 0, 0, 0, 0})));
    EXPECT_TRUE(errorJacobianMatches(*pc.placement, s.space(), q));
    EXPECT_TRUE(errorJacobianMatches(*pc.parametrization, s.space(), q));

    // Box-wide constant of a piece: the largest Appendix-A bound K over the pairs (all four pairs
    // are the box's floating joint against a static frame: compare with the relative
    // transformation) composed with the log at θ = π: g(π) K + K_D(π) g(π) N², g(π) = π/2,
    // K_D(π) = ½ + π/4 (b(π) = 1/π², b'(π) = 1/(4π) − 2/π³), N² = 3 (the free joint's I₃).
    double K = 0.0;
    for (const auto *m : {&s.boxBottom, &s.boxTop})
        for (const auto *sp : {&s.table, &s.shelf})
        {
            const constraints::RelativeTransformation T("T", s.device, sp->frame, m->frame);
            K = std::max(K, T.lipschitzConstant());
        }
    EXPECT_GT(K, 0.0);
    EXPECT_NEAR(pc.function->lipschitzConstant(), 0.5 * M_PI * (K + (0.5 + 0.25 * M_PI) * 3.0), 1e-9);
    EXPECT_TRUE(pc.function->lipschitzIsBound());
}

// ==================================================================== (b) Jacobians

namespace
{
    enum class Region
    {
        Inside,
        Edge,
        Vertex
    };

    /* A random box pose whose bottom centroid projects into `region` of the table top (at least
       0.05 m from the region's boundaries), with a random rotation of angle < 2.5 and a random
       height in [-0.1, 0.3]. Returns the closest point c expected in the table frame's (y, z). */
    Vec sampleInRegion(const TableScene &s, ompl::RNG &rng, Region region, V2 &expectedClosest)
    {
        // A world offset (dx, dy) from the table's centre, and its clamp, in the frame of one of
        // the four sides (k quarter turns).
        double dx = 0.0, dy = 0.0, cx = 0.0, cy = 0.0;
        switch (region)
        {
            case Region::Inside:
                dx = rng.uniformReal(-0.45, 0.45);
                dy = rng.uniformReal(-0.45, 0.45);
                cx = dx, cy = dy;
                break;
            case Region::Edge:
                dx = 0.5 + rng.uniformReal(0.05, 0.4);
                dy = rng.uniformReal(-0.45, 0.45);
                cx = 0.5, cy = dy;
                break;
            case Region::Vertex:
                dx = 0.5 + rng.uniformReal(0.05, 0.4);
                dy = 0.5 + rng.uniformReal(0.05, 0.4);
                cx = 0.5, cy = 0.5;
                break;
        }
        const Eigen::Matrix2d turn = Eigen::Rotation2Dd(0.5 * pi * rng.uniformInt(0, 3)).toRotationMatrix();
        const V2 d = turn * V2(dx, dy), c = turn * V2(cx, cy);
        expectedClosest = tableYZ(c.x(), c.y());
        V3 axis;
        for (int i = 0; i < 3; ++i)
            axis[i] = rng.gaussian01();
        const Eigen::Matrix3d R = Raxis(axis, rng.uniformReal(0.0, 2.5));
        return s.boxAt(s.tableCentre + V3(d.x(), d.y(), rng.uniformReal(-0.1, 0.3)), R);
    }
}  // namespace

TEST(PlacementJacobian, InsideEdgeAndVertexRegions)
{
    TableScene s;
    const auto place = s.function(PlacementFunction::Output::Placement);
    const auto param = s.function(PlacementFunction::Output::Parametrization);
    ompl::RNG rng(42);
    FunctionWorkspace ws;
    for (Region region : {Region::Inside, Region::Edge, Region::Vertex})
        for (int i = 0; i < 30; ++i)
        {
            V2 c;
            const Vec q = sampleInRegion(s, rng, region, c);
            const ClosestContact cc = place->closestContact(q, ws);
            EXPECT_EQ(cc.inside, region == Region::Inside);
            EXPECT_TRUE(near(cc.closest, c)) << "region " << static_cast<int>(region) << " sample " << i;
            EXPECT_TRUE(functionJacobianMatches(*place, s.space(), q))
                << "region " << static_cast<int>(region) << " sample " << i;
            EXPECT_TRUE(functionJacobianMatches(*param, s.space(), q))
                << "region " << static_cast<int>(region) << " sample " << i;
        }
}

TEST(PlacementJacobian, RegionStructure)
{
    // The in-plane rows of each region: zero inside (placement) / dQ (parametrization); on an
    // edge, rank one along the edge's normal / direction; at a vertex dQ / zero.
    TableScene s;
    const auto place = s.function(PlacementFunction::Output::Placement);
    const auto param = s.function(PlacementFunction::Output::Parametrization);
    FunctionWorkspace ws;
    // Box upright: moving it along world x moves Q by (1, -1)/√2 per m.
    const int ix = rootVelocityIndex(*s.device, "box/base_link");
    Mat J = jacobianAt(*place, ws, s.onTable(0.1, 0.1));
    EXPECT_TRUE(near(J.middleRows(1, 2), Mat::Zero(2, s.device->nv())));
    J = jacobianAt(*param, ws, s.onTable(0.1, 0.1));
    EXPECT_TRUE(near(J.block(0, ix, 2, 1), V2(1, -1) / s2));
    // Beyond x = 0.5: (d_y, d_z) follows x (the edge normal in the world), c does not.
    J = jacobianAt(*place, ws, s.onTable(0.7, 0.1));
    EXPECT_TRUE(near(J.block(1, ix, 2, 1), V2(1, -1) / s2));
    EXPECT_TRUE(near(J.block(1, ix + 1, 2, 1), V2::Zero()));
    J = jacobianAt(*param, ws, s.onTable(0.7, 0.1));
    EXPECT_TRUE(near(J.block(0, ix, 2, 1), V2::Zero()));
    EXPECT_TRUE(near(J.block(0, ix + 1, 2, 1), V2(1, 1) / s2));
    // Beyond the corner: the vertex is fixed.
    J = jacobianAt(*param, ws, s.onTable(0.7, 0.8));
    EXPECT_TRUE(near(J.topRows(2), Mat::Zero(2, s.device->nv())));
    J = jacobianAt(*place, ws, s.onTable(0.7, 0.8));
    EXPECT_TRUE(near(J.block(1, ix, 2, 1), V2(1, -1) / s2));
    EXPECT_TRUE(near(J.block(1, ix + 1, 2, 1), V2(1, 1) / s2));
}

TEST(PlacementJacobian, SeveralPairs)
{
    TableScene s;
    const auto place = s.function(PlacementFunction::Output::Placement, {s.boxBottom, s.boxTop}, {s.table, s.shelf});
    const auto param =
        s.function(PlacementFunction::Output::Parametrization, {s.boxBottom, s.boxTop}, {s.table, s.shelf});
    for (const Vec &q : {s.boxAt(s.shelfCentre + V3(0.1, 0.05, 0.02), Raxis(V3(1, 2, 3), 0.3)),
                         s.boxAt(V3(1.25, 0.1, 1.3), Raxis(V3(-1, 0, 2), 0.6)),
                         s.boxAt(s.tableCentre + V3(0.3, 0.05, 0.12), Rx(pi - 0.3))})
    {
        EXPECT_TRUE(functionJacobianMatches(*place, s.space(), q));
        EXPECT_TRUE(functionJacobianMatches(*param, s.space(), q));
    }
}

namespace
{
    /* A cabinet at (1, 1, 0) turned by π/2 about Z (its drawer slides along the world y axis),
       the drawer's bottom a 0.4 m square at the drawer link's origin (0.5 m up), and the box.
       Drawer frame: origin (1, 1 + s, 0.5), X = (0, 0, 1), Y = Rz(π/2) (1, 1, 0)/√2 =
       (-1, 1, 0)/√2, Z = X × Y = (-1, -1, 0)/√2. */
    struct DrawerScene
    {
        DeviceConstPtr device;
        ContactPolygon drawer, boxBottom;
        int slide{-1};

        DrawerScene()
        {
            DeviceBuilder builder;
            builder.addUrdfModelFromString("cabinet", kCabinetUrdf,
                                           RootJoint::fixed(Transform(Rz(pi / 2), V3(1.0, 1.0, 0.0))));
            builder.addUrdfModelFromString("box", bodyUrdf("box"),
                                           RootJoint::floating(V3::Constant(-5.0), V3::Constant(5.0)));
            drawer = addContactPolygon(builder, "cabinet", square("bottom", "drawer", 0.0, 0.0, 0.0, 0.2, true));
            boxBottom =
                addContactPolygon(builder, "box", square("bottom", "base_link", 0.0, 0.0, -kHalf, kHalf, false));
            device = builder.build();
            slide = device->joints()[device->jointIndex("cabinet/slide")].iq;
        }
        const model::ConfigurationSpace &space() const
        {
            return device->configurationSpace();
        }
        /* Drawer opened by s, box upright with its bottom centroid at `bottom`. */
        Vec at(double s, const V3 &bottom, const Eigen::Matrix3d &R = Eigen::Matrix3d::Identity()) const
        {
            Vec q = space().neutral();
            q[slide] = s;
            setBody(*device, q, "box/base_link", Transform(R, bottom - R * V3(0.0, 0.0, -kHalf)));
            return q;
        }
        /* (y, z) in the drawer frame of a world offset (dx, dy) from its centre. */
        static V2 yz(double dx, double dy)
        {
            return V2((dy - dx) / s2, (-dx - dy) / s2);
        }
    };
}  // namespace

TEST(PlacementFunction, SupportOnADrawer)
{
    DrawerScene d;
    using Output = PlacementFunction::Output;
    PlacementFunction place("drawer place", d.device, {d.boxBottom}, {d.drawer}, Output::Placement);
    PlacementFunction param("drawer param", d.device, {d.boxBottom}, {d.drawer}, Output::Parametrization);
    FunctionWorkspace ws;

    // The box resting at the offset (0.05, -0.03) from the drawer's centre, drawer open by 0.1.
    const V3 box(1.05, 1.0 + 0.1 - 0.03, 0.5);
    Vec q = d.at(0.1, box);
    EXPECT_TRUE(near(valueAt(place, ws, q), vec({0, 0, 0, 0, 0})));
    V2 c = DrawerScene::yz(0.05, -0.03);
    // The box's turned bottom frame is (0, 0, 1), (1, 1, 0)/√2, (-1, 1, 0)/√2 in the world;
    // the drawer's is Rz(π/2) of it, so R = Rx(-π/2) in the drawer frame.
    EXPECT_TRUE(near(valueAt(param, ws, q), vec({c.x(), c.y(), -pi / 2})));

    // Opening the drawer by 0.15 more moves the drawer under the box: the offset becomes
    // (0.05, -0.18), c changes by -0.15 (Y_S·e_y, Z_S·e_y) = (-0.15, 0.15)/√2.
    q = d.at(0.25, box);
    c = DrawerScene::yz(0.05, -0.18);
    EXPECT_TRUE(near(valueAt(place, ws, q), vec({0, 0, 0, 0, 0})));
    EXPECT_TRUE(near(valueAt(param, ws, q), vec({c.x(), c.y(), -pi / 2})));
    EXPECT_TRUE(near(c - DrawerScene::yz(0.05, -0.03), V2(-0.15 / s2, 0.15 / s2)));
    // Opening it to 0.4 leaves the box beyond the drawer's edge y = -0.2 (offset y -0.33).
    q = d.at(0.4, box);
    const V2 dd = DrawerScene::yz(0.0, -0.13);
    c = DrawerScene::yz(0.05, -0.2);
    EXPECT_TRUE(near(valueAt(place, ws, q), vec({0, dd.x(), dd.y(), 0, 0})));
    EXPECT_TRUE(near(valueAt(param, ws, q), vec({c.x(), c.y(), -pi / 2})));
    EXPECT_FALSE(place.closestContact(q, ws).inside);
    // The box moving with the drawer keeps every value.
    q = d.at(0.3, box + V3(0.0, 0.2, 0.0));
    c = DrawerScene::yz(0.05, -0.03);
    EXPECT_TRUE(near(valueAt(param, ws, q), vec({c.x(), c.y(), -pi / 2})));

    // The drawer's column: dc/ds = -R_Sᵀ e_y restricted to (y, z) = (-1, 1)/√2 inside; v_x, d
    // and ω do not change.
    const int iv = d.device->joints()[d.device->jointIndex("cabinet/slide")].iv;
    q = d.at(0.1, box);
    Mat J = jacobianAt(param, ws, q);
    EXPECT_TRUE(near(J.col(iv), vec({-1.0 / s2, 1.0 / s2, 0.0})));
    J = jacobianAt(place, ws, q);
    EXPECT_TRUE(near(J.col(iv), vec({0, 0, 0, 0, 0})));
    // Beyond the edge the drawer moves d_y, d_z along the edge normal (here all of -R_Sᵀ e_y).
    J = jacobianAt(place, ws, d.at(0.4, box));
    EXPECT_TRUE(near(J.col(iv), vec({0, -1.0 / s2, 1.0 / s2, 0, 0})));

    // Finite differences at random configurations (drawer anywhere, box tilted, three regions).
    ompl::RNG rng(5);
    for (int i = 0; i < 40; ++i)
    {
        const double s = rng.uniformReal(0.05, 0.35);
        V2 off;
        switch (i % 3)
        {
            case 0:
                off = V2(rng.uniformReal(-0.15, 0.15), rng.uniformReal(-0.15, 0.15));
                break;
            case 1:
                off = V2(rng.uniformReal(0.25, 0.5), rng.uniformReal(-0.15, 0.15));
                break;
            default:
                off = V2(rng.uniformReal(0.25, 0.5), rng.uniformReal(0.25, 0.5));
                break;
        }
        q = d.at(s, V3(1.0 + off.x(), 1.0 + s + off.y(), 0.5 + rng.uniformReal(-0.05, 0.2)),
                 Rz(pi / 2) * Raxis(V3(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()),
                                    rng.uniformReal(0.0, 2.0)));  // ‖ω‖ < 2 in the drawer frame
        EXPECT_EQ(place.closestContact(q, ws).inside, i % 3 == 0);
        EXPECT_TRUE(functionJacobianMatches(place, d.space(), q)) << "sample " << i;
        EXPECT_TRUE(functionJacobianMatches(param, d.space(), q)) << "sample " << i;
    }
}

TEST(PlacementLipschitz, SegmentConstantHoldsOnEachPiece)
{
    // A box near a tray, both free-floating and turned anyhow (‖ω‖ < 2.5): along q ⊕ s v, as long
    // as the piece (closest pair, region of Q) stays that of q, the change of the placement
    // Jacobian never exceeds K s ‖v‖ with K = segmentLipschitzConstant(q, v) (Appendix A of the
    // pair with the distances at q, composed with J_l⁻¹(ω)); a piece change is reported by piece().
    DeviceBuilder builder;
    const RootJoint free = RootJoint::floating(V3::Constant(-3.0), V3::Constant(3.0));
    builder.addUrdfModelFromString("tray", bodyUrdf("tray"), free);
    builder.addUrdfModelFromString("box", bodyUrdf("box"), free);
    const ContactPolygon tray = addContactPolygon(builder, "tray", square("top", "base_link", 0.05, -0.02, 0.01, 0.2, true));
    const ContactPolygon bottom =
        addContactPolygon(builder, "box", square("bottom", "base_link", 0.0, 0.0, -kHalf, kHalf, false));
    const DeviceConstPtr device = builder.build();
    const auto &space = device->configurationSpace();
    for (auto output : {PlacementFunction::Output::Placement, PlacementFunction::Output::Parametrization})
    {
        PlacementFunction place("tray place", device, {bottom}, {tray}, output);
        EXPECT_TRUE(place.lipschitzIsBound());
        EXPECT_TRUE(place.isPiecewise());
        std::vector<bool> mask;
        place.velocityDependency(mask);
        ompl::RNG rng(17);
        FunctionWorkspace ws, measureWs;
        int segments = 0, pieceChanges = 0, refused = 0;
        double worst = 0.0;
        Vec qs(space.nq());
        for (int i = 0; i < 60; ++i)
        {
            const Transform T(Raxis(V3(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()), rng.uniformReal(0.0, pi)),
                              V3(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(-1, 1)));
            const V3 offset(rng.uniformReal(-0.05, 0.2), rng.uniformReal(-0.4, 0.4), rng.uniformReal(-0.4, 0.4));
            const Eigen::Matrix3d turn = Raxis(V3(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()),
                                               rng.uniformReal(0.0, 2.5));
            const Transform S = T * device->frames()[tray.frame].placement;
            const Transform Mturned = S * Transform(turn, offset);
            const Transform M(Mturned.R * Rz(pi), Mturned.p);
            Vec q = space.neutral();
            setBody(*device, q, "tray/base_link", T);
            setBody(*device, q, "box/base_link", M * device->frames()[bottom.frame].placement.inverse());
            const Mat J0 = jacobianAt(place, measureWs, q);
            const int piece = place.piece(q, ws);
            for (double length : {1e-3, 1e-2, 0.1, 0.5})
            {
                Vec v(space.nv());
                for (int k = 0; k < space.nv(); ++k)
                    v[k] = mask[static_cast<std::size_t>(k)] ? rng.gaussian01() : 0.0;
                v *= length / v.norm();
                const double K = place.segmentLipschitzConstant(q, v, ws);
                ASSERT_GE(K, 0.0);
                if (std::isinf(K))
                {
                    ++refused;
                    continue;
                }
                ++segments;
                for (int k = 1; k <= 24; ++k)
                {
                    const double t = k / 24.0;
                    space.integrate(q, t * v, qs);
                    if (place.piece(qs, ws) != piece)
                    {
                        ++pieceChanges;
                        break;  // the constant holds on the piece of q only
                    }
                    const double change = (jacobianAt(place, measureWs, qs) - J0).norm() / (t * length);
                    worst = std::max(worst, change / K);
                    EXPECT_LE(change, K * (1 + 1e-9) + 1e-9) << "sample " << i << ", length " << length << ", s " << t;
                }
            }
        }
        std::printf("[ placement K ] %d segments, %d refused (cut locus), %d left their piece, max measured/K = %.3f\n",
                    segments, refused, pieceChanges, worst);
        EXPECT_GT(segments, 150);
        EXPECT_GT(pieceChanges, 0);
        EXPECT_GT(worst, 0.05);  // the measure measures something
    }
}

TEST(PlacementJacobian, SupportOnAFloatingTray)
{
    // The support itself turns and translates (a tray carried around): the linear rows include
    // the (o_M - o_S) × ω_S term of the support's rotation.
    DeviceBuilder builder;
    const RootJoint free = RootJoint::floating(V3::Constant(-3.0), V3::Constant(3.0));
    builder.addUrdfModelFromString("tray", bodyUrdf("tray"), free);
    builder.addUrdfModelFromString("box", bodyUrdf("box"), free);
    const ContactPolygon tray =
        addContactPolygon(builder, "tray", square("top", "base_link", 0.05, -0.02, 0.01, 0.2, true));
    const ContactPolygon bottom =
        addContactPolygon(builder, "box", square("bottom", "base_link", 0.0, 0.0, -kHalf, kHalf, false));
    const DeviceConstPtr device = builder.build();
    using Output = PlacementFunction::Output;
    PlacementFunction place("tray place", device, {bottom}, {tray}, Output::Placement);
    PlacementFunction param("tray param", device, {bottom}, {tray}, Output::Parametrization);
    const auto &space = device->configurationSpace();
    ompl::RNG rng(9);
    FunctionWorkspace ws;
    int inside = 0, outside = 0;
    for (int i = 0; i < 60; ++i)
    {
        // Tray anywhere, turned anyhow; the box within 0.5 m of it and turned by < 2 rad from
        // the tray (so that ‖ω‖ < 2: far from the log's cut at π).
        const Transform T(Raxis(V3(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()), rng.uniformReal(0.0, pi)),
                          V3(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(-1, 1)));
        const V3 offset(rng.uniformReal(-0.05, 0.2), rng.uniformReal(-0.4, 0.4), rng.uniformReal(-0.4, 0.4));
        const Eigen::Matrix3d turn = Raxis(V3(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()),
                                           rng.uniformReal(0.0, 2.0));
        // The box's turned bottom frame is the tray frame times `turn`, its centroid at `offset`
        // in the tray frame.
        const Transform S = T * device->frames()[tray.frame].placement;
        const Transform Mlocal = device->frames()[bottom.frame].placement;
        const Transform Mturned = S * Transform(turn, offset);
        const Transform M(Mturned.R * Rz(pi), Mturned.p);
        Vec q = space.neutral();
        setBody(*device, q, "tray/base_link", T);
        setBody(*device, q, "box/base_link", M * Mlocal.inverse());
        const ClosestContact cc = place.closestContact(q, ws);
        EXPECT_TRUE(near(cc.v, offset));
        const Eigen::AngleAxisd aa(turn);
        EXPECT_TRUE(near(cc.omega, aa.angle() * aa.axis()));
        // Skip the few samples within 1 mm of a region boundary (there the finite differences
        // straddle two pieces): near an edge's line, or near the normal line through a vertex.
        const V2 Q(offset.y(), offset.z());
        bool nearBoundary = false;
        for (std::size_t k = 0; k < tray.vertices.size(); ++k)
        {
            const V2 a = tray.vertices[k], b = tray.vertices[(k + 1) % tray.vertices.size()];
            const double length = (b - a).norm();
            const V2 u = (b - a) / length, n(-u.y(), u.x());
            const double along = (Q - a).dot(u), across = (Q - a).dot(n);
            nearBoundary = nearBoundary || std::abs(across) < 1e-3 || std::abs(along) < 1e-3 ||
                           std::abs(along - length) < 1e-3;
        }
        if (nearBoundary)
            continue;
        (cc.inside ? inside : outside) += 1;
        EXPECT_TRUE(functionJacobianMatches(place, space, q)) << "sample " << i;
        EXPECT_TRUE(functionJacobianMatches(param, space, q)) << "sample " << i;
    }
    EXPECT_GT(inside, 5);
    EXPECT_GT(outside, 5);
}

// ==================================================================== (c) grasp constraints

namespace
{
    /* A floating gripper body with a gripper frame (placed off its origin) and a floating object
       with a handle frame. */
    struct GraspScene
    {
        DeviceConstPtr device;
        Transform gripperPlacement = Transform::fromXyzRpy({0.1, 0.02, -0.03}, {0.3, -0.2, 0.5});
        Transform handlePlacement = Transform::fromXyzRpy({-0.04, 0.05, 0.01}, {-0.4, 0.7, 0.1});
        Transform gripperBody = Transform::fromXyzRpy({0.3, -0.2, 0.5}, {0.2, 0.1, -0.6});
        int gripper{-1}, handle{-1};

        GraspScene()
        {
            DeviceBuilder builder;
            builder.addUrdfModelFromString("gripper", bodyUrdf("gripper"),
                                           RootJoint::floating(V3::Constant(-3.0), V3::Constant(3.0)));
            builder.addUrdfModelFromString("object", bodyUrdf("object"),
                                           RootJoint::floating(V3::Constant(-3.0), V3::Constant(3.0)));
            gripper = builder.addFrame("gripper/grip", "gripper/base_link", gripperPlacement);
            handle = builder.addFrame("object/handle", "object/base_link", handlePlacement);
            device = builder.build();
        }
        const model::ConfigurationSpace &space() const
        {
            return device->configurationSpace();
        }
        /* The handle at the pose X in the gripper frame. */
        Vec handleAt(const Transform &X) const
        {
            Vec q = space().neutral();
            const Transform grip = gripperBody * gripperPlacement;
            setBody(*device, q, "gripper/base_link", gripperBody);
            setBody(*device, q, "object/base_link", grip * X * handlePlacement.inverse());
            return q;
        }
    };

    std::string typeName(HandleType t)
    {
        return affordance::handleTypeName(t);
    }

    /* The full 6-row error [v, ω] restricted to a mask. */
    Vec masked(const Vec &full, const std::vector<bool> &mask)
    {
        Vec out(std::count(mask.begin(), mask.end(), true));
        int k = 0;
        for (int i = 0; i < 6; ++i)
            if (mask[i])
                out[k++] = full[i];
        return out;
    }
}  // namespace

TEST(GraspConstraints, MasksOfTheHandleTypes)
{
    using B = std::vector<bool>;
    EXPECT_EQ(graspMask(HandleType::Fixed), B({true, true, true, true, true, true}));
    EXPECT_EQ(graspMask(HandleType::Axial), B({true, true, true, true, true, false}));
    EXPECT_EQ(graspMask(HandleType::Long), B({true, true, false, true, true, true}));
    EXPECT_EQ(graspMask(HandleType::LongAxial), B({true, true, false, true, true, false}));
}

TEST(GraspConstraints, ValuesForEveryHandleType)
{
    GraspScene g;
    const double delta = 0.07, phi = 0.8, t = -0.12;
    FunctionWorkspace ws;
    for (HandleType type : {HandleType::Fixed, HandleType::Axial, HandleType::Long, HandleType::LongAxial})
    {
        SCOPED_TRACE(typeName(type));
        const bool axial = type == HandleType::Axial || type == HandleType::LongAxial;
        const bool longType = type == HandleType::Long || type == HandleType::LongAxial;
        const std::vector<bool> mask = graspMask(type);
        const std::string name = "gripper/grip > object/handle";
        const GraspConstraints gc = makeGraspConstraints(g.device, name, g.gripper, g.handle, type, delta);
        ASSERT_TRUE(gc.grasp && gc.pregrasp);
        EXPECT_EQ(gc.grasp->name(), name);
        EXPECT_EQ(gc.grasp->mask(), mask);
        EXPECT_EQ(gc.pregrasp->mask(), mask);
        if (type == HandleType::Fixed)
        {
            EXPECT_FALSE(gc.parametrization);
        }
        else
        {
            ASSERT_TRUE(gc.parametrization);
            EXPECT_EQ(gc.parametrization->size(), 6 - gc.grasp->size());
        }

        // At the exact grasp.
        Vec q = g.handleAt(Transform());
        EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), Vec::Zero(gc.grasp->size())));
        // The pre-grasp wants the handle δ ahead along the gripper's X: off by -δ in v_x.
        EXPECT_TRUE(near(errorAt(*gc.pregrasp, ws, q), masked(vec({-delta, 0, 0, 0, 0, 0}), mask)));
        if (gc.parametrization)
        {
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), Vec::Zero(gc.parametrization->size())));
        }

        // Rotated by φ about the handle's Z: free for axial types, ω_z = φ otherwise.
        q = g.handleAt(rotation(Rz(phi)));
        EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), masked(vec({0, 0, 0, 0, 0, phi}), mask)));
        if (axial)
        {
            EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), Vec::Zero(gc.grasp->size())));
        }
        if (type == HandleType::Axial)
        {
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), vec({phi})));
        }
        if (type == HandleType::LongAxial)
        {
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), vec({0, phi})));
        }
        if (type == HandleType::Long)
        {
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), vec({0})));
        }

        // Translated by t along Z: free for long types, v_z = t otherwise.
        q = g.handleAt(translation({0, 0, t}));
        EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), masked(vec({0, 0, t, 0, 0, 0}), mask)));
        if (longType)
        {
            EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), Vec::Zero(gc.grasp->size())));
        }
        if (type == HandleType::Long)
        {
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), vec({t})));
        }
        if (type == HandleType::LongAxial)
        {
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), vec({t, 0})));
        }

        // Both: the long-axial parametrization is (t, φ).
        q = g.handleAt(translation({0, 0, t}) * rotation(Rz(phi)));
        EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), masked(vec({0, 0, t, 0, 0, phi}), mask)));
        if (type == HandleType::LongAxial)
        {
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), vec({t, phi})));
        }

        // A rotation about another axis is never free.
        q = g.handleAt(rotation(Rx(0.3)));
        EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), masked(vec({0, 0, 0, 0.3, 0, 0}), mask)));

        // The handle δ ahead along the gripper's X: the pre-grasp holds, the grasp is off by δ.
        q = g.handleAt(translation({delta, 0, 0}));
        EXPECT_TRUE(near(errorAt(*gc.pregrasp, ws, q), Vec::Zero(gc.pregrasp->size())));
        EXPECT_TRUE(near(errorAt(*gc.grasp, ws, q), masked(vec({delta, 0, 0, 0, 0, 0}), mask)));
        // ... and turned by φ about its Z / moved along it: the same freedom as the grasp.
        q = g.handleAt(translation({delta, 0, t}) * rotation(Rz(phi)));
        EXPECT_TRUE(near(errorAt(*gc.pregrasp, ws, q), masked(vec({0, 0, t, 0, 0, phi}), mask)));
        if (gc.parametrization)
        {
            Vec expected(gc.parametrization->size());
            int k = 0;
            if (longType)
                expected[k++] = t;
            if (axial)
                expected[k++] = phi;
            EXPECT_TRUE(near(errorAt(*gc.parametrization, ws, q), expected));
        }
    }
}

TEST(GraspConstraints, ErrorJacobians)
{
    GraspScene g;
    ompl::RNG rng(3);
    for (HandleType type : {HandleType::Fixed, HandleType::Axial, HandleType::Long, HandleType::LongAxial})
    {
        SCOPED_TRACE(typeName(type));
        const GraspConstraints gc = makeGraspConstraints(g.device, "g > h", g.gripper, g.handle, type, 0.05);
        std::vector<Vec> qs = {g.handleAt(Transform()), g.handleAt(translation({0.05, 0, 0})),
                               g.handleAt(Transform::fromXyzRpy({0.1, -0.2, 0.3}, {0.4, -0.5, 0.9}))};
        for (int i = 0; i < 10; ++i)
        {
            Vec q(g.space().nq());
            g.space().sampleUniform(rng, q);
            qs.push_back(q);
        }
        for (std::size_t i = 0; i < qs.size(); ++i)
        {
            EXPECT_TRUE(errorJacobianMatches(*gc.grasp, g.space(), qs[i])) << "configuration " << i;
            EXPECT_TRUE(errorJacobianMatches(*gc.pregrasp, g.space(), qs[i])) << "configuration " << i;
            if (gc.parametrization)
            {
                EXPECT_TRUE(errorJacobianMatches(*gc.parametrization, g.space(), qs[i])) << "configuration " << i;
            }
        }
    }
}

TEST(GraspConstraints, BadInput)
{
    GraspScene g;
    EXPECT_THROW(makeGraspConstraints(nullptr, "x", 0, 1, HandleType::Fixed, 0.1), std::invalid_argument);
    EXPECT_THAT(
        invalidArgument([&] { makeGraspConstraints(g.device, "pair", g.gripper, 999, HandleType::Axial, 0.1); }),
        HasSubstr("pair"));
    EXPECT_THROW(makeGraspConstraints(g.device, "pair", g.gripper, g.handle, HandleType::Axial, -0.1),
                 std::invalid_argument);
}
