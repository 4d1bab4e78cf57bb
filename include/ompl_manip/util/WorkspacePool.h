/* ompl_manip — a pool of per-call workspaces for objects whose interface is const.
 *
 * OMPL calls isValid(), project() and similar const methods, possibly from
 * several threads. docs/ARCHITECTURE.md forbids mutable caches inside const objects; a
 * pool hands each concurrent caller its own workspace instead (created on
 * first need, reused afterwards), so the hot path allocates nothing once
 * warm and two threads never share one.
 */
#ifndef OMPL_MANIP_UTIL_WORKSPACE_POOL_
#define OMPL_MANIP_UTIL_WORKSPACE_POOL_

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace ompl_manip
{
    namespace util
    {
        template <typename T>
        class WorkspacePool
        {
        public:
            using Factory = std::function<std::unique_ptr<T>()>;

            explicit WorkspacePool(Factory factory) : factory_(std::move(factory))
            {
            }

            /** \brief A workspace, returned to the pool when the handle goes out of scope. */
            class Handle
            {
            public:
                Handle(WorkspacePool &pool, std::unique_ptr<T> item) : pool_(&pool), item_(std::move(item))
                {
                }
                Handle(Handle &&other) noexcept = default;
                Handle(const Handle &) = delete;
                Handle &operator=(const Handle &) = delete;
                ~Handle()
                {
                    if (item_)
                        pool_->release(std::move(item_));
                }
                T &operator*() const
                {
                    return *item_;
                }
                T *operator->() const
                {
                    return item_.get();
                }

            private:
                WorkspacePool *pool_;
                std::unique_ptr<T> item_;
            };

            Handle acquire() const
            {
                std::unique_ptr<T> item;
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    if (!free_.empty())
                    {
                        item = std::move(free_.back());
                        free_.pop_back();
                    }
                }
                if (!item)
                    item = factory_();
                return Handle(const_cast<WorkspacePool &>(*this), std::move(item));
            }

        private:
            void release(std::unique_ptr<T> item)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                free_.push_back(std::move(item));
            }

            Factory factory_;
            mutable std::mutex mutex_;
            mutable std::vector<std::unique_ptr<T>> free_;
        };
    }  // namespace util
}  // namespace ompl_manip

#endif
