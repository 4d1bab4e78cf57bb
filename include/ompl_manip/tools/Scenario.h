/* ompl_manip — scenario files (YAML, yaml-cpp): a manipulation problem and its benchmark.
 *
 *   name: ur5_ball_in_box                  # experiment name (letters, digits, _ -)
 *   models:                                # in order; paths relative to the scenario file
 *     - name: ur5                          # letters, digits, _ - (device names become "ur5/...")
 *       urdf: ../../demos/models/ur5.urdf
 *       documentation: ../../demos/models/ur5.srdf    # optional
 *       root_joint: fixed                  # fixed (default) | planar | floating
 *       pose: {xyz: [-0.25, 0, 0.75], rpy: [0, 0, 3.14159]}   # root joint frame in the world
 *       bounds: {lower: [-1, -1, 0], upper: [1, 1, 2]}        # planar (x y) / floating (x y z):
 *                                                             # translation bounds in the root
 *                                                             # joint frame (default ±2)
 *       locked_joints: {left_elbow: -0.3}   # optional: joints held at a value (URDF names; fixed
 *                                           # in the device: no coordinate, not planned)
 *   disable_collisions:                    # optional, pairs of device link names
 *     - [ur5/left_finger_link, ball/base_link]
 *   rules:                                 # optional (affordance::Rule): first match decides
 *     - {gripper: "ur5/.*", handle: "ball/.*", allow: true}
 *   graph:                                 # optional
 *     crossed_foliation: true
 *     placement_margin: 0.002              # 0 to 1 (m)
 *     collision_step: 0.02                 # configuration-space distance between collision checks (see Ranges)
 *     max_points_per_unit_length: 20       # N_max of the path projectors (1 to 1e6)
 *     lipschitz: bound                     # the only value: proven segment bounds (Appendix A)
 *     stability: static_equilibrium        # standing robots' criterion: static_equilibrium | com | none
 *   start:
 *     joints: {ur5/shoulder_pan_joint: 0.0, ...}   # by device joint name; others neutral
 *     objects:                             # an object's root pose, or the pose a grasp gives it
 *       ball: {xyz: [0.3, 0, 0.792], rpy: [0, 0, 0]}
 *     stance: [humanoid/left_foot, humanoid/right_foot]   # standing robots: the contacts that touch
 *                                          # (optional; default every stance contact)
 *   goal:                                  # one configuration or region, or a list of them
 *     joints: {...}
 *     objects:
 *       ball: {grasp: "ur5/gripper > ball/handle"}     # the pose that puts the handle in the gripper
 *   planners:                              # benchmarked in this order
 *     - name: MRRT_waypoint                # unique (letters, digits, _ - . +); in the .log and the plots
 *       type: MRRT                         # one of plannerTypes()
 *       graph: waypoint                    # none | states | waypoint (affordance::Guidance)
 *       parameters: {range: 0}             # OMPL planner parameters (ParamSet), as strings
 *   time_limit: 10                         # seconds per run (> 0, at most 1e6)
 *   runs: 20                               # 1 to 1e6
 *   seed: 1                                # 1 to 4294967295 (ompl::RNG refuses 0)
 *   output: results/ur5_ball_in_box        # relative to the current directory (empty: the runner's default)
 *   optimize: 1                            # s of path optimization after each solved run (0: none; default 1)
 *   timing:                                # time parameterization of `plan` (all optional)
 *     acceleration: 2                      # limit of every joint (rad/s², m/s²; default 2)
 *     velocity: 1                          # limit of joints without a URDF one (default 1)
 *     period: 0.01                         # sampling period of the trajectory written (s)
 *
 * Object poses (start.objects, goal.objects) are world poses of the object's root link. They become
 * the root joint's coordinates relative to its frame (models[i].pose): for a floating root the
 * translation (within `bounds`) and the quaternion (w >= 0), for a planar one x, y and the angle —
 * the pose must then lie in the joint frame's z = 0 plane, turned about its z axis only. A grasp
 * "g > h" gives the object the root pose at which the handle frame h coincides with the gripper
 * frame g at the configuration of the other joints (robot joints, and objects that have a pose);
 * the handle must belong to the object. Objects not listed keep the neutral root coordinates (in
 * the start and in a goal that is one configuration).
 *
 * Goals by object poses. A goal that fixes every joint — each joint with coordinates listed in
 * `joints`, or the root of an object listed in `objects` — is one configuration. A goal that
 * leaves a joint free (the usual case: objects only, "these objects there") is a region
 * (graph/GoalRegion.h): the configurations of the graph state of its grasps ("free" if none) with
 * the listed joints and the listed objects' roots at their values, the other joints free. Its
 * samples are drawn lazily while the planner runs (GraphGoalRegion, an OMPL GoalLazySamples);
 * the first one projects the start's values of the free joints (so the robot often ends where it
 * started). ScenarioWorld refuses a region (the key named) whose placed object is off every
 * contact surface, whose moved object (goal pose != start pose) no allowed grasp holds within the
 * joint limits in ScenarioLimits::reachAttempts attempts per grasp, or of which no collision-free
 * configuration is found in ScenarioLimits::goalSampleAttempts attempts. In a goal, an object may
 * take a pose and a grasp together ({xyz, rpy, grasp: "g > h"}): held by g at that pose (a placard
 * turned in the air, say); the start takes one or the other.
 *
 * Three steps, three units (tools/):
 *   - loadScenario() (the reader) checks the syntax (types, required keys, unknown or duplicate
 *     keys, values in range, files that must exist, planner types known to the planner registry)
 *     and throws ScenarioError whose message reads `<file>: <key path>: <what is wrong> "<value>"`
 *     followed by the YAML line, e.g.
 *     `/x/s.yaml: planners[1].graph: unknown graph "foo": expected none, states or waypoint (line 14)`.
 *     It builds nothing random, so a program reads the file once, then seeds ompl::RNG from it.
 *   - checkScenarioPlanners() (tools/ScenarioPlanners.h) tries each planner's parameters on a
 *     planner of its type (building a planner draws from ompl::RNG's seed generator: call it after
 *     seeding; ScenarioWorld calls it first).
 *   - ScenarioWorld (tools/ScenarioWorld.h) then loads the world and checks it against the
 *     documentation: unknown file,
 * gripper, handle, joint or model; a start in no graph state; a goal object off every contact
 * surface; start or goal in collision; a collision step the space cannot use; MRRT
 * transition_weights naming no transition of the planner's graph.
 *
 * Ranges (ScenarioLimits; every number must also be finite — .nan, .inf are errors):
 *   - one YAML document per file (a second `---` document is an error);
 *   - names (name, models[i].name, planners[i].name): 1 to 100 characters of the set given above;
 *   - lengths (pose xyz, bounds, start/goal object xyz) and joint values: |x| <= 1000 (m or rad);
 *     bounds lower < upper; revolute and prismatic joint values within the joint's URDF limits;
 *   - angles (rpy): |x| <= 100 rad;
 *   - graph.placement_margin: 0 to 1 (m);
 *   - graph.collision_step: > 0 and at most 10 when read; with the world, below the maximum extent
 *     E of the configuration space (OMPL's longest valid segment fraction, step / E, lies in
 *     (0, 1)) and at least E / 1e6 (a motion across the space is checked within PathWalker's
 *     default budget of 1e6 samples);
 *   - graph.max_points_per_unit_length: 1 to 1e6;
 *   - time_limit: > 0 and at most 1e6 s;  runs: 1 to 1e6;  optimize: 0 to 1e6 s;
 *   - timing.acceleration, timing.velocity: > 0 and at most 1e4; timing.period: > 0 and at most 1e6 s;
 *   - seed: 1 to 4294967295 (the values ompl::RNG's seed generator tells apart), decimal digits
 *     only: "0x1", "+1", "1.5", "-1", "", "007" are errors (so is `--seed` on the command line);
 *   - rules[i].gripper and .handle: valid ECMAScript regular expressions of at most 1000
 *     characters and at most 32 nested groups (std::regex compiles and matches recursively);
 *   - planner parameters: the type of the parameter (numbers parse whole and are finite),
 *     accepted by the planner's setParam, not below the lower end of the parameter's range
 *     suggestion ("0.:1.:100." refuses -1); MRRT's transition_weights ("name=w;name=w", w >= 0)
 *     parsed at load by the planner's own parser (MRRT::parseTransitionWeights), its names
 *     checked against the graph by ScenarioWorld.
  */
