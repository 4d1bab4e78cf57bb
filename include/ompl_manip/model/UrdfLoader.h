/* ompl_manip — what DeviceBuilder::addUrdfModel accepts from a URDF file, and the physical ranges
 * it enforces.
 *
 * The URDF is read twice. Our own pass, with tinyxml2, checks every element and value before
 * urdfdom sees the file. Then urdfdom parses it. Everything urdfdom logs through console_bridge at
 * level WARN or ERROR while it parses becomes an error: urdfdom logs a bad element and then drops
 * it. A malformed <collision>, <visual> or <inertial> makes urdfdom drop the rest of that link's
 * elements and keep the link. Last, the <link> and <joint> counts, and the <collision> and
 * <visual> counts of each link, are compared with what urdfdom returned. A mismatch is an error
 * naming the link and the element. Every error is a std::runtime_error whose message names the
 * file, the model, the element (link, joint, <collision> number, line) and the offending value.
 * The device is left as it was.
 *
 * Validated
 *  - Numbers: written as decimals (optional sign, digits with at most one '.', optional
 *    exponent). No hexadecimal, no nan, no inf, nothing empty. Vectors have exactly 3 numbers.
 *  - Structure: <robot name> is given. Link and joint names are non-empty and unique. Every joint
 *    has one <parent link> and one <child link>, both links of the file and not the same link.
 *    No link is the child of two joints. There is exactly one root link (a link that is no
 *    joint's child). Every link is reachable from the root, so the number of links reached
 *    equals the number of <link> elements: a cycle or a self-loop is an error, never a
 *    silently truncated tree. Single elements (<origin>, <geometry> and its shape, <inertial>,
 *    <mass>, <inertia>, <axis>, <limit>, <parent>, <child>) appear at most once where they are
 *    allowed, because urdfdom silently reads only the first one.
 *  - Origins (joint, <collision>, <visual>, <inertial>): xyz and rpy are 3 finite numbers,
 *    |xyz| <= maxLength and |rpy| <= maxAngle component-wise.
 *  - Geometry (<collision> and <visual>): exactly one of <box size>, <cylinder radius length>,
 *    <sphere radius> and <mesh filename scale>. Every size is > 0 and <= maxLength. A mesh has
 *    a non-empty filename and a scale of 3 numbers of magnitude in [minMeshScale, maxMeshScale]
 *    (a negative factor mirrors the mesh: collision::loadMesh keeps its triangles facing outwards). A collision mesh file
 *    must exist. A visual mesh is not opened.
 *  - Inertial: <mass value> is finite, >= 0 and <= maxMass. The six <inertia> values are finite
 *    and |I_ij| <= maxInertia. The matrix is symmetric by construction (URDF gives six values).
 *    It must be positive semi-definite and satisfy the triangle inequality on its principal
 *    moments (I1 + I2 >= I3 and the other two): both within inertiaTolerance times the
 *    largest principal moment, since files round their values. Mass 0 is allowed only with a
 *    zero inertia (a massless link, on purpose). A point mass (mass > 0, zero inertia) is
 *    allowed.
 *  - Joints: the type is one of fixed, revolute, continuous, prismatic, floating and planar.
 *    <mimic> is refused. <axis xyz> is finite. For revolute, continuous, prismatic and planar
 *    joints it is not of zero length, and planar joints only take the axis (0 0 1). Revolute
 *    and prismatic joints need a <limit> with lower < upper, both finite, with magnitude <=
 *    maxAngle (rad) or maxLength (m). For every <limit>: effort and velocity are given (urdfdom
 *    requires them), finite and > 0, and lower <= upper when both are given.
 *
 * Not validated: <material>, <transmission>, <gazebo> and other extensions (ignored, except
 * that urdfdom's complaints about them are errors), <dynamics>, <safety_controller> and
 * <calibration> values (urdfdom parses them), link and joint names' characters.
 */
#ifndef OMPL_MANIP_MODEL_URDF_LOADER_
#define OMPL_MANIP_MODEL_URDF_LOADER_

#include <string>

namespace ompl_manip
{
    namespace model
    {
        /** \brief The physical ranges a URDF must respect (see the file's comment). */
        struct UrdfLimits
        {
            /** Largest length (m): geometry sizes, origin offsets, prismatic joint limits. */
            static constexpr double maxLength = 1e3;
            /** Largest angle (rad): origin rpy, revolute joint limits. */
            static constexpr double maxAngle = 1e3;
            /** Smallest and largest magnitude of a mesh scale factor (a negative factor mirrors). */
            static constexpr double minMeshScale = 1e-6;
            static constexpr double maxMeshScale = 1e3;
            /** Largest link mass (kg). */
            static constexpr double maxMass = 1e6;
            /** Largest inertia value (kg m^2): maxMass * maxLength^2. */
            static constexpr double maxInertia = 1e12;
            /** Tolerance of the positive semi-definiteness and triangle inequality checks of an
                inertia, relative to its largest principal moment. */
            static constexpr double inertiaTolerance = 1e-3;
        };

        /** \brief The <robot name> of a URDF file. Throws std::runtime_error naming the file if it
            cannot be read, is not XML, has no <robot> root or has no name. A documentation file
            must carry the same name (affordance::parseDocumentationFile). */
        std::string urdfRobotName(const std::string &urdfFile);
    }  // namespace model
}  // namespace ompl_manip

#endif
