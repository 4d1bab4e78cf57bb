/* ompl_manip — contact polygons and the placement function (thesis Sec. 4.1.2, Eq. 4.5–4.11).
 *
 * For an object polygon M and a support polygon S (frames R_M, R_S: origin at the centroid, X the
 * outward normal, Y towards the first vertex), with M' = R_M · Rz(π) the object frame turned so
 * that its X points into the object:
 *
 *   p = R_Sᵀ (o_M − o_S)              (v: the translation of M' in S; Rz(π) does not move the origin)
 *   R = R_Sᵀ R_M Rz(π),  ω = log R     (spatial log, ‖ω‖ ≤ π)
 *   Q = (p_y, p_z)                     (C_M projected onto S's plane, in S's (y, z))
 *   c = Q if Q ∈ S, else the closest point of S's boundary
 *   d = √(p_x² + ‖Q − c‖²)            (Eq. 4.7 with ‖Q − c‖ in place of ‖C_S Q‖ outside S)
 *
 * The closest pair by d (first on ties) gives the value. Jacobians: with J_lin, J_ang the
 * translation and rotation rows of RelativeTransformation(S, M) (relative velocities expressed in
 * S), dp = J_lin and dω = J_l⁻¹(ω) J_ang: the rotation rows are spatial angular velocities of R
 * (δR = [w]× R), and log(exp(w) exp(ω)) = ω + J_l⁻¹(ω) w (model::so3LeftJacobianInverse). The
 * clamp c is piecewise linear in Q: dc = dQ inside, dc = u uᵀ dQ in the region of an edge of unit
 * direction u (so d(Q − c) = n nᵀ dQ with n the edge's in-plane normal), dc = 0 in the region of
 * a vertex (so d(Q − c) = dQ).
 */