#ifndef OMPL_MANIP_TOOLS_SCENARIO_
#define OMPL_MANIP_TOOLS_SCENARIO_

#include "ompl_manip/affordance/GraphFactory.h"
#include "ompl_manip/model/LieGroup.h"

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        class ScenarioError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
        };

        /** \brief The ranges loadScenario() and ScenarioWorld enforce (see the file comment). */
        struct ScenarioLimits
        {
            static constexpr std::size_t maxNameLength = 100;
            static constexpr double maxLength = 1e3;        ///< |xyz|, bounds, joint values (m or rad)
            static constexpr double maxAngle = 100.0;       ///< |rpy| (rad)
            static constexpr double maxPlacementMargin = 1.0;
            static constexpr double maxCollisionStep = 10.0;
            /** \brief collision_step >= extent / this (PathWalker's default sample budget). */
            static constexpr double maxChecksPerExtent = 1e6;
            static constexpr double minPointsPerUnitLength = 1.0;
            static constexpr double maxPointsPerUnitLength = 1e6;
            static constexpr double maxTimeLimit = 1e6;     ///< seconds
            static constexpr double maxTimingValue = 1e4;   ///< timing.acceleration, timing.velocity
            static constexpr unsigned int maxRuns = 1000000;
            static constexpr unsigned long maxSeed = 4294967295ul;
            static constexpr std::size_t maxPatternLength = 1000;
            static constexpr int maxPatternNesting = 32;
            /** \brief A goal region's check: attempts to draw a collision-free configuration of it. */
            static constexpr unsigned int goalSampleAttempts = 2000;
            /** \brief Attempts per allowed grasp to hold a moved object at its goal pose. */
            static constexpr unsigned int reachAttempts = 200;
        };

        /** \brief A seed as the scenario's `seed` and `--seed` take it: decimal digits only, no sign,
            no leading zero, 1 to ScenarioLimits::maxSeed; empty if the text is not one. */
        std::optional<unsigned int> parseSeed(const std::string &text);

        struct ModelSpec
        {
            std::string name;
            std::string urdf;           ///< absolute path
            std::string documentation;  ///< absolute path, empty if none
            model::JointType rootJoint{model::JointType::Fixed};
            model::Transform pose;
            /** \brief Translation bounds of a planar (x, y; z unused) or floating root, in its joint frame. */
            Eigen::Vector3d lower{-2.0, -2.0, -2.0}, upper{2.0, 2.0, 2.0};
            /** \brief Joints held at a value (URDF names, no model prefix): fixed in the device (model::LockedJoints). */
            model::LockedJoints lockedJoints;
        };

        /** \brief The pose of an object's root: given, or the one that makes a grasp exact. */
        struct ObjectPlacement
        {
            std::optional<model::Transform> pose;
            std::string grasp;  ///< "gripper > handle" (with a pose too: held there, goals only)
        };

        struct ConfigurationSpec
        {
            std::map<std::string, double> joints;
            std::map<std::string, ObjectPlacement> objects;
            /** The stance contacts of standing robots that touch ("model/contact"); stanceGiven false:
                every stance contact (both feet down). */
            std::vector<std::string> stance;
            bool stanceGiven{false};
            std::string key;  ///< its key path in the file ("start", "goal", "goal[1]"), for messages
        };

        struct PlannerSpec
        {
            std::string name;
            std::string type;
            affordance::Guidance graph{affordance::Guidance::Waypoints};
            std::map<std::string, std::string> parameters;
            std::string key;  ///< its key path in the file ("planners[1]"), for messages
        };

        struct Scenario
        {
            std::string file;       ///< the scenario file (absolute), or loadScenarioString's source name
            std::string name;
            std::vector<ModelSpec> models;
            std::vector<std::pair<std::string, std::string>> disabledCollisions;
            std::vector<affordance::Rule> rules;
            bool crossedFoliation{true};
            double placementMargin{0.002};
            affordance::StabilityCriterion stability{affordance::StabilityCriterion::StaticEquilibrium};
            double collisionStep{0.02};
            double maxPointsPerUnitLength{20.0};
            ConfigurationSpec start;
            std::vector<ConfigurationSpec> goals;
            std::vector<PlannerSpec> planners;
            double timeLimit{10.0};
            unsigned int runs{10};
            unsigned int seed{1};
            std::string output;  ///< as written (relative to the working directory)
            /** \brief `optimize`: seconds of manipulation path optimization (planners::ManipulationPathOptimizer)
                after each solved run of `plan` and `benchmark`; 0: none. */
            double optimizeTime{1.0};
            /** \brief `timing`: the time parameterization of `plan` (planners::timeParameterize): the
                acceleration limit of every joint, the velocity limit of joints without a URDF one (floating
                and planar roots, objects), the sampling period of the trajectory written (s). */
            struct Timing
            {
                double acceleration{2.0};
                double velocity{1.0};
                double period{0.01};
            } timing;
            /** \brief The YAML line (1-based) of each key path read ("planners[1].graph"), for messages. */
            std::map<std::string, int> lines;
        };

        /** \brief Parse and check a scenario file (syntax and values; no model is loaded, no planner or
            anything else random is built: the planner parameters are checked by checkScenarioPlanners,
            which ScenarioWorld calls). */
        Scenario loadScenario(const std::string &file);
        /** \brief Same from a string; relative paths are resolved against `directory`; `sourceName` stands
            for the file in messages and in Scenario::file. */
        Scenario loadScenarioString(const std::string &yaml, const std::string &sourceName, const std::string &directory);

    }  // namespace tools
}  // namespace ompl_manip

#endif
