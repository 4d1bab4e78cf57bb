/* ompl_manip — automatic constraint-graph generation (thesis Sec. 4.2, Alg. 4.1–4.4).
 *
 * Input: a built device holding the models and the frames of their documentation (added while
 * building it, by addDocumentationFrames), and the documentation of each model. A model with at
 * least one handle is an object. An object whose root joint is floating or planar is placed on
 * contact surfaces when no gripper holds it (its contact polygons against those of every other
 * model); an object with a fixed root (a drawer, a door) is always "placed": its joints stay
 * still when nobody holds it. Grippers come from every model's documentation.
 *
 * States (Alg. 4.1, 4.2): one per injective mapping "some grippers → handles" allowed by the
 * rules, enumerated by increasing number of grasps, named "ur5/gripper > ball/handle" (pairs
 * joined by ", "; "free" when nobody grasps). A configuration in the intersection of a state with
 * n grasps and one with n+1 grasps belongs to the latter (Sec. 3.1.1: a state included in another
 * has the higher priority), so the factory registers states in the graph by *decreasing* number
 * of grasps (ConstraintGraph: first added wins); their enumeration order is kept in the names'
 * creationOrder output of build().
 *
 * Transitions between a state S0 and the state S1 with one more grasp g > h (Alg. 4.3, 4.4):
 *  - Guidance::None (Table 3.1, first column): "g > h" from S0 to S1 in S0 on S0's
 *    parametrization, "g < h" from S1 to S0 in S1 on S1's, and their crossed-foliation copies;
 *  - Guidance::States (second column): the way-point states of Table 4.1 — "g > h | pregrasp",
 *    "g > h | intersec" (grasp and placement), "g > h | preplace" — as plain states, and the
 *    transitions of Table 4.2 between them ("g > h | 01" … "g > h | 43") as plain transitions;
 *  - Guidance::Waypoints (third column): the same states and transitions, internal to the two
 *    way-point transitions "g > h" (S0 → S1) and "g < h" (S1 → S0), plus their crossed-foliation
 *    copies "g > h (cf)" (first step crossing the grasp foliation) and "g < h (cf)" (first step
 *    crossing the placement foliation).
 * When the object of h is already held, or is not placeable (fixed root), the placement way-points
 * are dropped (Sec. 4.2.2): S0 → pregrasp → S1. Every state has a loop "loop | <state>" on its own
 * parametrization. Crossed-foliation copies (names ending in " (cf)") cross the foliation of their
 * own pair only: a grasp g > h that of how h sits in g (the grasp's parametrization, over S1: the
 * foliation "foliation | grasp g > h | S1"), a release that of where h's object rests (its
 * placement parametrization, or an object with a fixed root its locked joints, over S0:
 * "foliation | placement <object> | S0"), added with ConstraintGraph::addFoliation. Not the
 * whole loop of S1 or S0: that leaf fixes every other object too, so with several objects two
 * components could only meet where all of them already coincide. A copy is made only where its
 * foliation is not trivial and the first step's own leaf does not already fix it (a fixed-root
 * object's release step moves in S0, whose leaf holds the object's joints: the crossing could only
 * meet its own leaf), and only with crossedFoliation on.
 *
 * Robots that stand (thesis Sec. 2.3.2, 5.3.1). A model with a floating or planar root, no handle
 * and documented contacts is a standing robot: its contacts (the soles, a hand that may lean on a
 * surface) are *stance contacts*, placed on the contact surfaces of the environment (the models
 * with a fixed root) by the placement constraints of Eq. 4.8 — a foot may slide on its step, its
 * position there is the leaf parameter of Eq. 4.10 — and they are no support for objects. Every
 * state is then a grasp mapping together with a stance: the set of stance contacts that touch,
 * at least one per standing robot. A stance's validation holds its contacts' placements at level
 * 0 and the robot's stability over the contacts' points at level 1 (GraphFactoryOptions::stability;
 * stability is evaluated only where the contacts hold). Its parametrization is the contacts'
 * placement parametrizations. State names gain the stance: "free @ humanoid/left_foot,
 * humanoid/right_foot". Between a stance S1 and S0 = S1 minus a contact c (same grasps):
 *  - Guidance::None: "c lift : S0" from S1 to S0 in S1, "c land : S0" from S0 to S1 in S0 and its
 *    crossed-foliation copy "c land : S0 (cf)", crossing the foliation of where c lands
 *    ("foliation | stance c | S1", c's placement parametrization over S1);
 *  - way-point states "c | intersec : S0" (S1's contacts, stable on S0's) and "c | presupport : S0"
 *    (S0, with c at its pre-placement distance: the foot lifted straight up by its clearance), steps
 *    "c lift | 01" (S1 → intersec, in S1), "c lift | 12" (intersec → presupport, in S0, c's
 *    position on its surface kept), "c lift | 23" (presupport → S0, in S0) and back, "c land | 32",
 *    "| 21", "| 10"; as way-point transitions "c lift : S0" and "c land : S0", the landing's
 *    crossed-foliation copy crossing where c lands.
 * Every grasp transition then runs within one stance (its names gain the context of that state).
 */
