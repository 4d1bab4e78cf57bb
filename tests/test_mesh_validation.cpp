/* collision layer, bad input: malformed meshes (STL, OBJ, COLLADA written here from strings),
 * scales and primitive sizes are each a named error; mirrored meshes keep outward triangles;
 * the repository's models still load. */
#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/collision/MeshLoader.h>

#include <boost/filesystem.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

using namespace ompl_manip;
using testing::HasSubstr;
using testing::AnyOf;

namespace
{
    const std::string models = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models";

    /* A fresh directory per test, under gtest's temporary directory. */
    std::string testDir()
    {
        const auto *info = testing::UnitTest::GetInstance()->current_test_info();
        const std::string dir = testing::TempDir() + "/mesh_validation_" + info->name();
        boost::filesystem::create_directories(dir);
        return dir;
    }

    std::string write(const std::string &name, const std::string &text)
    {
        const std::string file = testDir() + "/" + name;
        std::ofstream out(file, std::ios::binary);
        out << text;
        return file;
    }

    /* The message of the std::runtime_error that f throws ("" and a test failure if none). */
    std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::runtime_error &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no exception";
        return "";
    }

    std::string loadError(const std::string &file, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones())
    {
        return errorOf([&] { collision::loadTriangleMesh(file, scale); });
    }

    std::string asciiStl(const std::vector<std::array<std::string, 3>> &facets)
    {
        std::string s = "solid t\n";
        for (const auto &f : facets)
        {
            s += "facet normal 0 0 1\nouter loop\n";
            for (const auto &v : f)
                s += "vertex " + v + "\n";
            s += "endloop\nendfacet\n";
        }
        return s + "endsolid t\n";
    }

    /* A COLLADA file: one triangle geometry "tri" with the given 9 coordinates, a unit, extra
       libraries and the visual scene's content (default: one node instancing the triangle). */
    std::string collada(const std::string &positions = "0 0 0 1 0 0 0 1 0", const std::string &unit = "1",
                        const std::string &scene = "<node id=\"n\"><instance_geometry url=\"#tri\"/></node>",
                        const std::string &library = "")
    {
        return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit name="u" meter=")" +
               unit + R"("/><up_axis>Z_UP</up_axis></asset>
 <library_geometries><geometry id="tri" name="tri"><mesh>
  <source id="pos"><float_array id="pos-array" count="9">)" +
               positions + R"(</float_array>
   <technique_common><accessor source="#pos-array" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
  <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
  <triangles count="1"><input semantic="VERTEX" source="#verts" offset="0"/><p>0 1 2</p></triangles>
 </mesh></geometry></library_geometries>
)" + library + R"(
 <library_visual_scenes><visual_scene id="scene">)" +
               scene + R"(</visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
    }

    /* A tetrahedron, every triangle wound counter-clockwise seen from outside. */
    const std::string tetrahedronObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

    /* How many triangles face away from the mesh's centroid (outwards for a convex mesh). */
    int outwardTriangles(const collision::TriangleMesh &mesh)
    {
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        for (const auto &v : mesh.vertices)
            centroid += v;
        centroid /= static_cast<double>(mesh.vertices.size());
        int outward = 0;
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
            if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - centroid) > 0)
                ++outward;
        }
        return outward;
    }

    std::string objectUrdf(const std::string &geometry)
    {
        return "<robot name='thing'><link name='body'><inertial><mass value='1'/>"
               "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial>"
               "<collision><geometry><sphere radius='0.01'/></geometry></collision>"
               "<collision><geometry>" +
               geometry + "</geometry></collision></link></robot>";
    }

    /* The error of building the collision scene of one object whose second <collision> has the geometry. */
    std::string sceneError(const std::string &geometry, const std::string &dir = ".")
    {
        return errorOf([&] {
            model::DeviceBuilder builder;
            builder.addUrdfModelFromString("thing", objectUrdf(geometry), model::RootJoint::fixed(), dir);
            collision::CollisionScene scene(builder.build());
        });
    }

    collision::CollisionScenePtr sceneOf(const std::string &geometry, const std::string &dir)
    {
        model::DeviceBuilder builder;
        builder.addUrdfModelFromString("thing", objectUrdf(geometry), model::RootJoint::fixed(), dir);
        return std::make_shared<collision::CollisionScene>(builder.build());
    }
}  // namespace

