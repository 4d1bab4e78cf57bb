#include "ompl_manip/constraints/Constraint.h"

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
            entries_.push_back(Entry{constraint, level, constraint->defaultRightHandSide()});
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