#ifndef OMPL_MANIP_AFFORDANCE_GRAPH_FACTORY_
#define OMPL_MANIP_AFFORDANCE_GRAPH_FACTORY_

#include "ompl_manip/affordance/DocumentationFrames.h"
#include "ompl_manip/affordance/ManipulationConstraints.h"
#include "ompl_manip/graph/ConstraintGraph.h"

#include <map>

namespace ompl_manip
{
    namespace affordance
    {
        /** \brief The three graphs of Table 3.1. */
        enum class Guidance
        {
            None,      ///< (A) the bare states and transitions
            States,    ///< (B) way-point states as plain states and transitions
            Waypoints  ///< (C) way-point transitions
        };
        const char *guidanceName(Guidance guidance);  // "none", "states", "waypoint"
        /** \brief From "none" | "states" | "waypoint" (also "A" | "B" | "C"); throws std::invalid_argument. */
        Guidance guidanceFromName(const std::string &name);

        /** \brief Allow or forbid the pairs whose gripper and handle names ("model/name") both match
            the ECMAScript regular expressions (whole-name match). The first rule matching a pair
            decides; a pair no rule matches is allowed. */
        struct Rule
        {
            std::string gripper{".*"};
            std::string handle{".*"};
            bool allow{true};
        };

        /** \brief The stability criterion of a standing robot's stances (thesis Sec. 2.3, Appendix B). */
        enum class StabilityCriterion
        {
            None,               ///< contacts only (a robot that cannot fall)
            CenterOfMass,       ///< Appendix B: CoM above the contact's centre (one contact), above the
                                ///< segment between the two contacts' centres (two), above the centre
                                ///< of all points (more)
            StaticEquilibrium   ///< the frictionless multi-contact criterion (Eq. 2.3–2.6)
        };
        const char *stabilityCriterionName(StabilityCriterion criterion);  // "none", "com", "static_equilibrium"
        /** \brief From "none" | "com" | "static_equilibrium"; throws std::invalid_argument. */
        StabilityCriterion stabilityCriterionFromName(const std::string &name);

        struct GraphFactoryOptions
        {
            StabilityCriterion stability{StabilityCriterion::StaticEquilibrium};
            Guidance guidance{Guidance::Waypoints};
            bool crossedFoliation{true};
            /** Gap kept between placed polygons (m): resting is then not a collision. */
            double placementMargin{0.002};
            double loopWeight{1.0};        ///< weight of the loop transitions
            double transitionWeight{1.0};  ///< weight of every other choosable transition
        };

        class GraphFactory
        {
        public:
            /** \brief A factory on a built device; it never changes the device. */
            explicit GraphFactory(model::DeviceConstPtr device);

            /** \brief Register the documentation of a model in the device: looks up the frames of its
                grippers ("model/gripper"), handles and contacts, which addDocumentationFrames added
                while building the device. Throws DocumentationError naming the file, element and value
                if a link is unknown, a name is used twice, a frame is missing (naming the frame) or is
                not the documented one, or the model already has a documentation. */
            void addDocumentation(const std::string &model, const Documentation &documentation);
            void addRule(const Rule &rule);
            void setRules(std::vector<Rule> rules);
            const std::vector<Rule> &rules() const
            {
                return rules_;
            }

