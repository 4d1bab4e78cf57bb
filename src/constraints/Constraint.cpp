#include "ompl_manip/constraints/Constraint.h"

#include "ompl_manip/model/LieGroup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace constraints
    {
        Constraint::Constraint(DifferentiableFunctionConstPtr function, std::vector<bool> mask,
                               ComparisonType comparison)
          : function_(std::move(function)), mask_(std::move(mask))
        {
            init();
            comparisons_.assign(rows_.size(), comparison);
        }

        Constraint::Constraint(DifferentiableFunctionConstPtr function, std::vector<bool> mask,
                               std::vector<ComparisonType> comparisons)
          : function_(std::move(function)), mask_(std::move(mask)), comparisons_(std::move(comparisons))
        {
            init();
            if (comparisons_.size() != rows_.size())
                throw std::invalid_argument("Constraint '" + name() + "': " + std::to_string(comparisons_.size()) +
                                            " comparisons for " + std::to_string(rows_.size()) + " rows");
        }

        void Constraint::init()
        {
            if (!function_)
                throw std::invalid_argument("Constraint: null function");
            const int m = function_->outputDerivativeSize();
            if (mask_.empty())
                mask_.assign(m, true);
            if (static_cast<int>(mask_.size()) != m)
                throw std::invalid_argument("Constraint '" + name() + "': mask has " + std::to_string(mask_.size()) +
                                            " entries, the function has " + std::to_string(m) + " rows");
            for (int i = 0; i < m; ++i)
                if (mask_[i])
                    rows_.push_back(i);
            if (rows_.empty())
                throw std::invalid_argument("Constraint '" + name() + "': the mask keeps no row");
            defaultRhs_ = function_->outputSpace().neutral();
        }

        bool Constraint::hasInequality() const
        {
            for (auto c : comparisons_)
                if (c != ComparisonType::Equal)
                    return true;
            return false;
        }

        void Constraint::setDefaultRightHandSide(const Eigen::VectorXd &rhs)
        {
            if (rhs.size() != function_->outputSize() || !rhs.allFinite())
                throw std::invalid_argument("Constraint '" + name() + "': right-hand side of size " +
                                            std::to_string(rhs.size()) + ", expected " +
                                            std::to_string(function_->outputSize()) + " finite values");
            defaultRhs_ = rhs;
        }

        void Constraint::error(const Eigen::Ref<const Eigen::VectorXd> &q, const Eigen::Ref<const Eigen::VectorXd> &rhs,
                               FunctionWorkspace &ws, Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> *J) const
        {
            const auto &out = function_->outputSpace();
            const int m = function_->outputDerivativeSize(), nv = function_->inputDerivativeSize();
            Eigen::MatrixXd &value = ws.matrix(16, function_->outputSize(), 1);
            Eigen::MatrixXd &diff = ws.matrix(17, m, 1);
            Eigen::Ref<Eigen::VectorXd> v(value.col(0));
            if (J)
            {
                Eigen::MatrixXd &Jf = ws.matrix(18, m, nv);
                Eigen::Ref<Eigen::MatrixXd> Jref(Jf);
                function_->compute(q, ws, v, &Jref);
                out.difference(rhs, v, diff.col(0));
                if (out.isVectorSpace())
                    for (int r = 0; r < size(); ++r)
                        J->row(r) = Jf.row(rows_[r]);
                else
                {
                    Eigen::MatrixXd &D = ws.matrix(19, m, m);
                    out.dDifferenceDq1(rhs, v, D);
                    for (int r = 0; r < size(); ++r)
                        J->row(r).noalias() = D.row(rows_[r]) * Jf;
                }
            }
            else
            {
                function_->compute(q, ws, v, nullptr);
                out.difference(rhs, v, diff.col(0));
            }
            for (int r = 0; r < size(); ++r)
            {
                double x = diff(rows_[r], 0);
                const bool inactive = (comparisons_[r] == ComparisonType::LessOrEqual && x <= 0.0) ||
                                      (comparisons_[r] == ComparisonType::GreaterOrEqual && x >= 0.0);
                if (inactive)
                {
                    x = 0.0;
                    if (J)
                        J->row(r).setZero();
                }
                e[r] = x;
            }
        }

        double Constraint::errorLipschitzOnSegment(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                   const Eigen::Ref<const Eigen::VectorXd> &v, double speed,
                                                   const Eigen::Ref<const Eigen::VectorXd> &rhs,
                                                   FunctionWorkspace &ws) const
        {
            const double K = function_->segmentLipschitzConstant(q, v, ws);
            if (!(K >= 0.0) || std::isinf(K) || function_->hasFlatError())
                return K;
            const auto &out = function_->outputSpace();
            const int m = function_->outputDerivativeSize(), nv = function_->inputDerivativeSize();
            Eigen::MatrixXd &value = ws.matrix(16, function_->outputSize(), 1);
            Eigen::MatrixXd &diff = ws.matrix(17, m, 1);
            Eigen::MatrixXd &Jf = ws.matrix(18, m, nv);
            Eigen::Ref<Eigen::VectorXd> val(value.col(0));
            // ‖J_c(q)‖_F from the function's own bound where it has one (exact for frame functions):
            // then the value alone is needed, not the Jacobian.
            const double rotationNorm = function_->rotationJacobianNormBound();
            const bool needJacobian = !std::isfinite(rotationNorm);
            Eigen::Ref<Eigen::MatrixXd> Jref(Jf);
            function_->compute(q, ws, val, needJacobian ? &Jref : nullptr);
            out.difference(rhs, val, diff.col(0));
            const double inf = std::numeric_limits<double>::infinity();
            double gMax = 1.0, extra = 0.0;
            for (const auto &c : out.components())
            {
                int rv = -1, rows = 0;  // the rotation's velocity rows within the component
                switch (c.type)
                {
                    case model::ComponentType::SO2:
                        rv = c.iv, rows = 1;
                        break;
                    case model::ComponentType::Planar:
                        rv = c.iv + 2, rows = 1;
                        break;
                    case model::ComponentType::SO3:
                        rv = c.iv, rows = 3;
                        break;
                    case model::ComponentType::SE3:
                        rv = c.iv + 3, rows = 3;
                        break;
                    default:
                        break;
                }
                if (rv < 0)
                    continue;
                // A rotation none of whose rows the mask keeps (a ball's free orientation in its
                // grasp) is not part of the error: neither its logarithm nor its cut locus matters.
                bool kept = false;
                for (int r : rows_)
                    kept = kept || (r >= rv && r < rv + rows);
                if (!kept)
                    continue;
                const double theta = diff.col(0).segment(rv, rows).norm();
                const double normJ = needJacobian ? Jf.middleRows(rv, rows).norm() : rotationNorm;
                // sup of ‖J_c‖ on the segment: its value at q grown by K, or the function's own bound.
                const double normMax = std::min(normJ + K * speed, rotationNorm);
                const double thetaMax = theta + normMax * speed;
                if (!(thetaMax < M_PI))
                    return inf;  // the segment may cross the cut locus, where the error jumps
                if (rows == 1)
                    continue;  // SO(2): the log's derivative is 1
                const double g = model::so3LeftJacobianInverseNormBound(thetaMax);
                const double kd = model::so3LeftJacobianInverseLipschitz(thetaMax);
                gMax = std::max(gMax, g);
                const double term = kd * g * normMax * normJ;
                extra += term * term;
            }
            return gMax * K + std::sqrt(extra);
        }

        std::size_t ConstraintSet::add(ConstraintConstPtr constraint, unsigned int level)
        {
            if (!constraint)
                throw std::invalid_argument("ConstraintSet::add: null constraint");
            const auto &f = *constraint->function();
            if (!entries_.empty() && (f.inputSize() != nq_ || f.inputDerivativeSize() != nv_))
                throw std::invalid_argument("ConstraintSet::add: constraint '" + constraint->name() + "' has input size " +
                                            std::to_string(f.inputSize()) + ", the set has " + std::to_string(nq_));
            nq_ = f.inputSize();
            nv_ = f.inputDerivativeSize();
            if (level >= levelRows_.size())
                levelRows_.resize(level + 1, 0);
            levelRows_[level] += constraint->size();
            totalRows_ += constraint->size();
            std::vector<bool> mask;
            f.velocityDependency(mask);
            Eigen::VectorXd dependency = Eigen::VectorXd::Ones(nv_);
            for (std::size_t k = 0; k < mask.size() && static_cast<int>(k) < nv_; ++k)
                dependency[static_cast<Eigen::Index>(k)] = mask[k] ? 1.0 : 0.0;
            entries_.push_back(Entry{constraint, level, constraint->defaultRightHandSide(), std::move(dependency)});
            return entries_.size() - 1;
        }

        void ConstraintSet::setRightHandSide(std::size_t i, const Eigen::VectorXd &rhs)
        {
            auto &entry = entries_.at(i);
            if (rhs.size() != entry.constraint->function()->outputSize() || !rhs.allFinite())
                throw std::invalid_argument("ConstraintSet::setRightHandSide: constraint '" + entry.constraint->name() +
                                            "' expects " + std::to_string(entry.constraint->function()->outputSize()) +
                                            " finite values, got " + std::to_string(rhs.size()));
            entry.rhs = rhs;
        }

        void ConstraintSet::rightHandSideFromConfiguration(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                           FunctionWorkspace &ws)
        {
            for (auto &entry : entries_)
                entry.constraint->function()->compute(q, ws, entry.rhs, nullptr);
        }

        void ConstraintSet::rightHandSideFromConfiguration(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            FunctionWorkspace ws;
            rightHandSideFromConfiguration(q, ws);
        }

        int ConstraintSet::leafSize() const
        {
            int n = 0;
            for (const auto &entry : entries_)
                n += static_cast<int>(entry.rhs.size());
            return n;
        }

        Eigen::VectorXd ConstraintSet::leaf() const
        {
            Eigen::VectorXd l(leafSize());
            int k = 0;
            for (const auto &entry : entries_)
            {
                l.segment(k, entry.rhs.size()) = entry.rhs;
                k += static_cast<int>(entry.rhs.size());
            }
            return l;
        }

        void ConstraintSet::setLeaf(const Eigen::Ref<const Eigen::VectorXd> &leaf)
        {
            if (leaf.size() != leafSize())
                throw std::invalid_argument("ConstraintSet::setLeaf: " + std::to_string(leaf.size()) +
                                            " values, expected " + std::to_string(leafSize()));
            int k = 0;
            for (auto &entry : entries_)
            {
                entry.rhs = leaf.segment(k, entry.rhs.size());
                k += static_cast<int>(entry.rhs.size());
            }
        }

        void ConstraintSet::error(unsigned int level, const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                  Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> *J) const
        {
            int row = 0;
            for (const auto &entry : entries_)
            {
                if (entry.level != level)
                    continue;
                const int m = entry.constraint->size();
                auto seg = e.segment(row, m);
                if (J)
                {
                    Eigen::Ref<Eigen::MatrixXd> rows = J->middleRows(row, m);
                    entry.constraint->error(q, entry.rhs, ws, seg, &rows);
                }
                else
                    entry.constraint->error(q, entry.rhs, ws, seg, nullptr);
                row += m;
            }
        }

        void ConstraintSet::error(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                  Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> *J) const
        {
            int row = 0;
            for (unsigned int l = 0; l < levels(); ++l)
            {
                const int m = levelRows_[l];
                auto seg = e.segment(row, m);
                if (J)
                {
                    Eigen::Ref<Eigen::MatrixXd> rows = J->middleRows(row, m);
                    error(l, q, ws, seg, &rows);
                }
                else
                    error(l, q, ws, seg, nullptr);
                row += m;
            }
        }

        bool ConstraintSet::isSatisfied(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                        double tolerance) const
        {
            Eigen::MatrixXd &buffer = ws.matrix(20, totalRows_, 1);
            int row = 0;
            for (unsigned int l = 0; l < levels(); ++l)
            {
                auto seg = buffer.col(0).segment(row, levelRows_[l]);
                error(l, q, ws, seg, nullptr);
                if (!(seg.norm() <= tolerance))  // a NaN error (a NaN configuration) is not satisfied
                    return false;
                row += levelRows_[l];
            }
            return true;
        }

        double ConstraintSet::lipschitzConstant() const
        {
            double s = 0.0;
            for (const auto &entry : entries_)
            {
                const double K = entry.constraint->function()->lipschitzConstant();
                if (K < 0.0)
                    return -1.0;
                s += K * K;
            }
            return std::sqrt(s);
        }

        bool ConstraintSet::lipschitzIsBound() const
        {
            for (const auto &entry : entries_)
                if (!entry.constraint->function()->lipschitzIsBound())
                    return false;
            return true;
        }

        bool ConstraintSet::lipschitzIsKnown() const
        {
            for (const auto &entry : entries_)
                if (!(entry.constraint->function()->lipschitzConstant() >= 0.0))
                    return false;
            return true;
        }

        double ConstraintSet::jacobianChangeBound(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                  const Eigen::Ref<const Eigen::VectorXd> &v,
                                                  FunctionWorkspace &workspace) const
        {
            double s = 0.0;
            for (const auto &entry : entries_)
            {
                const double speed = v.cwiseProduct(entry.dependency).norm();
                if (speed == 0.0)
                    continue;  // the segment does not move what this constraint sees
                const double K = entry.constraint->errorLipschitzOnSegment(q, v, speed, entry.rhs, workspace);
                if (std::isnan(K) || K < 0.0)
                    return -1.0;
                if (std::isinf(K))
                    return K;
                s += (K * speed) * (K * speed);
            }
            return std::sqrt(s);
        }

        bool ConstraintSet::hasPiecewiseFunction() const
        {
            for (const auto &entry : entries_)
                if (entry.constraint->function()->isPiecewise())
                    return true;
            return false;
        }

        std::vector<int> ConstraintSet::leafPieces(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                   FunctionWorkspace &workspace) const
        {
            std::vector<int> pieces;
            for (const auto &entry : entries_)
            {
                const auto &f = *entry.constraint->function();
                if (f.isPiecewise())
                    pieces.push_back(f.leafPiece(q, workspace));
            }
            return pieces;
        }

        bool ConstraintSet::samePieces(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                                       FunctionWorkspace &workspace) const
        {
            for (const auto &entry : entries_)
            {
                const auto &f = *entry.constraint->function();
                if (f.isPiecewise() && f.piece(a, workspace) != f.piece(b, workspace))
                    return false;
            }
            return true;
        }

        std::string ConstraintSet::describe() const
        {
            std::ostringstream out;
            for (unsigned int l = 0; l < levels(); ++l)
            {
                if (l)
                    out << " | ";
                bool first = true;
                for (const auto &entry : entries_)
                    if (entry.level == l)
                    {
                        out << (first ? "" : ", ") << entry.constraint->name();
                        first = false;
                    }
            }
            return out.str();
        }
        std::vector<bool> ConstraintSet::velocityDependency() const
        {
            std::vector<bool> mask(static_cast<std::size_t>(nv_), entries_.empty());
            std::vector<bool> one;
            for (const auto &e : entries_)
            {
                e.constraint->function()->velocityDependency(one);
                for (std::size_t i = 0; i < mask.size() && i < one.size(); ++i)
                    mask[i] = mask[i] || one[i];
            }
            return mask;
        }

    }  // namespace constraints
}  // namespace ompl_manip
