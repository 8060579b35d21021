#include "runtime/support/distributed.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#ifdef GAIT_WITH_MPI
#include <mpi.h>
#endif

#include "runtime/support/parameters.hpp"
#include "runtime/support/parallel_map.hpp"

namespace gait {

namespace {
int g_rank = 0, g_size = 1;

// The running section's on_report, for report_to_root (sections do not nest). `callback_mutex`
// keeps on_report and deliver one call at a time.
const std::function<void(std::string&&)>* g_on_report = nullptr;
std::mutex g_callback_mutex;

// Sets the section's on_report for its lifetime.
struct ReportSink {
  explicit ReportSink(const std::function<void(std::string&&)>& on_report) { g_on_report = on_report ? &on_report : nullptr; }
  ~ReportSink() { g_on_report = nullptr; }
};

bool launched_by_mpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(variable)) return true;
  return false;
}

bool single_process_for(const std::vector<long>& items, unsigned threads,
                        const std::function<std::optional<std::string>(long)>& compute,
                        const std::function<void(long, std::string&&)>& deliver,
                        const std::function<bool()>& stop) {
  return parallel_for(
      items.size(), threads,
      [&](std::size_t k) {
        std::optional<std::string> result = compute(items[k]);
        if (!result) return;
        std::lock_guard<std::mutex> lock(g_callback_mutex);
        deliver(items[k], std::move(*result));
      },
      stop);
}

// report_to_root where the section's callbacks run in this process.
void report_locally(const std::string& bytes) {
  std::lock_guard<std::mutex> lock(g_callback_mutex);
  (*g_on_report)(std::string(bytes));
}
}  // namespace

void BytePacker::append(const void* p, std::size_t n) {
  if (n > 0) bytes_.append(static_cast<const char*>(p), n);  // (an empty vector's data() may be null)
}

void BytePacker::put(const double* v, std::size_t n) {
  put(static_cast<std::int64_t>(n));
  append(v, n * sizeof(double));
}

void BytePacker::put(const std::string& s) {
  put(static_cast<std::int64_t>(s.size()));
  append(s.data(), s.size());
}

void ByteReader::read(void* p, std::size_t n) {
  if (n > bytes_.size() - pos_)
    throw std::runtime_error("distributed: a message is shorter than its contents (" + std::to_string(bytes_.size()) +
                             " bytes)");
  if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not get
  std::memcpy(p, bytes_.data() + pos_, n);
  pos_ += n;
}

double ByteReader::get_double() {
  double v;
  read(&v, sizeof v);
  return v;
}

std::int64_t ByteReader::get_int() {
  std::int64_t v;
  read(&v, sizeof v);
  return v;
}

std::vector<double> ByteReader::get_doubles() {
  const std::int64_t n = get_int();
  if (n < 0) throw std::runtime_error("distributed: negative vector length in a message");
  std::vector<double> v(static_cast<std::size_t>(n));
  read(v.data(), v.size() * sizeof(double));
  return v;
}

std::string ByteReader::get_string() {
  const std::int64_t n = get_int();
  if (n < 0) throw std::runtime_error("distributed: negative string length in a message");
  std::string s(static_cast<std::size_t>(n), '\0');
  read(s.data(), s.size());
  return s;
}

int process_rank() { return g_rank; }
int process_count() { return g_size; }
bool is_output_process() { return g_rank == 0; }

std::string workers_description(unsigned threads) {
  if (g_size > 1) return std::to_string(g_size) + " MPI ranks";
  return std::to_string(threads) + (threads == 1 ? " thread" : " threads");
}

bool agreed_by_root(bool value) {
  if (g_size == 1) return value;
  std::string flag(1, value ? '1' : '0');
  broadcast_from_root(flag);
  return flag == "1";
}

#ifndef GAIT_WITH_MPI

DistributedProcesses::DistributedProcesses() {
  if (launched_by_mpi())
    std::fprintf(stderr, "warning: started by an MPI launcher, but this build has no MPI: every rank runs the whole "
                         "job on its own (rebuild with libopenmpi-dev installed)\n");
}
DistributedProcesses::~DistributedProcesses() = default;