            /** \brief Build a graph (validated). Throws std::invalid_argument on an inconsistent world (a
                placeable object without contact surface, no support for it, a bad rule pattern).
                creationOrder (if given) receives the state names in the order Alg. 4.1 creates them. */
            graph::ConstraintGraphPtr build(const GraphFactoryOptions &options = GraphFactoryOptions(),
                                            std::vector<std::string> *creationOrder = nullptr) const;

            /** \brief Names "model/name". */
            const std::vector<std::string> &grippers() const
            {
                return gripperNames_;
            }
            const std::vector<std::string> &handles() const
            {
                return handleNames_;
            }
            /** \brief Models with handles. */
            std::vector<std::string> objects() const;
            /** \brief Whether a pair passes the rules (and the gripper and handle are of different models). */
            bool allowed(const std::string &gripper, const std::string &handle) const;
            /** \brief The grasp constraints of a pair (built on demand; throws std::invalid_argument on
                an unknown name). */
            GraspConstraints graspConstraints(const std::string &gripper, const std::string &handle) const;
            /** \brief The placement constraints of a placeable object, null pointers if it is not placeable. */
            PlacementConstraints placementConstraints(const std::string &object, double margin) const;
            /** \brief The name build() gives the state of a set of grasps (gripper, handle): the pairs
                "g > h" in the order of grippers(), joined by ", "; "free" for none. Throws
                std::invalid_argument naming the value on an unknown gripper or handle, a gripper or a
                handle used twice, or a pair the rules forbid (no graph has that state). */
            std::string stateName(const std::vector<std::pair<std::string, std::string>> &grasps) const;
            /** \brief The name build() gives a state with grasps and, for standing robots, the stance
                contacts that touch ("model/contact"): stateName(grasps), then " @ " and the contacts in
                the order of stanceContacts(). Throws std::invalid_argument naming the value on an unknown
                or repeated contact, a standing robot without contact, or a stance given when there is
                no standing robot. */
            std::string stateName(const std::vector<std::pair<std::string, std::string>> &grasps,
                                  const std::vector<std::string> &stance) const;
            /** \brief Whether the object has a floating or planar root joint (a standing robot is not
                placed as an object is: it stands on its stance contacts). */
            bool placeable(const std::string &object) const;
            /** \brief Whether a model stands: a floating or planar root, no handle, documented contacts. */
            bool standing(const std::string &model) const;
            /** \brief The stance contacts of the standing robots, "model/contact". */
            std::vector<std::string> stanceContacts() const;
            /** \brief The stability constraint of a standing robot on a set of its stance contacts (the
                criterion of `criterion`; null for None); throws std::invalid_argument on an unknown
                contact or an empty set. */
            constraints::ConstraintPtr stabilityConstraint(const std::vector<std::string> &contacts,
                                                           StabilityCriterion criterion) const;
            /** \brief Documentation of a model (throws std::invalid_argument if none was added). */
            const Documentation &documentation(const std::string &model) const;
            const model::DeviceConstPtr &device() const
            {
                return device_;
            }

        private:
            /** Whether the model's root joint is floating or planar. */
            bool hasFreeRoot(const std::string &modelName) const;
            struct GripperEntry
            {
                std::string name, model;
                int frame;
                double clearance;
            };
            struct HandleEntry
            {
                std::string name, model;
                int frame;
                double clearance;
                HandleType type;
            };
            model::DeviceConstPtr device_;
            std::map<std::string, Documentation> documentation_;
            std::vector<GripperEntry> grippers_;
            std::vector<HandleEntry> handles_;
            std::vector<std::string> gripperNames_, handleNames_;
            struct StanceEntry
            {
                std::string name, model;
                ContactPolygon polygon;
                std::vector<stability::ContactPoint> points;
            };
            std::map<std::string, std::vector<ContactPolygon>> contacts_;  // by model: supports (and objects' own)
            std::vector<StanceEntry> stance_;                            // the standing robots' contacts
            std::vector<Rule> rules_;
        };
    }  // namespace affordance
}  // namespace ompl_manip

#endif
