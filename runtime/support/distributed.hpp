// The processes of one run: a single process with threads, or several MPI ranks (mpirun -np N,
// srun) that share the work of sweeps, swarms and finite-difference Jacobians.
//
// The apps are SPMD programs: every rank runs the same main, with the same options and parameter
// files, so every rank builds the same models and reaches the same parallel sections in the same
// order. Inside a section (distributed_for), rank 0 hands out the items one at a time in increasing
// order and receives the results; rank 0 alone records them (journals, results files) and writes
// outputs: on the other ranks AtomicFile and the figures write nothing, and their stdout and stderr
// go to /dev/null (rank 0 speaks for the run). After a section rank 0 broadcasts what every rank
// needs to go on identically (broadcast_from_root), so the results are byte-identical to a
// threaded run for any number of ranks: each item's value depends on the item alone.
//
// MPI is optional at build time (GAIT_WITH_MPI, when CMake finds MPI) and at run time: it is
// initialised only when an MPI launcher started the process (Open MPI's OMPI_COMM_WORLD_SIZE, or
// PMIx/PMI variables under srun); otherwise every function here is the single-process version.
// A rank that dies makes the launcher end the job; what rank 0 had recorded is on disk, and
// rerunning the command (with or without MPI) computes only what is missing.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gait {

// Initialises MPI for the lifetime of the object when the process was started by an MPI launcher
// (and the build has MPI); a no-op otherwise. One per process, in main (run_app makes it). The
// ranks other than 0 get stdout and stderr redirected to /dev/null.
class DistributedProcesses {
 public:
  DistributedProcesses();
  ~DistributedProcesses();  // MPI_Finalize
  DistributedProcesses(const DistributedProcesses&) = delete;
  DistributedProcesses& operator=(const DistributedProcesses&) = delete;

 private:
  bool initialised_ = false;
};

int process_rank();        // this process's MPI rank; 0 without MPI
int process_count();       // the number of ranks; 1 without MPI
bool is_output_process();  // rank 0: the one that records results and writes files
// "3 MPI ranks" or "2 threads": what served a run, for the apps' logs.
std::string workers_description(unsigned threads);

// Evaluates compute(items[k]) for every k, distributing the items over the ranks (several ranks:
// rank 0 hands them out one at a time in increasing order, each rank evaluates one at a time, rank 0
// in a thread of its own beside the hand-out) or over `threads` threads (one process; 0 = all
// cores). `items` matters on rank 0 only. compute returns the item's result as bytes, or nullopt
// to abandon it (nothing is delivered); it must be thread safe and deterministic in the item.
// deliver(item, result) is called on rank 0 only, one call at a time, in the order results arrive.
//
// Stopping: `stop` is polled on rank 0 before an item is handed out; once true, nothing more is
// handed out, the items in flight finish (and are delivered) and the call returns false on every
// rank. Exceptions: an exception thrown by compute stops the hand-out; the one of the lowest item
// position is rethrown on every rank after the items in flight finished (on other ranks than the
// one it happened on as ParameterError, DataError or std::runtime_error with the same message).
// Returns true on every rank when every item was evaluated. Collective: every rank calls it.
//
// Long items can send records to rank 0 while they run (a search's journal lines, so that a rank
// that dies loses only its evaluation in flight): compute calls report_to_root(bytes), and
// on_report(bytes) runs on rank 0, one call at a time with deliver, before that item's result.
bool distributed_for(const std::vector<long>& items, unsigned threads,
                     const std::function<std::optional<std::string>(long item)>& compute,
                     const std::function<void(long item, std::string&& result)>& deliver,
                     const std::function<bool()>& stop = {},
                     const std::function<void(std::string&& record)>& on_report = {});

// From inside a compute of distributed_for: passes `bytes` to the section's on_report on rank 0.
// Throws std::logic_error outside a section or when the section has no on_report.
void report_to_root(const std::string& bytes);

// Sends rank 0's `bytes` to every rank (a no-op with one process). Collective.
void broadcast_from_root(std::string& bytes);
// Rank 0's `value` on every rank: decisions that end a loop (an interrupt seen by rank 0) must be
// the same everywhere, or the ranks would wait in different places. Collective.
bool agreed_by_root(bool value);

// Byte packing for results and broadcasts: values are appended and read back in the same order
// (same machine architecture on every rank, as MPI runs of one binary are).
class BytePacker {
 public:
  void put(double v) { append(&v, sizeof v); }
  void put(std::int64_t v) { append(&v, sizeof v); }
  void put(const double* v, std::size_t n);  // n, then the values
  void put(const std::vector<double>& v) { put(v.data(), v.size()); }
  void put(const std::string& s);            // length, then the characters
  std::string& bytes() { return bytes_; }

 private:
  void append(const void* p, std::size_t n);
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  double get_double();
  std::int64_t get_int();
  std::vector<double> get_doubles();
  std::string get_string();
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void read(void* p, std::size_t n);  // throws std::runtime_error past the end
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace gait
