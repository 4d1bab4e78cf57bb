/* ompl_manip — object documentation (thesis Sec. 4.1): grippers, handles and contact
 * surfaces of a model, read from an SRDF-compatible XML file next to its URDF.
 *
 * The file is an SRDF: a <robot name="..."> root whose children are
 *
 *   <gripper name="gripper" clearance="0.05">        clearance δ_g > 0 (m)
 *     <link name="gripper_link"/>                     the body the frame is attached to
 *     <position xyz="0.07 0 0" rpy="0 0 0"/>          the frame R in the link (X: approach axis)
 *   </gripper>
 *   <handle name="handle" clearance="0.05" type="axial">   type: fixed | axial | long | long-axial
 *     <link name="base_link"/>
 *     <position xyz="0 0 0.015" rpy="0 1.5708 0"/>    X: approach axis, Z: the free axis of the type
 *   </handle>
 *   <contact name="bottom" clearance="0.05">          clearance: the pre-placement distance share
 *     <link name="base_link"/>
 *     <point>x y z  x y z  x y z ...</point>           a convex planar polygon, vertices in order
 *     <shape>i0 i1 i2 ...</shape>                      optional: the vertex order as indices into <point>
 *     <normal xyz="0 0 -1"/>                           optional: the outward normal, checked against the order
 *   </contact>
 *   <disable_collisions link1="a" link2="b" reason="Adjacent"/>
 *
 * Every other SRDF element (group, end_effector, virtual_joint, group_state, passive_joint) is
 * accepted and ignored. The outward normal of a contact polygon follows the right-hand rule on
 * its vertex order (counter-clockwise seen from outside the body). Any malformed or
 * inconsistent element throws DocumentationError naming the file, the element and the value.
 *
 * Validated (the ranges are in DocumentationLimits)
 *  - Numbers are decimals (no nan, inf, hexadecimal or empty text). Vectors have 3 numbers.
 *  - <robot name> is given. When the URDF's robot name is passed to the parser, the two names
 *    are equal (model::urdfRobotName reads it): a documentation written for another model is
 *    refused.
 *  - Gripper, handle and contact names are non-empty, unique per kind, and usable in the names
 *    GraphFactory builds ("model/gripper > model/handle, ... | pregrasp : context", "g < h",
 *    "loop | ..."). So they contain none of '>', '<', '/', '|', ',', ':' and no control
 *    character (newline, tab, ...), and they neither start nor end with a space
 *    (invalidNameReason).
 *  - Clearances: a gripper's and a handle's are required, > 0 and <= maxClearance. A contact's
 *    is optional (default 0), >= 0 and <= maxClearance.
 *  - Every referenced link is a link of the URDF (when the parser is given its links).
 *    <disable_collisions> names two different links.
 *  - A contact's <normal>, when given, is a non-zero vector along the outward normal of the vertex
 *    order (within 1e-6 of the cosine); a reversed order is reported as such.
 *  - Contacts on a robot (a foot's sole, a palm) are the same polygons: its vertices are the point
 *    contacts of the stability criteria, pushed along minus the outward normal (contactPoints in
 *    ManipulationConstraints.h).
 *  - Contact polygons (checkContactPolygon): at least 3 vertices, finite coordinates of
 *    magnitude <= maxCoordinate, no two vertices equal, non-zero area, planar within 1e-6 m,
 *    strictly convex in the given order and winding once. The check costs O(n) expected time
 *    for n vertices (a hash grid finds equal vertices; consecutive turns and the total turning
 *    angle give convexity).
 *  - On the device (affordance::addDocumentationFrames and documentationFrames): the contact
 *    polygon is near its link and faces away from it. The link's collision elements are taken
 *    as their axis-aligned bounding boxes in the link frame. Primitives are bounded exactly.
 *    A mesh is read to bound its vertices, and a mesh that cannot be read counts as its
 *    origin. Every vertex must lie within maxContactDistance of one of these boxes (of the
 *    link origin if the link has no collision geometry). The outward normal must point away
 *    from the centre of the box nearest the polygon's centroid: normal · (centroid - centre)
 *    > 0. Ties go to the box whose centre is nearest. A link without collision geometry has
 *    no side to face, so only the distance is checked. The nearest element, not the whole
 *    link, decides the side, so that the floor of an open box (whose walls rise above it)
 *    faces up into the box.
 */