TEST(MeshValidation, NanVertexInStlObjDae)
{
    const std::string stl = write("nan.stl", asciiStl({{"0 0 0", "1 0 0", "0 1 0"}, {"0 0 0", "nan 0 1", "0 1 0"}}));
    std::string e = loadError(stl);
    EXPECT_THAT(e, HasSubstr("mesh '" + stl + "'"));
    EXPECT_THAT(e, HasSubstr("vertex 4 of mesh 0"));  // second facet, second corner
    EXPECT_THAT(e, HasSubstr("is not finite (nan, 0, 1)"));

    const std::string obj = write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n");
    e = loadError(obj);
    EXPECT_THAT(e, HasSubstr("nan.obj"));
    EXPECT_THAT(e, HasSubstr("(0, 1, nan)"));

    const std::string dae = write("nan.dae", collada("0 0 0 1 0 0 0 inf 0"));
    e = loadError(dae);
    EXPECT_THAT(e, HasSubstr("nan.dae"));
    EXPECT_THAT(e, HasSubstr("vertex 2 of mesh 0 ('tri') is not finite (0, inf, 0)"));
}

TEST(MeshValidation, HugeVertexIsBeyondTheCoordinateBound)
{
    // assimp reads single precision: 1e300 is already infinite.
    std::string e = loadError(write("huge.stl", asciiStl({{"0 0 0", "1 0 0", "0 1e300 0"}})));
    EXPECT_THAT(e, HasSubstr("huge.stl"));
    EXPECT_THAT(e, HasSubstr("vertex 2 of mesh 0 ('t') is not finite (0, inf, 0)"));
    // 1e10 m is finite, far beyond the bound.
    e = loadError(write("far.stl", asciiStl({{"0 0 0", "1 0 0", "0 1e10 0"}})));
    EXPECT_THAT(e, HasSubstr("far.stl"));
    EXPECT_THAT(e, HasSubstr("vertex 2 of mesh 0 lies at (0, 1e+10, 0)"));
    EXPECT_THAT(e, HasSubstr("beyond 1000 m"));
    // So is 1 km once scaled by 2.
    e = loadError(write("scaled.stl", asciiStl({{"0 0 0", "1 0 0", "0 600 0"}})), Eigen::Vector3d(1, 2, 1));
    EXPECT_THAT(e, HasSubstr("lies at (0, 1200, 0)"));
    // 999 m is inside: loads, with the coordinate as written.
    const auto mesh = collision::loadTriangleMesh(write("near.stl", asciiStl({{"0 0 0", "1 0 0", "0 999 0"}})));
    ASSERT_EQ(mesh.triangles.size(), 1u);
    double maxY = 0;
    for (const auto &v : mesh.vertices)
        maxY = std::max(maxY, v.y());
    EXPECT_EQ(maxY, 999.0);
}