bool distributed_for(const std::vector<long>& items, unsigned threads,
                     const std::function<std::optional<std::string>(long)>& compute,
                     const std::function<void(long, std::string&&)>& deliver, const std::function<bool()>& stop,
                     const std::function<void(std::string&&)>& on_report) {
  ReportSink sink(on_report);
  return single_process_for(items, threads, compute, deliver, stop);
}

void report_to_root(const std::string& bytes) {
  if (!g_on_report) throw std::logic_error("report_to_root: not inside a section with an on_report");
  report_locally(bytes);
}

void broadcast_from_root(std::string&) {}

#else

namespace {
// An exception crossing ranks travels as its class and message.
enum ErrorClass : std::int64_t { runtime_error_class = 0, parameter_error_class = 1, data_error_class = 2 };

[[noreturn]] void throw_error(std::int64_t error_class, const std::string& message) {
  if (error_class == parameter_error_class) throw ParameterError(message);
  if (error_class == data_error_class) throw DataError(message);
  throw std::runtime_error(message);
}

// The currently handled exception as (class, message).
std::pair<std::int64_t, std::string> describe_current_exception() {
  try {
    throw;
  } catch (const ParameterError& e) {
    return {parameter_error_class, e.what()};
  } catch (const DataError& e) {
    return {data_error_class, e.what()};
  } catch (const std::exception& e) {
    return {runtime_error_class, e.what()};
  } catch (...) {
    return {runtime_error_class, "unknown exception"};
  }
}

constexpr int work_tag = 1, result_tag = 2;
// Message kinds, worker -> rank 0.
constexpr std::int64_t ready_kind = 0, result_kind = 1, abandoned_kind = 2, error_kind = 3, report_kind = 4;
// Waiting polls (Open MPI's blocking calls spin on a core, which the computing threads need).
constexpr auto poll_interval = std::chrono::microseconds(100);

void wait_polling(MPI_Request& request) {
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(poll_interval);
  }
}

// compute(item) as a message: (position, kind, payload or error class and message).
std::string evaluate_item(std::int64_t position, long item,
                          const std::function<std::optional<std::string>(long)>& compute,
                          std::exception_ptr* error = nullptr) {
  BytePacker m;
  m.put(position);
  try {
    std::optional<std::string> result = compute(item);
    if (!result) {
      m.put(abandoned_kind);
    } else {
      m.put(result_kind);
      m.bytes() += *result;
    }
  } catch (...) {
    if (error) *error = std::current_exception();
    const auto [error_class, message] = describe_current_exception();
    BytePacker e;
    e.put(position);
    e.put(error_kind);
    e.put(error_class);
    e.put(message);
    return std::move(e.bytes());
  }
  return std::move(m.bytes());
}

constexpr std::size_t header_bytes = 2 * sizeof(std::int64_t);

std::int64_t g_worker_position = -1;  // the item position a worker rank is computing (for its records)

void serve_items(const std::function<std::optional<std::string>(long)>& compute) {
  BytePacker ready;
  ready.put(std::int64_t{-1});
  ready.put(ready_kind);
  std::string message = std::move(ready.bytes());
  for (;;) {
    MPI_Request send;
    MPI_Isend(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, result_tag, MPI_COMM_WORLD, &send);
    wait_polling(send);
    std::int64_t work[2];
    MPI_Request receive;
    MPI_Irecv(work, 2, MPI_INT64_T, 0, work_tag, MPI_COMM_WORLD, &receive);
    wait_polling(receive);
    if (work[0] < 0) return;
    g_worker_position = work[0];
    message = evaluate_item(work[0], static_cast<long>(work[1]), compute);
    g_worker_position = -1;
  }
}

// Rank 0's side of a section: it hands out the items' positions to the workers one at a time as
// each reports back, computes items itself on a thread of its own, and delivers every result on
// its main thread.
struct Dispatch {
  Dispatch(const std::vector<long>& all, const std::function<std::optional<std::string>(long)>& compute_item,
           const std::function<void(long, std::string&&)>& deliver_result, const std::function<bool()>& stop_now)
      : items(all), compute(compute_item), deliver(deliver_result), stop(stop_now) {}
  const std::vector<long>& items;
  const std::function<std::optional<std::string>(long)>& compute;
  const std::function<void(long, std::string&&)>& deliver;
  const std::function<bool()>& stop;
  std::mutex mutex;  // guards the fields below
  std::size_t next = 0;
  bool halt = false, stopped = false;
  std::deque<std::string> local_results;  // from rank 0's computing thread
  std::exception_ptr local_error;          // the original exception of rank 0's own first failing item
  std::int64_t local_error_position = -1;
  std::int64_t error_position = -1, error_class = 0;
  std::string error_message;
  std::exception_ptr error;