#include "ompl_manip/affordance/ManipulationConstraints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_manip
{
    namespace affordance
    {
        namespace
        {
            /* Scratch slots of the FunctionWorkspace used by PlacementFunction::compute. Slots 0-1 are
               RelativeTransformation's, 16-20 Constraint's and ConstraintSet's, 24 OmplConstraint's
               (held while our compute runs): ours start above. */
            constexpr std::size_t kSlotJacobianM = 26;
            constexpr std::size_t kSlotJacobianS = 27;
            constexpr std::size_t kSlotLinear = 28;
            constexpr std::size_t kSlotAngular = 29;
            constexpr std::size_t kSlotScratch = 30;
            constexpr std::size_t kSlotLog = 31;

            /* Points of S's plane closer than this to S (in m) count as inside. */
            constexpr double kInsideTolerance = 1e-12;

            using Polygon2d = std::vector<Eigen::Vector2d, Eigen::aligned_allocator<Eigen::Vector2d>>;

            /* Twice the signed area (> 0 counter-clockwise in (y, z)). */
            double signedArea2(const Polygon2d &v)
            {
                double a = 0.0;
                const std::size_t k = v.size();
                for (std::size_t i = 0; i < k; ++i)
                {
                    const Eigen::Vector2d &p = v[i], &q = v[(i + 1) % k];
                    a += p.x() * q.y() - p.y() * q.x();
                }
                return a;
            }

            double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
            {
                return a.x() * b.y() - a.y() * b.x();
            }

            /* Which part of S's plane Q lies in: it decides the derivative of c. */
            enum class Region
            {
                Inside,
                Edge,
                Vertex
            };

            struct Clamp
            {
                Region region{Region::Inside};
                Eigen::Vector2d closest{Eigen::Vector2d::Zero()};
                Eigen::Vector2d edgeDirection{Eigen::Vector2d::Zero()};  ///< unit, Region::Edge only
                int feature{-1};  ///< the edge (Region::Edge) or vertex (Region::Vertex) index
            };

            /* c = Q clamped to the convex polygon (either winding), and Q's region. */
            Clamp clampToPolygon(const Polygon2d &v, const Eigen::Vector2d &Q)
            {
                Clamp out;
                const std::size_t k = v.size();
                const double orientation = signedArea2(v) >= 0.0 ? 1.0 : -1.0;
                bool inside = true;
                for (std::size_t i = 0; i < k && inside; ++i)
                {
                    const Eigen::Vector2d e = v[(i + 1) % k] - v[i];
                    // Inside (left of every edge for a counter-clockwise polygon), with a tolerance
                    // scaled by the edge length (the cross product is the distance times it).
                    if (orientation * cross2(e, Q - v[i]) < -kInsideTolerance * e.norm())
                        inside = false;
                }
                if (inside)
                {
                    out.region = Region::Inside;
                    out.closest = Q;
                    return out;
                }
                double best = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < k; ++i)
                {
                    const Eigen::Vector2d &a = v[i];
                    const Eigen::Vector2d e = v[(i + 1) % k] - a;
                    const double l2 = e.squaredNorm();
                    const double t = l2 > 0.0 ? (Q - a).dot(e) / l2 : 0.0;
                    // The closest point of the edge: a vertex (t clamped to 0 or 1) or interior.
                    const Region region = t <= 0.0 || t >= 1.0 ? Region::Vertex : Region::Edge;
                    const Eigen::Vector2d c =
                        t <= 0.0 ? a : (t >= 1.0 ? Eigen::Vector2d(v[(i + 1) % k]) : Eigen::Vector2d(a + t * e));
                    const double d2 = (Q - c).squaredNorm();
                    if (d2 < best)
                    {
                        best = d2;
                        out.region = region;
                        out.closest = c;
                        out.feature = region == Region::Edge ? static_cast<int>(i)
                                                              : static_cast<int>(t <= 0.0 ? i : (i + 1) % k);
                        if (region == Region::Edge)
                            out.edgeDirection = e / std::sqrt(l2);
                    }
                }
                return out;
            }

            /* Everything about the closest pair that compute() and closestContact() need. */
            struct PairState
            {
                int object{-1}, support{-1};
                double distance{std::numeric_limits<double>::infinity()};
                Eigen::Vector3d p{Eigen::Vector3d::Zero()};
                Eigen::Vector2d Q{Eigen::Vector2d::Zero()};
                Clamp clamp;
            };

            PairState closestPair(const std::vector<ContactPolygon> &objects,
                                  const std::vector<ContactPolygon> &supports, const model::DeviceData &data)
            {
                PairState best;
                for (std::size_t i = 0; i < objects.size(); ++i)
                {
                    const model::Transform &M = data.framePoses[objects[i].frame];
                    for (std::size_t j = 0; j < supports.size(); ++j)
                    {
                        const model::Transform &S = data.framePoses[supports[j].frame];
                        const Eigen::Vector3d p = S.R.transpose() * (M.p - S.p);
                        const Eigen::Vector2d Q(p.y(), p.z());
                        const Clamp clamp = clampToPolygon(supports[j].vertices, Q);
                        const double d = std::sqrt(p.x() * p.x() + (Q - clamp.closest).squaredNorm());
                        // Ties: the first pair in (object, support) order; a NaN (from a NaN q) keeps
                        // the first pair, so that the value is NaN rather than out of range.
                        if (d < best.distance || best.object < 0)
                        {
                            best.object = static_cast<int>(i);
                            best.support = static_cast<int>(j);
                            best.distance = d;
                            best.p = p;
                            best.Q = Q;
                            best.clamp = clamp;
                        }
                    }
                }
                return best;
            }

            /* ω = log(R_Sᵀ R_M Rz(π)). Rz(π) negates the first two columns. */
            Eigen::Vector3d relativeLog(const model::Transform &S, const model::Transform &M)
            {
                Eigen::Matrix3d R = S.R.transpose() * M.R;
                R.leftCols<2>() *= -1.0;
                return model::so3Log(R);
            }

            model::DeviceConstPtr checkedDevice(model::DeviceConstPtr device, const std::string &name)
            {
                if (!device)
                    throw std::invalid_argument("PlacementFunction '" + name + "': null device");
                return device;
            }

            void checkPolygons(const std::vector<ContactPolygon> &polygons, const model::Device &device,
                               const std::string &who, const char *kind, bool checkConvex)
            {
                if (polygons.empty())
                    throw std::invalid_argument(who + ": no " + kind + " polygon");
                const int frames = static_cast<int>(device.frames().size());
                for (const auto &polygon : polygons)
                {
                    const std::string what = who + ": " + kind + " polygon '" + polygon.name + "'";
                    if (polygon.frame < 0 || polygon.frame >= frames)
                        throw std::invalid_argument(what + " has frame index " + std::to_string(polygon.frame) +
                                                    ", the device has " + std::to_string(frames) + " frames");
                    if (polygon.vertices.size() < 3)
                        throw std::invalid_argument(what + " has " + std::to_string(polygon.vertices.size()) +
                                                    " vertices, at least 3 are needed");
                    for (const auto &v : polygon.vertices)
                        if (!v.allFinite())
                            throw std::invalid_argument(what + " has a non-finite vertex");
                    if (!(polygon.clearance >= 0.0) || !std::isfinite(polygon.clearance))
                        throw std::invalid_argument(what + " has clearance " + std::to_string(polygon.clearance) +
                                                    ", expected a finite value >= 0");
                    if (!checkConvex)
                        continue;
                    // The clamp assumes a convex polygon with a non-zero area: every turn has the
                    // sign of the polygon's winding.
                    const double area = signedArea2(polygon.vertices);
                    if (!(std::abs(area) > 0.0))
                        throw std::invalid_argument(what + " has zero area");
                    const std::size_t k = polygon.vertices.size();
                    for (std::size_t i = 0; i < k; ++i)
                    {
                        const Eigen::Vector2d e0 = polygon.vertices[(i + 1) % k] - polygon.vertices[i];
                        const Eigen::Vector2d e1 = polygon.vertices[(i + 2) % k] - polygon.vertices[(i + 1) % k];
                        if (!(cross2(e0, e1) * area > 0.0))
                            throw std::invalid_argument(what + " is not strictly convex at vertex " +
                                                        std::to_string((i + 1) % k));
                    }
                }
            }
        }  // namespace

        namespace
        {
            /* The polygon of a contact surface in its frame (origin at the centroid, X the outward
               normal, Y towards the first vertex), whose placement in the link goes to `placement`;
               polygon.frame is the device's frame of that name if it has one (checked to be this
               contact's), else -1. `who` starts the messages. */
            ContactPolygon contactInFrame(const model::Device &device, const std::string &modelName,
                                          const ContactSurface &contact, const std::string &who,
                                          model::Transform &placement)
            {
                const std::string name = modelName + "/" + contact.name;
                const std::string what = who + "('" + name + "'): ";
                if (contact.vertices.size() < 3)
                    throw std::invalid_argument(what + std::to_string(contact.vertices.size()) +
                                                " vertices, at least 3 are needed");
                const Eigen::Vector3d X = contact.normal();  // zero for a degenerate polygon
                const Eigen::Vector3d centre = contact.centroid();
                if (!X.allFinite() || !centre.allFinite() || !(X.norm() > 0.5))
                    throw std::invalid_argument(what + "degenerate polygon (no normal)");
                Eigen::Vector3d Y = contact.vertices.front() - centre;
                Y -= Y.dot(X) * X;
                if (!(Y.norm() > 1e-12))
                    throw std::invalid_argument(what + "the first vertex is at the centroid");
                Y.normalize();
                placement.R.col(0) = X;
                placement.R.col(1) = Y;
                placement.R.col(2) = X.cross(Y);
                placement.p = centre;

                ContactPolygon polygon;
                polygon.name = name;
                polygon.clearance = contact.clearance;
                const std::string link = modelName + "/" + contact.link;
                polygon.frame = device.findFrame(name);
                if (polygon.frame >= 0)
                {
                    // The frame of this contact, added while building. Anything else of that name
                    // (a link "model/contact", another frame) is a name clash.
                    const model::Frame &frame = device.frames()[polygon.frame];
                    if (frame.link != device.findLink(link) || !frame.placement.isApprox(placement, 1e-9))
                        throw std::invalid_argument(what + "the device already has a frame '" + name +
                                                    "' that is not this contact's (on link '" +
                                                    device.links()[frame.link].name + "')");
                    placement = frame.placement;
                }
                else if (device.findLink(link) < 0)
                    throw std::invalid_argument(what + "unknown link '" + link + "'");
                polygon.vertices.reserve(contact.vertices.size());
                for (const auto &v : contact.vertices)
                {
                    const Eigen::Vector3d local = placement.R.transpose() * (v - placement.p);
                    if (std::abs(local.x()) > 1e-5)  // looser than checkContactPolygon's 1e-6 m
                        throw std::invalid_argument(what + "the polygon is not planar: a vertex is off its plane by " +
                                                    std::to_string(local.x()) + " m");
                    polygon.vertices.emplace_back(local.y(), local.z());
                }
                return polygon;
            }
        }  // namespace

        ContactPolygon addContactPolygon(model::DeviceBuilder &builder, const std::string &modelName,
                                         const ContactSurface &contact)
        {
            model::Transform placement;
            ContactPolygon polygon =
                contactInFrame(builder.device(), modelName, contact, "addContactPolygon", placement);
            if (polygon.frame < 0)  // only once the polygon is known to be good
                polygon.frame = builder.addFrame(polygon.name, modelName + "/" + contact.link, placement);
            return polygon;
        }

        ContactPolygon contactPolygon(const model::Device &device, const std::string &modelName,
                                      const ContactSurface &contact)
        {
            model::Transform placement;
            ContactPolygon polygon = contactInFrame(device, modelName, contact, "contactPolygon", placement);
            if (polygon.frame < 0)
                throw std::invalid_argument("contactPolygon('" + polygon.name + "'): the device has no frame '" +
                                            polygon.name +
                                            "' (add the contact frames while building the device: "
                                            "addContactPolygon or addDocumentationFrames)");
            return polygon;
        }

        std::vector<stability::ContactPoint> contactPoints(const model::Device &device, const std::string &modelName,
                                                           const ContactSurface &contact)
        {
            const std::string linkName = modelName + "/" + contact.link;
            const int link = device.findLink(linkName);
            if (link < 0)
                throw std::invalid_argument("contactPoints('" + modelName + "/" + contact.name +
                                            "'): the device has no link '" + linkName + "'");
            const Eigen::Vector3d push = -contact.normal();
            std::vector<stability::ContactPoint> points;
            for (const Eigen::Vector3d &v : contact.vertices)
                points.push_back({link, v, push});
            return points;
        }

        PlacementFunction::PlacementFunction(const std::string &name, model::DeviceConstPtr device,
                                             std::vector<ContactPolygon> objectPolygons,
                                             std::vector<ContactPolygon> supportPolygons, Output output)
          : constraints::DeviceFunction(name, checkedDevice(std::move(device), name),
                                        constraints::vectorSpace(output == Output::Placement ? 5 : 3))
          , objects_(std::move(objectPolygons))
          , supports_(std::move(supportPolygons))
          , output_(output)
        {
            const std::string who = "PlacementFunction '" + name + "'";
            checkPolygons(objects_, *device_, who, "object", false);
            checkPolygons(supports_, *device_, who, "support", true);
            for (const auto &m : objects_)
                for (const auto &sp : supports_)
                    pairChains_.push_back(framePairChain(sp.frame, m.frame));
        }

        void PlacementFunction::compute(const Eigen::Ref<const Eigen::VectorXd> &q,
                                        constraints::FunctionWorkspace &ws, Eigen::Ref<Eigen::VectorXd> value,
                                        Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const model::DeviceData &data = ws.kinematics(*device_, q);
            const PairState pair = closestPair(objects_, supports_, data);
            const int frameM = objects_[pair.object].frame, frameS = supports_[pair.support].frame;
            const model::Transform &M = data.framePoses[frameM];
            const model::Transform &S = data.framePoses[frameS];
            const Eigen::Vector3d omega = relativeLog(S, M);
            const Eigen::Vector2d &c = pair.clamp.closest;
            if (output_ == Output::Placement)
                value << pair.p.x(), pair.Q.x() - c.x(), pair.Q.y() - c.y(), omega.y(), omega.z();
            else
                value << c.x(), c.y(), omega.x();
            if (!jacobian)
                return;

            // Relative velocities of M in S, expressed in S (as RelativeTransformation(S, M)).
            const int nv = device_->nv();
            Eigen::MatrixXd &JM = ws.matrix(kSlotJacobianM, 6, nv);
            Eigen::MatrixXd &JS = ws.matrix(kSlotJacobianS, 6, nv);
            Eigen::MatrixXd &Jlin = ws.matrix(kSlotLinear, 3, nv);
            Eigen::MatrixXd &Jang = ws.matrix(kSlotAngular, 3, nv);
            Eigen::MatrixXd &tmp = ws.matrix(kSlotScratch, 3, nv);
            Eigen::MatrixXd &Jlog = ws.matrix(kSlotLog, 3, nv);
            device_->frameJacobian(data, frameM, JM);
            device_->frameJacobian(data, frameS, JS);
            const Eigen::Matrix3d RSt = S.R.transpose();
            // d/dt R_Sᵀ (o_M − o_S) = R_Sᵀ (v_M − v_S + (o_M − o_S) × ω_S)
            const Eigen::Matrix3d D = model::skew(M.p - S.p);
            tmp = JM.topRows<3>() - JS.topRows<3>();
            tmp.noalias() += D * JS.bottomRows<3>();
            Jlin.noalias() = RSt * tmp;
            tmp = JM.bottomRows<3>() - JS.bottomRows<3>();
            Jang.noalias() = RSt * tmp;
            // Right-multiplying by the constant Rz(π) leaves the spatial velocity unchanged.
            const Eigen::Matrix3d Jinv = model::so3LeftJacobianInverse(omega);
            Jlog.noalias() = Jinv * Jang;

            Eigen::Ref<Eigen::MatrixXd> J = *jacobian;
            const auto dQ = Jlin.bottomRows<2>();
            const Eigen::Vector2d &u = pair.clamp.edgeDirection;
            if (output_ == Output::Placement)
            {
                J.row(0) = Jlin.row(0);
                switch (pair.clamp.region)
                {
                    case Region::Inside:
                        J.middleRows<2>(1).setZero();
                        break;
                    case Region::Edge:
                    {
                        // d(Q − c) = n nᵀ dQ, n ⟂ u in the plane.
                        const Eigen::Vector2d n(-u.y(), u.x());
                        const Eigen::Matrix2d P = n * n.transpose();
                        J.middleRows<2>(1).noalias() = P * dQ;
                        break;
                    }
                    case Region::Vertex:
                        J.middleRows<2>(1) = dQ;
                        break;
                }
                J.middleRows<2>(3) = Jlog.bottomRows<2>();
            }
            else
            {
                switch (pair.clamp.region)
                {
                    case Region::Inside:
                        J.topRows<2>() = dQ;
                        break;
                    case Region::Edge:
                    {
                        const Eigen::Matrix2d P = u * u.transpose();
                        J.topRows<2>().noalias() = P * dQ;
                        break;
                    }
                    case Region::Vertex:
                        J.topRows<2>().setZero();
                        break;
                }
                J.row(2) = Jlog.row(0);
            }
        }

        ClosestContact PlacementFunction::closestContact(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                         constraints::FunctionWorkspace &ws) const
        {
            const model::DeviceData &data = ws.kinematics(*device_, q);
            const PairState pair = closestPair(objects_, supports_, data);
            ClosestContact contact;
            contact.object = pair.object;
            contact.support = pair.support;
            contact.distance = pair.distance;
            contact.inside = pair.clamp.region == Region::Inside;
            contact.v = pair.p;
            contact.omega = relativeLog(data.framePoses[supports_[pair.support].frame],
                                        data.framePoses[objects_[pair.object].frame]);
            contact.closest = pair.clamp.closest;
            return contact;
        }

        namespace
        {
            /* ‖J_ang‖_F of a relative transformation: a unit column per rotation, I₃ per free joint. */
            double angularJacobianNorm(const constraints::DeviceFunction::FramePairChain &chain)
            {
                return std::sqrt(static_cast<double>(chain.nR + 3 * chain.nS));
            }

            /* The constant of one pair's rows [J_lin; J_l⁻¹(ω) J_ang] (the placement rows of a piece are
               fixed projections of them): with K_T the transformation's constant, θ_m ≥ ‖ω‖ on the
               segment and N = ‖J_ang‖_F (the same everywhere),
               ‖Δ(J_l⁻¹ J_ang)‖ ≤ g(θ_m) K_T s‖v‖ + K_D(θ_m) ‖Δω‖ N, ‖Δω‖ ≤ g(θ_m) N s‖v‖. */
            double composedBound(double KT, double N, double thetaMax)
            {
                if (!(thetaMax < M_PI))
                    return std::numeric_limits<double>::infinity();
                const double g = model::so3LeftJacobianInverseNormBound(thetaMax);
                return g * KT + model::so3LeftJacobianInverseLipschitz(thetaMax) * g * N * N;
            }
        }  // namespace

        double PlacementFunction::analyticLipschitzConstant() const
        {
            // The box-wide constant of a piece: Appendix A of each pair, composed with the log for
            // every θ < π (g(π) = π/2). At θ = π the log, hence the value, jumps: no constant holds
            // across; the segment constant refuses segments that may reach it.
            double K = 0.0;
            for (const auto &c : pairChains_)
                K = std::max(K, composedBound(c.boxBound, angularJacobianNorm(c), M_PI - 1e-12));
            return K;
        }

        double PlacementFunction::analyticSegmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                                   const Eigen::Ref<const Eigen::VectorXd> &v,
                                                                   constraints::FunctionWorkspace &ws) const
        {
            const model::DeviceData &data = ws.kinematics(*device_, q);
            const PairState pair = closestPair(objects_, supports_, data);
            const auto &chain = pairChains_[static_cast<std::size_t>(pair.object) * supports_.size() +
                                            static_cast<std::size_t>(pair.support)];
            const double KT = frameSegmentBound(chain, q, v, ws);
            // The speed of the pair's own joints (the Jacobian of the piece depends on no other).
            double speed2 = 0.0;
            for (const auto &cj : chain.joints)
            {
                const auto &joint = device_->joints()[static_cast<std::size_t>(cj.joint)];
                speed2 += v.segment(joint.iv, joint.nv).squaredNorm();
            }
            const double N = angularJacobianNorm(chain);
            const double theta = relativeLog(data.framePoses[supports_[pair.support].frame],
                                             data.framePoses[objects_[pair.object].frame])
                                     .norm();
            return composedBound(KT, N, theta + N * std::sqrt(speed2));
        }

        int PlacementFunction::piece(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const
        {
            const PairState pair = closestPair(objects_, supports_, ws.kinematics(*device_, q));
            const int pairIndex = pair.object * static_cast<int>(supports_.size()) + pair.support;
            // Region and feature: Inside, edge i, vertex i.
            int region = 0;
            if (pair.clamp.region == Region::Edge)
                region = 1 + 2 * pair.clamp.feature;
            else if (pair.clamp.region == Region::Vertex)
                region = 2 + 2 * pair.clamp.feature;
            return pairIndex * 4096 + region;
        }

        int PlacementFunction::leafPiece(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const
        {
            const PairState pair = closestPair(objects_, supports_, ws.kinematics(*device_, q));
            return pair.object * static_cast<int>(supports_.size()) + pair.support;
        }

        bool PlacementFunction::sharesLeafPiecesWith(const constraints::DifferentiableFunction &other) const
        {
            const auto *p = dynamic_cast<const PlacementFunction *>(&other);
            if (!p || p->device_ != device_ || p->objects_.size() != objects_.size() || p->supports_.size() != supports_.size())
                return false;
            auto same = [](const ContactPolygon &a, const ContactPolygon &b) { return a.name == b.name && a.frame == b.frame; };
            for (std::size_t i = 0; i < objects_.size(); ++i)
                if (!same(objects_[i], p->objects_[i]))
                    return false;
            for (std::size_t i = 0; i < supports_.size(); ++i)
                if (!same(supports_[i], p->supports_[i]))
                    return false;
            return true;
        }

        std::shared_ptr<const constraints::DifferentiableFunction> PlacementFunction::restrictedToLeafPiece(int piece) const
        {
            const int ns = static_cast<int>(supports_.size());
            if (piece < 0 || ns == 0 || piece >= static_cast<int>(objects_.size()) * ns)
                return nullptr;
            const ContactPolygon &object = objects_[static_cast<std::size_t>(piece / ns)];
            const ContactPolygon &support = supports_[static_cast<std::size_t>(piece % ns)];
            return std::make_shared<PlacementFunction>(name() + " | on " + support.name, device_,
                                                       std::vector<ContactPolygon>{object},
                                                       std::vector<ContactPolygon>{support}, output_);
        }

        PlacementConstraints makePlacementConstraints(const model::DeviceConstPtr &device, const std::string &name,
                                                      const std::vector<ContactPolygon> &objectPolygons,
                                                      const std::vector<ContactPolygon> &supportPolygons,
                                                      double margin)
        {
            if (!device)
                throw std::invalid_argument("makePlacementConstraints('" + name + "'): null device");
            if (!std::isfinite(margin))
                throw std::invalid_argument("makePlacementConstraints('" + name + "'): margin " +
                                            std::to_string(margin) + " is not finite");
            using Output = PlacementFunction::Output;
            auto place = std::make_shared<PlacementFunction>(name + " | placement", device, objectPolygons,
                                                             supportPolygons, Output::Placement);
            auto preplace = std::make_shared<PlacementFunction>(name + " | preplacement", device, objectPolygons,
                                                                supportPolygons, Output::Placement);
            auto param = std::make_shared<PlacementFunction>(name + " | placement param", device, objectPolygons,
                                                             supportPolygons, Output::Parametrization);
            double objectClearance = 0.0, supportClearance = 0.0;
            for (const auto &m : objectPolygons)
                objectClearance = std::max(objectClearance, m.clearance);
            for (const auto &s : supportPolygons)
                supportClearance = std::max(supportClearance, s.clearance);
            const double delta = objectClearance + supportClearance;

            PlacementConstraints pc;
            pc.function = place;
            pc.placement = std::make_shared<constraints::Constraint>(place);
            Eigen::VectorXd rhs = Eigen::VectorXd::Zero(5);
            rhs[0] = margin;
            pc.placement->setDefaultRightHandSide(rhs);
            pc.preplacement = std::make_shared<constraints::Constraint>(preplace);
            rhs[0] = margin + delta;
            pc.preplacement->setDefaultRightHandSide(rhs);
            pc.parametrization = std::make_shared<constraints::Constraint>(param);
            return pc;
        }
        void PlacementFunction::velocityDependency(std::vector<bool> &mask) const
        {
            mask.assign(static_cast<std::size_t>(inputDerivativeSize()), false);
            for (const auto *list : {&objects_, &supports_})
                for (const auto &p : *list)
                    markFrameDependency(p.frame, mask);
        }

    }  // namespace affordance
}  // namespace ompl_manip
