/* An independent checker of manipulation paths, for the test suites only.
 *
 * It answers one question about a path the planner returned: is every configuration of it
 * continuous with its neighbours, on its constraints, and collision-free? To mean anything it
 * shares no code with the planner: it reads the scenario YAML (yaml-cpp), the URDF files
 * (urdfdom, parsing only), the documentation files (tinyxml2) and the meshes (assimp) itself,
 * and has its own forward kinematics, its own FCL objects, its own constraint residuals and its
 * own collision-pair rule. It never calls the ompl_manip library (link it with the
 * `ompl_manip_path_checker` target; the only thing it has in common with the library is the
 * configuration layout, which test_path_checker's FK consistency test cross-checks).
 *
 * Configuration layout (README "Embedding it"): one vector, models in the scenario's order,
 * inside a model the joints in depth-first pre-order from the root (the root joint first, then
 * each link's child joints in urdfdom's order); revolute and prismatic joints one coordinate,
 * continuous joints (cos θ, sin θ), planar roots (x, y, cos θ, sin θ), floating roots
 * (x, y, z, qx, qy, qz, qw), fixed joints none. A root joint's coordinates are relative to the
 * model's `pose` in the scenario.
 *
 * What check() verifies, state by state (tolerances in CheckerTolerances):
 *
 *  - constraints named by the graph state of each configuration (StateSpec, parsed from the
 *    names that affordance::GraphFactory gives: "free", "g > h[, g2 > h2]",
 *    "g > h | pregrasp|intersec|preplace[ : context]", with a standing robot's stance
 *    " @ c1, c2" appended, and "c | intersec|presupport : context" for lifting a contact c):
 *      grasp g > h       the handle frame h coincides with the gripper frame g up to the handle
 *                        type's free motion: translation error in g's frame (fixed, axial: all
 *                        three components; long, long-axial: x and y, translation along Z free)
 *                        and rotation error (fixed, long: the whole relative rotation angle;
 *                        axial, long-axial: the angle between the two Z axes);
 *      pre-grasp g > h   the same with the handle δ = clearance(g) + clearance(h) ahead of g
 *                        along g's X axis;
 *      placement o       some contact polygon M of o faces some support polygon S (any contact
 *                        of another model): angle between n_M and -n_S, signed distance of M's
 *                        centroid from S's plane minus the scenario's placement margin, and the
 *                        distance of that centroid's projection from S (0 inside); the pair with
 *                        the smallest residual counts;
 *      pre-placement o   the same with the gap margin + δ (δ: largest clearance of o's contacts
 *                        plus largest clearance of all supports);
 *      stance c          a standing robot's contact polygon c (its sole) placed on a surface of
 *                        the environment (a model with a fixed root), as a placement; lifted by
 *                        margin + δ in "c | presupport";
 *      stability         the robot (the models that stand: a free root, documented contacts, no
 *                        handle) statically stable on the vertices of its touching contacts,
 *                        frictionless (thesis Eq. 2.3): min over f ≥ 0 of ‖Σ f_i (n_i; (G − P_i)
 *                        × n_i) − (0, 0, 1, 0, 0, 0)‖, forces in units of m g, n_i minus the
 *                        contact's outward normal, G the centre of mass of the robot's links from
 *                        their URDF inertials — computed by solving the least squares problem on
 *                        every subset of the contacts' columns (an enumeration, no optimizer);
 *    a residual is max(translation error [m], rotation error [rad]). Every object not held by a
 *    grasp of the state is placed (objects with a fixed root are not placed: they only must not
 *    move); in "… | preplace" the object of the pair is held and pre-placed instead;
 *  - leaf invariance (max(translation, rotation angle) of the change of a relative pose): an
 *    object not held does not move relative to the link of the support it rests on; a held object
 *    does not move relative to its gripper frame while the same gripper holds it (only the
 *    object's root link is compared, not the inner joints of an articulated object). The status
 *    of an object (held by g, or not held) comes from each configuration's state; "… | intersec"
 *    keeps the current one. A change of status must happen at a configuration where both the old
 *    and the new status hold (within the residual tolerance): the one before the change (as
 *    ManipulationPath labels it: the motion's state) or the first one after it (as a state's
 *    priority labels it); that configuration is the new reference. A change with neither counts
 *    as a leaf violation of the smaller of the two residuals;
 *  - collisions: FCL boxes, cylinders, spheres and meshes of every link; pairs are every two links
 *    except both static, rigidly attached (no joint with degrees of freedom between them),
 *    adjacent (links of one model whose rigid bodies are joined by one joint with degrees of
 *    freedom), and the pairs disabled by the documentation (<disable_collisions>) or the scenario
 *    (disable_collisions). A pair collides when its penetration depth exceeds
 *    CheckerTolerances::penetration (touching is allowed; a ball resting on its support with the
 *    2 mm placement margin does not even touch). Depth: FCL's contact depth between primitives;
 *    between a mesh and a primitive (FCL reports zero depth there) the largest erosion of the
 *    primitive that still meets the mesh, i.e. how deep the mesh surface reaches into it; two
 *    meshes in contact count as colliding. A primitive wholly inside a closed mesh without
 *    touching its surface is not seen;
 *  - jumps: the largest displacement, between consecutive configurations, of any link origin and
 *    of any corner of the bounding box of any collision shape (so that a rotation of a body
 *    about its own origin counts too);
 *  - joint limits: revolute and prismatic joints within their URDF limits, planar and floating
 *    roots within the scenario's bounds, unit (cos, sin) pairs and quaternions;
 *  - start and goal: the first configuration equals the scenario's start and the last one one of
 *    its goals: joints by name (others are not compared; a goal that lists none leaves the robot
 *    free), objects by their root link's world pose and, for {grasp: "g > h"}, the pose at which h
 *    coincides exactly with g (both, for a goal's object held at a pose).
 */