  // The next position to hand out, or -1: nothing more (all handed out, stopped or failed).
  std::int64_t next_position() {
    std::lock_guard<std::mutex> lock(mutex);
    if (halt) return -1;
    if (stop && stop()) {
      stopped = halt = true;
      return -1;
    }
    if (next >= items.size()) return -1;
    return static_cast<std::int64_t>(next++);
  }
  void fail(std::int64_t position, std::int64_t cls, std::string message, std::exception_ptr original) {
    std::lock_guard<std::mutex> lock(mutex);
    halt = true;
    if (error_position >= 0 && error_position <= position) return;
    error_position = position, error_class = cls, error_message = std::move(message), error = original;
  }

  // Rank 0's computing thread: items until none is left, their messages into local_results.
  void compute_local_items(std::atomic<bool>& finished) {
    for (;;) {
      const std::int64_t pos = next_position();
      if (pos < 0) break;
      std::exception_ptr failure;
      std::string message = evaluate_item(pos, items[static_cast<std::size_t>(pos)], compute, &failure);
      std::lock_guard<std::mutex> lock(mutex);
      if (failure && !local_error) local_error = failure, local_error_position = pos;
      local_results.push_back(std::move(message));
    }
    finished.store(true);
  }

  // Handles one message; false for a record sent while an item runs (its rank awaits no work).
  bool handle(const std::string& message) {
    ByteReader r(message);
    const std::int64_t pos = r.get_int(), kind = r.get_int();
    if (kind == ready_kind || kind == abandoned_kind) return true;
    if (kind == report_kind) {
      try {
        report_locally(message.substr(header_bytes));
      } catch (...) {
        const auto [cls, text] = describe_current_exception();
        fail(pos, cls, text, std::current_exception());
      }
      return false;
    }
    if (kind == error_kind) {
      const std::int64_t cls = r.get_int();
      std::string text = r.get_string();
      std::exception_ptr original;  // rank 0's own failures keep their exception object
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (local_error_position == pos) original = local_error;
      }
      fail(pos, cls, text, original);
      return true;
    }
    try {
      std::lock_guard<std::mutex> lock(g_callback_mutex);  // beside report_to_root from rank 0's own items
      deliver(items[static_cast<std::size_t>(pos)], message.substr(header_bytes));
    } catch (...) {
      const auto [cls, text] = describe_current_exception();
      fail(pos, cls, text, std::current_exception());
    }
    return true;
  }

  enum class Received { nothing, record, result };
  // A worker's waiting message, if any, handled; after anything but a record the worker gets its
  // next position, or -1, which ends it (one fewer `active`).
  Received receive_from_worker(int& active) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, result_tag, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return Received::nothing;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::string message(static_cast<std::size_t>(count), '\0');
    MPI_Recv(message.data(), count, MPI_BYTE, status.MPI_SOURCE, result_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (!handle(message)) return Received::record;
    const std::int64_t pos = next_position();
    std::int64_t work[2] = {pos, pos >= 0 ? static_cast<std::int64_t>(items[static_cast<std::size_t>(pos)]) : 0};
    MPI_Send(work, 2, MPI_INT64_T, status.MPI_SOURCE, work_tag, MPI_COMM_WORLD);
    if (pos < 0) --active;
    return Received::result;
  }

  // Handles the messages rank 0's computing thread has queued; false when there were none.
  bool drain_local_results() {
    std::deque<std::string> mine;
    {
      std::lock_guard<std::mutex> lock(mutex);
      mine.swap(local_results);
    }
    for (const std::string& m : mine) handle(m);
    return !mine.empty();
  }

  // Tells every rank how the section ended; rethrows its first failure (by position), else
  // returns whether it completed.
  bool announce_end() {
    BytePacker end;
    end.put(static_cast<std::int64_t>(!stopped || next >= items.size()));
    end.put(error_position);
    end.put(error_class);
    end.put(error_message);
    broadcast_from_root(end.bytes());
    if (error_position >= 0) {
      if (error) std::rethrow_exception(error);
      throw_error(error_class, error_message);
    }
    return !stopped || next >= items.size();
  }
};