TEST(MeshValidation, ColladaUnitsAndNodeMatrices)
{
    for (const char *unit : {"0", "-1", "abc", "nan", "1e300", "1e-300"})
    {
        const std::string dae = write("unit.dae", collada("0 0 0 1 0 0 0 1 0", unit));
        const std::string e = loadError(dae);
        EXPECT_THAT(e, HasSubstr("unit.dae"));
        EXPECT_THAT(e, HasSubstr(std::string("<unit meter=\"") + unit + "\">")) << unit;
    }
    // A millimetre unit scales the file by 1e-3.
    {
        const auto mesh = collision::loadTriangleMesh(write("mm.dae", collada("0 0 0 100 0 0 0 100 0", "0.001")));
        double maxX = 0;
        for (const auto &v : mesh.vertices)
            maxX = std::max(maxX, v.x());
        EXPECT_NEAR(maxX, 0.1, 1e-7);  // single precision
    }
    const std::string nanMatrix = write(
        "nanm.dae", collada("0 0 0 1 0 0 0 1 0", "1",
                            "<node id=\"bad\" name=\"bad\"><matrix>nan 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix>"
                            "<instance_geometry url=\"#tri\"/></node>"));
    std::string e = loadError(nanMatrix);
    EXPECT_THAT(e, HasSubstr("nanm.dae"));
    EXPECT_THAT(e, HasSubstr("node 'bad'"));
    EXPECT_THAT(e, HasSubstr("not finite (row 1 (nan, 0, 0)"));

    const std::string zeroMatrix = write(
        "zerom.dae", collada("0 0 0 1 0 0 0 1 0", "1",
                             "<node id=\"flat\" name=\"flat\"><matrix>0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1</matrix>"
                             "<instance_geometry url=\"#tri\"/></node>"));
    e = loadError(zeroMatrix);
    EXPECT_THAT(e, HasSubstr("zerom.dae"));
    EXPECT_THAT(e, HasSubstr("node 'flat'"));
    EXPECT_THAT(e, HasSubstr("scales by (0, 0, 0)"));
    EXPECT_THAT(e, HasSubstr("singular"));

    const std::string projective = write(
        "proj.dae", collada("0 0 0 1 0 0 0 1 0", "1",
                            "<node id=\"p\" name=\"p\"><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0.5 1</matrix>"
                            "<instance_geometry url=\"#tri\"/></node>"));
    e = loadError(projective);
    EXPECT_THAT(e, HasSubstr("node 'p'"));
    EXPECT_THAT(e, HasSubstr("not affine (last row 0 0 0.5 1)"));
}

