#include "harness/sweep/mpi_world.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <vector>

namespace railvv::harness::sweep {

namespace {

constexpr int kResultTag = 1;  // rank > 0 -> 0: the previous point's result ("" on the first request)
constexpr int kIndexTag = 2;   // 0 -> rank: the next point's index, -1 to stop
constexpr int kStop = -1;

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed (error " + std::to_string(code) + ")");
}

}  // namespace

std::unique_ptr<MpiWorld> MpiWorld::join_if_launched() {
  if (!launched_by_mpi()) return nullptr;
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI: this MPI library does not allow threads beside the MPI thread (MPI_THREAD_FUNNELED)");
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiWorld>(new MpiWorld(rank, size));
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

int MpiWorld::broadcast(int value) const {
  check(MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return value;
}

void MpiWorld::serve(const std::function<std::optional<int>()>& next, const std::function<void(const std::string&)>& on_result,
                     const std::function<bool()>& local_done) const {
  int stopped = 0;
  std::vector<char> buffer;
  while (stopped < size_ - 1 || !local_done()) {
    int waiting = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &waiting, &status), "MPI_Iprobe");
    if (!waiting) {
      // Polling, not a blocking receive: this thread also waits for rank 0's own workers.
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    buffer.resize(static_cast<std::size_t>(length));
    check(MPI_Recv(buffer.data(), length, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv");
    if (length > 0) on_result(std::string(buffer.begin(), buffer.end()));
    int index = next().value_or(kStop);
    stopped += index == kStop;
    check(MPI_Send(&index, 1, MPI_INT, status.MPI_SOURCE, kIndexTag, MPI_COMM_WORLD), "MPI_Send");
  }
}

void MpiWorld::work(const std::function<std::string(int)>& compute) const {
  std::string result;  // empty: the first request
  for (;;) {
    check(MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD), "MPI_Send");
    int index = kStop;
    check(MPI_Recv(&index, 1, MPI_INT, 0, kIndexTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
    if (index == kStop) return;
    result = compute(index);
  }
}

}  // namespace railvv::harness::sweep