bool root_dispatch(const std::vector<long>& items, const std::function<std::optional<std::string>(long)>& compute,
                   const std::function<void(long, std::string&&)>& deliver, const std::function<bool()>& stop) {
  Dispatch d{items, compute, deliver, stop};
  std::atomic<bool> local_finished{false};
  std::thread local([&] { d.compute_local_items(local_finished); });
  int active = g_size - 1;
  bool local_joined = false;
  while (active > 0 || !local_joined) {
    const Dispatch::Received received = active > 0 ? d.receive_from_worker(active) : Dispatch::Received::nothing;
    if (received == Dispatch::Received::record) continue;  // the item is still running
    const bool finished = local_finished.load();  // read before draining: nothing is pushed after it
    const bool drained = d.drain_local_results();
    const bool busy = received == Dispatch::Received::result || drained;
    if (finished && !local_joined) {  // its last result was in the drain above
      local.join();
      local_joined = true;
    }
    if (!busy) std::this_thread::sleep_for(poll_interval);
  }
  return d.announce_end();
}
}  // namespace

DistributedProcesses::DistributedProcesses() {
  if (!launched_by_mpi()) return;
  int already = 0;
  MPI_Initialized(&already);
  if (already) return;
  int provided = 0;
  // Only main threads call MPI (rank 0's computing thread does not).
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  if (g_rank != 0) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) {
      // Keep going: the output of this rank merely repeats rank 0's.
    }
  }
}

DistributedProcesses::~DistributedProcesses() {
  if (!initialised_) return;
  std::fflush(stdout);
  MPI_Finalize();
  g_rank = 0, g_size = 1;
}

bool distributed_for(const std::vector<long>& items, unsigned threads,
                     const std::function<std::optional<std::string>(long)>& compute,
                     const std::function<void(long, std::string&&)>& deliver, const std::function<bool()>& stop,
                     const std::function<void(std::string&&)>& on_report) {
  ReportSink sink(on_report);
  if (g_size == 1) return single_process_for(items, threads, compute, deliver, stop);
  if (g_rank == 0) return root_dispatch(items, compute, deliver, stop);
  serve_items(compute);
  std::string end;
  broadcast_from_root(end);
  ByteReader r(end);
  const bool complete = r.get_int() != 0;
  const std::int64_t error_position = r.get_int(), error_class = r.get_int();
  const std::string message = r.get_string();
  if (error_position >= 0) throw_error(error_class, message);
  return complete;
}

void report_to_root(const std::string& bytes) {
  if (!g_on_report) throw std::logic_error("report_to_root: not inside a section with an on_report");
  if (g_rank == 0) {
    report_locally(bytes);
    return;
  }
  // On the worker's main thread, which runs the item: the same tag as its result, so the record
  // arrives before the result.
  BytePacker m;
  m.put(g_worker_position);
  m.put(report_kind);
  m.bytes() += bytes;
  MPI_Request send;
  MPI_Isend(m.bytes().data(), static_cast<int>(m.bytes().size()), MPI_BYTE, 0, result_tag, MPI_COMM_WORLD, &send);
  wait_polling(send);
}

void broadcast_from_root(std::string& bytes) {
  if (g_size == 1) return;
  std::int64_t size = static_cast<std::int64_t>(bytes.size());
  MPI_Request request;
  MPI_Ibcast(&size, 1, MPI_INT64_T, 0, MPI_COMM_WORLD, &request);
  wait_polling(request);
  bytes.resize(static_cast<std::size_t>(size));
  if (size == 0) return;
  MPI_Ibcast(bytes.data(), static_cast<int>(size), MPI_BYTE, 0, MPI_COMM_WORLD, &request);
  wait_polling(request);
}

#endif

}  // namespace gait
