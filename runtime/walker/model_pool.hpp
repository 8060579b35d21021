// Built models for concurrent evaluations of one map (the swarm's particles, the columns of a
// finite-difference Jacobian, a parameter sweep's points).
//
// Building a CoupledGaitModel reads the parameter files and settles the CPG's limit cycle (30 s of
// RK4 at 1 ms); a map evaluation that built its own model paid that before every stride. The
// model is immutable after construction except for its dynamics' per-evaluation workspace, which
// is why one model must not serve two threads at once. The pool keeps the built models: an
// evaluation leases one (building it only when every built model is in use, so there are at most
// as many as evaluations ever ran at once) and gives it back when the lease ends. Every model is
// built from the same options, and an evaluation's numbers depend only on its inputs (the
// workspace is overwritten, never read before it is written), so which model an evaluation gets
// does not change a bit of its result.
#pragma once
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace gait {

template <class Model>
class ModelPool {
 public:
  explicit ModelPool(std::function<std::unique_ptr<Model>()> build) : build_(std::move(build)) {}
  ModelPool(const ModelPool&) = delete;
  ModelPool& operator=(const ModelPool&) = delete;

  // One model for the holder alone until the lease is destroyed.
  class Lease {
   public:
    Lease(const ModelPool& pool, std::unique_ptr<Model> model) : pool_(&pool), model_(std::move(model)) {}
    Lease(Lease&& other) noexcept = default;
    Lease& operator=(Lease&&) = delete;
    Lease(const Lease&) = delete;
    ~Lease() {
      if (model_) pool_->give_back(std::move(model_));
    }
    const Model& operator*() const { return *model_; }
    const Model* operator->() const { return model_.get(); }

   private:
    const ModelPool* pool_;
    std::unique_ptr<Model> model_;
  };

  Lease lease() const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!idle_.empty()) {
        std::unique_ptr<Model> m = std::move(idle_.back());
        idle_.pop_back();
        return Lease(*this, std::move(m));
      }
    }
    return Lease(*this, build_());  // built outside the lock: other threads keep leasing
  }
  // Models built so far that are not leased.
  std::size_t idle() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return idle_.size();
  }

 private:
  void give_back(std::unique_ptr<Model> m) const {
    std::lock_guard<std::mutex> lock(mutex_);
    idle_.push_back(std::move(m));
  }
  std::function<std::unique_ptr<Model>()> build_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<Model>> idle_;
};

}  // namespace gait
