// MPI for distributed sweeps (Open MPI from Debian): joining the world when this process was
// started by a launcher, and the dynamic hand-out of points from rank 0.
//
//   std::unique_ptr<sweep::MpiWorld> world = sweep::MpiWorld::join_if_launched();
//   if (!world) { /* a plain run: no MPI at all */ }
//   else if (world->rank() == 0) world->serve(next_index, on_result, local_done);
//   else world->work(compute);
//
// join_if_launched() initialises MPI only under mpirun / srun (it looks for the variables their
// process managers set: OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK), so a plain `railvv sweep`
// never starts an MPI runtime. MPI is initialised at MPI_THREAD_FUNNELED: only the thread that
// joined calls MPI; rank 0's own worker threads hand their results to it through the sweep.
//
// The hand-out: every rank other than 0 asks for a point, computes it, sends its result (a
// string) with the next request, until rank 0 answers -1. Points differ in cost, so this keeps
// every rank busy to the end, unlike a static split.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace railvv::harness::sweep {

class MpiWorld {
 public:
  static std::unique_ptr<MpiWorld> join_if_launched();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  ~MpiWorld();  // MPI_Finalize

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0's `value` on every rank (e.g. whether to go on after rank 0 checked its folder).
  int broadcast(int value) const;

  // Rank 0: answers the other ranks' requests with next() (nullopt: no more points) and passes
  // their results to on_result, on this thread, until every other rank has been told to stop and
  // local_done() is true. next() is shared with rank 0's own worker threads, so it must be safe
  // to call from several threads.
  void serve(const std::function<std::optional<int>()>& next, const std::function<void(const std::string&)>& on_result,
             const std::function<bool()>& local_done) const;
  // Ranks > 0: compute(index) for every index rank 0 hands out; the string goes back to rank 0.
  void work(const std::function<std::string(int)>& compute) const;

 private:
  MpiWorld(int rank, int size) : rank_(rank), size_(size) {}
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace railvv::harness::sweep