#ifndef OMPL_MANIP_AFFORDANCE_DOCUMENTATION_
#define OMPL_MANIP_AFFORDANCE_DOCUMENTATION_

#include "ompl_manip/model/LieGroup.h"

#include <Eigen/Core>

#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ompl_manip
{
    namespace affordance
    {
        /** \brief A malformed or inconsistent documentation file. what() names the file, the element
            and the value at fault. */
        class DocumentationError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
        };

        /** \brief Grasp parametrizations of a handle (Sec. 4.1.1): which relative motion about or along
            the handle's Z axis leaves the grasp valid. */
        enum class HandleType
        {
            Fixed,      ///< one grasp pose
            Axial,      ///< free rotation about Z
            Long,       ///< free translation along Z
            LongAxial   ///< both
        };
        const char *handleTypeName(HandleType type);

        /** \brief A gripper of a robot: a frame on a link (X: approach axis, Z: closing axis). */
        struct Gripper
        {
            std::string name;  ///< as in the file ("gripper"); the device name is "model/gripper"
            std::string link;  ///< link name in the model's URDF (without the model prefix)
            model::Transform pose;  ///< frame in the link frame
            double clearance{0.0};
        };

        /** \brief A handle of an object: a frame on a link where a gripper frame may coincide with it. */
        struct Handle
        {
            std::string name;
            std::string link;
            model::Transform pose;
            double clearance{0.0};
            HandleType type{HandleType::Fixed};
        };

        /** \brief A convex planar contact polygon on a link. */
        struct ContactSurface
        {
            std::string name;
            std::string link;
            std::vector<Eigen::Vector3d> vertices;  ///< in the link frame, in order (normal by the right-hand rule)
            double clearance{0.0};  ///< this surface's share of the pre-placement distance

            /** \brief Unit outward normal (right-hand rule on the vertex order). */
            Eigen::Vector3d normal() const;
            /** \brief Centroid of the vertices. */
            Eigen::Vector3d centroid() const;
        };

        /** \brief The documentation of one model. */
        struct Documentation
        {
            std::string file;   ///< where it was read from (for messages)
            std::string robot;  ///< the <robot name> attribute
            std::vector<Gripper> grippers;
            std::vector<Handle> handles;
            std::vector<ContactSurface> contacts;
            std::vector<std::pair<std::string, std::string>> disabledCollisions;  ///< link pairs
        };

        /** \brief The physical ranges of a documentation (see the file's comment). */
        struct DocumentationLimits
        {
            /** Largest clearance of a gripper, handle or contact (m). */
            static constexpr double maxClearance = 1.0;
            /** Largest distance of a contact vertex to its link's collision geometry (m). */
            static constexpr double maxContactDistance = 2.0;
            /** Largest magnitude of a contact vertex coordinate in its link frame (m), as for URDF
                lengths (model::UrdfLimits::maxLength). */
            static constexpr double maxCoordinate = 1e3;
        };

        /** \brief Read a documentation file. If `links` is not empty, every referenced link must be in it
            (the URDF's link names). If `urdfRobot` is not empty, the <robot name> must equal it (the
            URDF's robot name, model::urdfRobotName). Otherwise DocumentationError. */
        Documentation parseDocumentationFile(const std::string &file, const std::set<std::string> &links = {},
                                             const std::string &urdfRobot = "");
        /** \brief Same from a string; `sourceName` stands for the file in messages. */
        Documentation parseDocumentationString(const std::string &xml, const std::string &sourceName,
                                               const std::set<std::string> &links = {},
                                               const std::string &urdfRobot = "");

        /** \brief Why `name` cannot name a gripper, handle or contact; empty if it can. The name must
            not be empty, must contain none of '>', '<', '/', '|', ',', ':' and no control
            character, and must not start or end with whitespace. */
        std::string invalidNameReason(const std::string &name);

        /** \brief Check a contact polygon: at least 3 vertices with finite coordinates of magnitude
            <= DocumentationLimits::maxCoordinate, no two equal, all in one plane (within 1e-6 m),
            strictly convex in the given order. O(n) expected time. Throws DocumentationError that
            names `where` (file and element). */
        void checkContactPolygon(const ContactSurface &contact, const std::string &where);
    }  // namespace affordance
}  // namespace ompl_manip

#endif