TEST(MeshValidation, AssimpWarningIsAnError)
{
    // assimp skips an <instance_geometry> it cannot resolve with a warning: the geometry would be lost.
    const std::string dae = write(
        "lost.dae", collada("0 0 0 1 0 0 0 1 0", "1",
                            "<node id=\"n\"><instance_geometry url=\"#tri\"/><instance_geometry url=\"#gone\"/></node>"));
    for (int attempt = 0; attempt < 2; ++attempt)  // the same warning again is not swallowed
    {
        const std::string e = loadError(dae);
        EXPECT_THAT(e, HasSubstr("lost.dae"));
        EXPECT_THAT(e, HasSubstr("assimp warning"));
        EXPECT_THAT(e, HasSubstr("\"gone\""));
    }
    // An assimp error of post-processing (a PLY face naming vertex 5 of 3).
    const std::string ply = write("face.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
    const std::string e = loadError(ply);
    EXPECT_THAT(e, HasSubstr("face.ply"));
    EXPECT_THAT(e, HasSubstr("out of range"));
}

TEST(MeshValidation, AppearanceMessagesAreTolerated)
{
    // An OBJ whose material file is missing (assimp logs errors about it): the geometry is intact.
    const std::string obj = write("mtl.obj", "mtllib missing.mtl\nusemtl red\n" + tetrahedronObj);
    const auto mesh = collision::loadTriangleMesh(obj);
    EXPECT_EQ(mesh.triangles.size(), 4u);
    // A COLLADA geometry without material (assimp warns "No material specified").
    EXPECT_EQ(collision::loadTriangleMesh(write("nomat.dae", collada())).triangles.size(), 1u);
}

TEST(MeshValidation, NoTriangleOfNonZeroArea)
{
    std::string e = loadError(write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"));
    EXPECT_THAT(e, HasSubstr("lines.obj"));
    EXPECT_THAT(e, HasSubstr("contains no triangle"));
    // Collinear corners: triangles of zero area.
    e = loadError(write("flat.stl", asciiStl({{"0 0 0", "1 0 0", "2 0 0"}, {"0 0 0", "0 0 1", "0 0 3"}})));
    EXPECT_THAT(e, HasSubstr("flat.stl"));
    EXPECT_THAT(e, HasSubstr("contains no triangle of non-zero area (2 degenerate triangle(s))"));
    // One good triangle among degenerate ones: only it is kept.
    const auto mesh = collision::loadTriangleMesh(
        write("mixed.stl", asciiStl({{"0 0 0", "1 0 0", "2 0 0"}, {"0 0 0", "1 0 0", "0 1 0"}})));
    EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(MeshValidation, BoundingBoxTooSmall)
{
    const std::string obj = write("tet.obj", tetrahedronObj);
    // 1e-6 scale on a unit mesh: sides of 1e-6 m, the smallest accepted.
    EXPECT_EQ(collision::loadTriangleMesh(obj, Eigen::Vector3d::Constant(1e-6)).triangles.size(), 4u);
    const std::string small = write("small.obj", "v 0 0 0\nv 0.5 0 0\nv 0 0.5 0\nv 0 0 0.5\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    const std::string e = loadError(small, Eigen::Vector3d::Constant(1e-6));
    EXPECT_THAT(e, HasSubstr("small.obj"));
    EXPECT_THAT(e, HasSubstr("bounding box (5e-07, 5e-07, 5e-07) m is smaller than 1e-06 m"));
}

TEST(MeshValidation, ScalesOutOfRange)
{
    const std::string obj = write("tet.obj", tetrahedronObj);
    const struct
    {
        Eigen::Vector3d scale;
        std::string expected;
    } cases[] = {
        {{1e300, 1, 1}, "component x = 1e+300"}, {{1, 1e-300, 1}, "component y = 1e-300"},
        {{1, 1, 1e6}, "component z = 1e+06"},    {{0, 1, 1}, "component x = 0"},
        {{1, NAN, 1}, "component y = nan"},      {{1, 1, -INFINITY}, "component z = -inf"},
        {{-2e3, 1, 1}, "component x = -2000"},
    };
    for (const auto &c : cases)
    {
        const std::string e = loadError(obj, c.scale);
        EXPECT_THAT(e, HasSubstr("tet.obj"));
        EXPECT_THAT(e, HasSubstr(c.expected));
        EXPECT_THAT(e, HasSubstr("[1e-06, 1000]"));
    }
    // The same through a URDF: the URDF loader refuses it first (model::UrdfLimits), naming the
    // link, which <collision> and the attribute.
    const std::string dir = testDir();
    const std::string e = sceneError("<mesh filename='tet.obj' scale='1e300 1 1'/>", dir);
    EXPECT_THAT(e, HasSubstr("link 'body' <collision> 2"));
    EXPECT_THAT(e, HasSubstr("scale=\"1e300 1 1\" is out of range"));
    // The bounds themselves load.
    EXPECT_EQ(collision::loadTriangleMesh(obj, Eigen::Vector3d(1e3, -1e-3, 0.5)).triangles.size(), 4u);
}

TEST(MeshValidation, NegativeScaleMirrorsAndKeepsTrianglesOutward)
{
    const std::string obj = write("tet.obj", tetrahedronObj);
    const auto plain = collision::loadTriangleMesh(obj);
    ASSERT_EQ(plain.triangles.size(), 4u);
    EXPECT_EQ(outwardTriangles(plain), 4);
    for (const Eigen::Vector3d &scale : {Eigen::Vector3d(-1, 1, 1), Eigen::Vector3d(1, -2, 1), Eigen::Vector3d(-1, -1, -1),
                                        Eigen::Vector3d(-1, -1, 1)})
    {
        const auto mirrored = collision::loadTriangleMesh(obj, scale);
        ASSERT_EQ(mirrored.triangles.size(), 4u);
        EXPECT_EQ(outwardTriangles(mirrored), 4) << scale.transpose();
        // The vertices are the scaled ones: the corner (1, 0, 0) goes to (sx, 0, 0).
        bool found = false;
        for (const auto &v : mirrored.vertices)
            found = found || (v - Eigen::Vector3d(scale.x(), 0, 0)).norm() < 1e-12;
        EXPECT_TRUE(found) << scale.transpose();
    }
    // A mirroring node matrix in COLLADA: the same rule.
    const std::string dae = write(
        "mirror.dae",
        R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit meter="1"/><up_axis>Z_UP</up_axis></asset>
 <library_geometries><geometry id="tet"><mesh>
  <source id="pos"><float_array id="pa" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
   <technique_common><accessor source="#pa" count="4" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
  <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
 </mesh></geometry></library_geometries>
 <library_visual_scenes><visual_scene id="s"><node id="m" name="m"><matrix>-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#tet"/></node></visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)");
    for (const Eigen::Vector3d &scale : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-1, 1, 1)})
    {
        const auto mesh = collision::loadTriangleMesh(dae, scale);
        ASSERT_EQ(mesh.triangles.size(), 4u);
        EXPECT_EQ(outwardTriangles(mesh), 4) << scale.transpose();
    }
    // And FCL agrees: a mirrored tetrahedron in a URDF collides where its mirror image lies.
    const std::string dir = testDir();
    auto scene = sceneOf("<mesh filename='tet.obj' scale='-1 1 1'/>", dir);
    EXPECT_EQ(scene->geometries().size(), 2u);
    const auto &box = scene->geometries()[1].geometry->aabb_local;
    EXPECT_NEAR(box.min_.x(), -1.0, 1e-12);
    EXPECT_NEAR(box.max_.x(), 0.0, 1e-12);
}

TEST(MeshValidation, PrimitiveSizesOutOfRange)
{
    // Through a URDF, the URDF loader refuses what is outside (0, 1000] m first (its message quotes
    // the attribute); the collision scene refuses what is left below 1e-6 m (its message formats the
    // value). Either names the link, which <collision> and the value.
    const struct
    {
        std::string geometry, scene, urdf;
    } cases[] = {
        {"<cylinder radius='1e308' length='1'/>", "<cylinder radius> = 1e+308", "radius=\"1e308\""},
        {"<cylinder radius='0.1' length='0'/>", "<cylinder length> = 0", "length=\"0\""},
        {"<cylinder radius='1e-9' length='0.1'/>", "<cylinder radius> = 1e-09", "radius=\"1e-9\""},
        {"<sphere radius='1e-7'/>", "<sphere radius> = 1e-07", "radius=\"1e-7\""},
        {"<sphere radius='1001'/>", "<sphere radius> = 1001", "radius=\"1001\""},
        {"<box size='0.1 1e6 0.1'/>", "<box size> y = 1e+06", "size=\"0.1 1e6 0.1\""},
        {"<box size='0.1 0.1 0'/>", "<box size> z = 0", "size=\"0.1 0.1 0\""},
    };
    for (const auto &c : cases)
    {
        const std::string e = sceneError(c.geometry);
        EXPECT_THAT(e, HasSubstr("body")) << c.geometry;
        EXPECT_THAT(e, AnyOf(HasSubstr(c.scene), HasSubstr(c.urdf))) << c.geometry;
        EXPECT_THAT(e, AnyOf(HasSubstr("[1e-06, 1000] m"), HasSubstr("<= 1000 m"))) << c.geometry;
        EXPECT_THAT(e, HasSubstr("<collision> 2")) << c.geometry;
    }
    // The collision scene's own check, for what passes the URDF loader.
    EXPECT_THAT(sceneError("<sphere radius='1e-7'/>"), HasSubstr("<collision> 2 of 2"));
    // The bounds themselves are accepted.
    EXPECT_NO_THROW(sceneOf("<box size='1e-6 1e3 0.5'/>", "."));
}

TEST(MeshValidation, ColladaInstanceNodeCycles)
{
    const struct
    {
        std::string name, library, scene, node;
    } cases[] = {
        {"two.dae",
         "<library_nodes><node id=\"a\"><instance_node url=\"#b\"/></node>"
         "<node id=\"b\"><instance_geometry url=\"#tri\"/><instance_node url=\"#a\"/></node></library_nodes>",
         "<node id=\"root\"><instance_node url=\"#a\"/></node>", "<node id=\"a\">"},
        {"self.dae", "", "<node id=\"loop\"><instance_geometry url=\"#tri\"/><instance_node url=\"#loop\"/></node>",
         "<node id=\"loop\">"},
        {"nested.dae", "",
         "<node id=\"outer\"><node id=\"inner\"><instance_geometry url=\"#tri\"/><instance_node url=\"#outer\"/></node></node>",
         "<node id=\"outer\">"},
    };
    for (const auto &c : cases)
    {
        const std::string dae = write(c.name, collada("0 0 0 1 0 0 0 1 0", "1", c.scene, c.library));
        const std::string e = loadError(dae);
        EXPECT_THAT(e, HasSubstr(c.name));
        EXPECT_THAT(e, HasSubstr("cycle through " + c.node)) << e;
    }
    // A reference to no node, or to another file.
    std::string e = loadError(write("dangling.dae", collada("0 0 0 1 0 0 0 1 0", "1",
                                                            "<node id=\"n\"><instance_geometry url=\"#tri\"/>"
                                                            "<instance_node url=\"#nowhere\"/></node>")));
    EXPECT_THAT(e, HasSubstr("dangling.dae"));
    EXPECT_THAT(e, HasSubstr("<instance_node url=\"#nowhere\">"));
    EXPECT_THAT(e, HasSubstr("no <node> has id \"nowhere\""));
    e = loadError(write("external.dae", collada("0 0 0 1 0 0 0 1 0", "1",
                                                "<node id=\"n\"><instance_node url=\"other.dae#x\"/></node>")));
    EXPECT_THAT(e, HasSubstr("<instance_node url=\"other.dae#x\">"));
    // A shared node instanced twice (a DAG, no cycle) loads: two triangles.
    const auto mesh = collision::loadTriangleMesh(write(
        "shared.dae",
        collada("0 0 0 1 0 0 0 1 0", "1",
                "<node id=\"r\"><instance_node url=\"#leaf\"/><node id=\"up\"><translate>0 0 1</translate>"
                "<instance_node url=\"#leaf\"/></node></node>",
                "<library_nodes><node id=\"leaf\"><instance_geometry url=\"#tri\"/></node></library_nodes>")));
    EXPECT_EQ(mesh.triangles.size(), 2u);
}

TEST(MeshValidation, ColladaDepthAndExpansionBounds)
{
    // A chain of library nodes, each instancing the next; the last holds the triangle.
    auto chain = [](int length, int copies) {
        std::string library = "<library_nodes>";
        for (int i = 0; i < length; ++i)
        {
            library += "<node id=\"c" + std::to_string(i) + "\">";
            for (int k = 0; k < copies; ++k)
                library += i + 1 < length ? "<instance_node url=\"#c" + std::to_string(i + 1) + "\"/>"
                                          : "<instance_geometry url=\"#tri\"/>";
            library += "</node>";
        }
        return collada("0 0 0 1 0 0 0 1 0", "1", "<node id=\"root\"><instance_node url=\"#c0\"/></node>",
                       library + "</library_nodes>");
    };
    // root + 255 = 256 nodes on the path: the bound, accepted.
    EXPECT_EQ(collision::loadTriangleMesh(write("deep_ok.dae", chain(255, 1))).triangles.size(), 1u);
    std::string e = loadError(write("deep.dae", chain(256, 1)));
    EXPECT_THAT(e, HasSubstr("deep.dae"));
    EXPECT_THAT(e, HasSubstr("more than 256 nested or instanced nodes"));
    // 20 levels of two copies each: 2^20 instances of the last node.
    e = loadError(write("wide.dae", chain(20, 2)));
    EXPECT_THAT(e, HasSubstr("wide.dae"));
    EXPECT_THAT(e, HasSubstr("expands into more than 100000 node instances"));
    // XML nested deeper than tinyxml2 reads.
    std::string nested;
    for (int i = 0; i < 150; ++i)
        nested += "<node>";
    nested += "<instance_geometry url=\"#tri\"/>";
    for (int i = 0; i < 150; ++i)
        nested += "</node>";
    e = loadError(write("nested.dae", collada("0 0 0 1 0 0 0 1 0", "1", nested)));
    EXPECT_THAT(e, HasSubstr("nested.dae"));
    EXPECT_THAT(e, HasSubstr("nested deeper than 100"));
}

TEST(MeshValidation, ColladaContentUnderAnotherExtensionIsChecked)
{
    const std::string file = write("self.mesh",
                                   collada("0 0 0 1 0 0 0 1 0", "1",
                                           "<node id=\"loop\"><instance_geometry url=\"#tri\"/>"
                                           "<instance_node url=\"#loop\"/></node>"));
    const std::string e = loadError(file);
    EXPECT_THAT(e, HasSubstr("self.mesh"));
    EXPECT_THAT(e, HasSubstr("cycle"));
}

TEST(MeshValidation, ZipArchivesAreRefused)
{
    const std::string e = loadError(write("mesh.zae", std::string("PK\x03\x04", 4) + std::string(60, '\0')));
    EXPECT_THAT(e, HasSubstr("mesh.zae"));
    EXPECT_THAT(e, HasSubstr("zip archive"));
}

TEST(MeshValidation, ConcurrentImportsKeepTheirOwnMessages)
{
    // One thread reads a file assimp warns about, the other a clean file: each result is its own.
    const std::string bad = write("lost.dae", collada("0 0 0 1 0 0 0 1 0", "1",
                                                      "<node id=\"n\"><instance_geometry url=\"#tri\"/>"
                                                      "<instance_geometry url=\"#gone\"/></node>"));
    const std::string good = write("tet.obj", tetrahedronObj);
    std::atomic<int> badFailures{0}, goodSuccesses{0};
    std::thread a([&] {
        for (int i = 0; i < 20; ++i)
            try
            {
                collision::loadTriangleMesh(bad);
            }
            catch (const std::runtime_error &)
            {
                ++badFailures;
            }
    });
    std::thread b([&] {
        for (int i = 0; i < 20; ++i)
            try
            {
                collision::loadTriangleMesh(good);
                ++goodSuccesses;
            }
            catch (const std::runtime_error &)
            {
            }
    });
    a.join();
    b.join();
    EXPECT_EQ(badFailures.load(), 20);
    EXPECT_EQ(goodSuccesses.load(), 20);
}

TEST(MeshValidation, RepositoryModelsLoad)
{
    // Every URDF of demos/models and tests/data builds its collision scene.
    int count = 0;
    for (const std::string &folder : {models, std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/data"})
        for (const auto &entry : boost::filesystem::directory_iterator(folder))
        {
            if (entry.path().extension() != ".urdf")
                continue;
            model::DeviceBuilder builder;
            builder.addUrdfModel("m", entry.path().string(), model::RootJoint::fixed());
            EXPECT_NO_THROW(collision::CollisionScene scene(builder.build())) << entry.path();
            ++count;
        }
    EXPECT_GE(count, 10);
    // The repository's meshes, with their known extents: table top 1.2 × 0.8 × 0.04, bottle 2r = 0.06, 0.2 long.
    auto extent = [](const collision::TriangleMesh &mesh) {
        Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
        for (const auto &v : mesh.vertices)
        {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        return Eigen::Vector3d(hi - lo);
    };
    const Eigen::Vector3d table = extent(collision::loadTriangleMesh(models + "/meshes/table_top.stl"));
    EXPECT_NEAR(table.x(), 1.2, 1e-6);
    EXPECT_NEAR(table.y(), 0.8, 1e-6);
    EXPECT_NEAR(table.z(), 0.04, 1e-6);
    const Eigen::Vector3d bottle =
        extent(collision::loadTriangleMesh(models + "/meshes/bottle.obj", Eigen::Vector3d(0.03, 0.03, 0.2)));
    EXPECT_NEAR(bottle.x(), 0.06, 1e-6);
    EXPECT_NEAR(bottle.z(), 0.2, 1e-6);
}