#ifndef OMPL_MANIP_TESTS_SUPPORT_PATH_CHECKER_
#define OMPL_MANIP_TESTS_SUPPORT_PATH_CHECKER_

#include <Eigen/Geometry>

#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace path_checker
{
    using Pose = Eigen::Isometry3d;

    /** \brief Tolerances of check(). Defaults and why:
        residual 1e-3: the planner's solver stops at 1e-4 on the norm of its own function values
        (translation in m, rotation as a rotation log in rad); our components are bounded by that
        norm (for axial handles the log's tilt part is at least the Z-axis angle), the JSON keeps 10
        significant digits (1e-10 m), so valid paths stay below ~2e-4, while any mutation worth
        catching (a 2 cm shift, a 0.05 rad tilt) is 50 times larger;
        leaf 1e-3: two such solver tolerances (the reference and the compared configuration);
        penetration 1e-3 m: touching is not colliding (FCL reports zero-depth contacts);
        jump 0.01 m: callers densify to about 5 mm of workspace motion per step;
        endpoint 1e-5: start and goal are written with 10 significant digits;
        bounds 1e-6. */
    struct CheckerTolerances
    {
        double residual{1e-3};
        double leaf{1e-3};
        double penetration{1e-3};
        double jump{0.01};
        double endpoint{1e-5};
        double bounds{1e-6};
    };

    /** \brief What a graph state demands: the grasps that hold, and for a way-point state its kind and pair. */
    struct StateSpec
    {
        std::map<std::string, std::string> grasps;  ///< gripper -> handle ("ur5/gripper" -> "ball/handle")
        enum class Waypoint
        {
            None,
            Pregrasp,  ///< context grasps, pair pre-grasped, its object still placed
            Intersec,  ///< context grasps + pair grasped, its object still placed
            Preplace,  ///< context grasps + pair grasped, its object pre-placed
            StanceIntersec,  ///< "c | intersec : S0": S0's stance and c touch, stable on S0's contacts
            Presupport       ///< "c | presupport : S0": S0's stance touches, c lifted by its pre-placement
        } waypoint{Waypoint::None};
        std::string gripper, handle;  ///< the way-point's pair
        /** Standing robots: the stance contacts that touch ("model/contact", the part after " @ "),
            and for a stance way-point the contact being lifted or landed. */
        std::set<std::string> stance;
        bool hasStance{false};
        std::string contact;
        std::string name() const;     ///< a canonical name (pairs sorted by gripper)
    };
    /** \brief Parse a GraphFactory state name; throws std::invalid_argument on a malformed one. */
    StateSpec parseStateName(const std::string &name);
    /** \brief The state a transition's motions lie in, from the transition's name (GraphFactory
        naming: "loop | S", "g > h[ : ctx]", "g < h[ : ctx]", "g >|< h | NN[ : ctx]", "… (cf)"). */
    StateSpec stateOfTransition(const std::string &transitionName);

    /** \brief One configuration of a path to check. */
    struct PathState
    {
        Eigen::VectorXd q;
        std::string state;       ///< graph-state name; if empty, derived from `transition`
        std::string transition;  ///< optional, for messages and to derive the state
        int segment{-1};         ///< optional, for messages
    };

    /** \brief Read the JSON of ManipulationPath::writeJson: its "states" (with "state" when present). */
    std::vector<PathState> readPathJson(const std::string &jsonText);
    std::vector<PathState> readPathJsonFile(const std::string &file);

    /** \brief Worst value of one residual kind over a path. */
    struct ResidualStat
    {
        double max{0.0};
        int index{-1};           ///< where the maximum is
        int firstViolation{-1};  ///< first state above the tolerance, -1 if none
        std::string what;        ///< the constraint at the maximum ("grasp ur5/gripper > ball/handle")
    };

    struct CheckReport
    {
        bool ok{false};
        std::size_t states{0};
        /** Keys: "grasp", "pregrasp", "placement", "preplacement", "stance", "presupport", "stability". */
        std::map<std::string, ResidualStat> residuals;
        ResidualStat leaf;          ///< largest deviation from the reference relative pose
        double maxPenetration{0.0}; ///< deepest contact over all tested pairs (m)
        int collisionStates{0};     ///< configurations with a penetration above the tolerance
        int firstCollision{-1};
        std::string collisionPair;  ///< "linkA | linkB" of the first collision
        double maxJump{0.0};        ///< largest workspace displacement between consecutive states (m)
        int jumpIndex{-1};          ///< state i such that i-1 -> i is the largest displacement
        int jumps{0};               ///< steps above the tolerance
        ResidualStat bounds;        ///< joint limits and normalization
        double startError{0.0}, goalError{0.0};
        bool startOk{false}, goalOk{false};
        std::vector<std::string> problems;  ///< one line per failed check
        std::string message;                ///< all of it, human readable
    };

    /** \brief A scenario's world as the checker sees it. Built once; every method is const. */
    class World
    {
    public:
        /** \brief Load a scenario YAML file (benchmarks/scenarios format) and the files it names. Throws
            std::runtime_error naming the file and element on bad input. */
        explicit World(const std::string &scenarioFile);
        ~World();
        World(const World &) = delete;
        World &operator=(const World &) = delete;

        int nq() const;
        /** \brief World pose of every link ("model/link", in linkNames() order). */
        std::vector<Pose> forwardKinematics(const Eigen::VectorXd &q) const;
        const std::vector<std::string> &linkNames() const;
        int linkIndex(const std::string &name) const;  ///< -1 if unknown
        /** \brief World pose of a gripper or handle frame ("ur5/gripper", "ball/handle"), from link poses. */
        Pose framePose(const std::vector<Pose> &links, const std::string &frame) const;
        std::vector<std::string> frameNames() const;  ///< grippers and handles
        /** \brief Contact polygons ("model/contact") and, from link poses, their world centroid and
            outward normal (right-hand rule on the vertex order). */
        std::vector<std::string> contactNames() const;
        void contactPlane(const std::vector<Pose> &links, const std::string &contact, Eigen::Vector3d &centroid,
                          Eigen::Vector3d &normal) const;
        /** \brief Joint names ("model/joint") with degrees of freedom, in configuration order, and their first
            coordinate. */
        std::vector<std::pair<std::string, int>> jointCoordinates() const;
        /** \brief A random configuration within the joint limits (uniform angles, unit quaternions). */
        Eigen::VectorXd randomConfiguration(std::mt19937 &rng) const;

        /** \brief The link pairs collision-tested ("a | b" sorted), for the consistency test. */
        std::set<std::pair<std::string, std::string>> testedLinkPairs() const;
        /** \brief Deepest penetration over the tested pairs at q, and the pair; 0 if none touch. */
        double penetration(const Eigen::VectorXd &q, std::string *pair = nullptr) const;

        /** \brief Residuals (see the file comment) at q; -1 when the name is unknown. */
        double graspResidual(const std::vector<Pose> &links, const std::string &gripper, const std::string &handle,
                             bool pregrasp) const;
        double placementResidual(const std::vector<Pose> &links, const std::string &object, bool preplacement,
                                 int *supportLink = nullptr) const;
        /** \brief Stance residual of a standing robot's contact (placed, or pre-placed) and the
            stability residual of a robot on a set of its contacts (see the file comment); -1 for an
            unknown contact. */
        double stanceResidual(const std::vector<Pose> &links, const std::string &contact, bool presupport) const;
        double stabilityResidual(const std::vector<Pose> &links, const std::set<std::string> &contacts) const;
        /** \brief Models with handles; which of them have a floating or planar root (placeable). */
        std::vector<std::string> objects() const;
        bool placeable(const std::string &object) const;
        /** \brief The model a gripper, handle or link name belongs to. */
        static std::string modelOf(const std::string &name);
        double placementMargin() const;

        /** \brief Check a path (see the file comment). */
        CheckReport check(const std::vector<PathState> &path, const CheckerTolerances &tolerances = {}) const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace path_checker

#endif
