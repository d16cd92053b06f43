// The sweep on MPI ranks: rank 0 coordinates (hands out tasks, appends every run to runs.jsonl,
// writes the limits), the other ranks run limit searches and send each finished run back at once.
//
// Messages (all MPI_CHAR text on MPI_COMM_WORLD):
//   worker -> 0  kReady   "" at start, then the number of runs the finished task executed
//   0 -> worker  kTask    JSON {"case_index": c, "frequency_index": f, "guess_mm": first guess or
//                         null, "records": [runs.jsonl lines of that task]}, once its guess is ready
//   0 -> worker  kStop    "" when every task has been handed out
//   worker -> 0  kRecord  one runs.jsonl line, sent as soon as the run is done
// Messages between two ranks arrive in order, so a task's records precede its kReady.
#include "quakerail/study/sweep.hpp"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "sweep_internal.hpp"

#ifdef QUAKERAIL_HAVE_MPI
#include <mpi.h>
#endif

namespace quakerail::study {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

#ifndef QUAKERAIL_HAVE_MPI

bool mpi_available() { return false; }

SweepReport run_sweep_mpi(const Study&, const SweepOptions&, bool*) {
  throw std::logic_error("run_sweep_mpi: quakerail was built without MPI");
}

#else

bool mpi_available() { return true; }

namespace {

enum Tag { kReady = 1, kTask = 2, kStop = 3, kRecord = 4 };

// MPI_Init / MPI_Finalize for the life of one sweep.
struct MpiSession {
  MpiSession() { MPI_Init(nullptr, nullptr); }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

void send(const std::string& text, int dest, Tag tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

// Receives the next message from `source` (any rank if MPI_ANY_SOURCE), whatever its length.
std::string receive(int source, int* from, int* tag) {
  MPI_Status st;
  MPI_Probe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  *from = st.MPI_SOURCE;
  *tag = st.MPI_TAG;
  return text;
}

void serve(const Study& s, const SweepOptions& opt, int size, const std::vector<Task>& tasks,
           const std::vector<Task>& pending, const std::vector<RunRecord>& records, RunLog* log,
           std::chrono::steady_clock::time_point t0, SweepReport& rep);

// Rank 0: preflight, hand out the pending tasks with their recorded runs, log every run, finish.
SweepReport coordinate(const Study& s, const SweepOptions& opt, int size) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepReport rep;
  rep.workers = size - 1;
  const std::vector<Task> tasks = study_tasks(s, opt.shard_index, opt.shard_count);
  const std::string log_path = opt.out_dir + "/runs.jsonl";

  // Set up; any failure is broadcast so the workers stop instead of waiting.
  std::exception_ptr error;
  std::unique_ptr<RunLog> log;
  std::vector<RunRecord> records;
  std::vector<Task> pending;
  try {
    std::filesystem::create_directories(opt.out_dir);
    if (!opt.limits_only) {
      preflight(s);
      log = std::make_unique<RunLog>(log_path);
      records = read_run_log(log_path);
      pending = detail::pending_tasks(s, tasks, index_runs(records));
    }
  } catch (...) {
    error = std::current_exception();
  }
  int ok = error ? 0 : 1;
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (error) std::rethrow_exception(error);

  // From here on a failure would leave the workers waiting: end the whole job instead.
  try {
    serve(s, opt, size, tasks, pending, records, log.get(), t0, rep);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quakerail sweep, rank 0: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  return rep;
}

// Rank 0 after setup: serve the workers until each got kStop, then write the limits.
void serve(const Study& s, const SweepOptions& opt, int size, const std::vector<Task>& tasks,
           const std::vector<Task>& pending, const std::vector<RunRecord>& records, RunLog* log,
           std::chrono::steady_clock::time_point t0, SweepReport& rep) {
  detail::Progress progress(opt.progress, static_cast<int>(tasks.size()), static_cast<int>(pending.size()),
                            detail::expected_runs_per_task(s));
  // Tasks go to idle workers once their guess is ready; `runs` holds every record for the guesses.
  const std::vector<Task> order = detail::hand_out_order(s, pending);
  std::vector<char> started(order.size(), 0);
  RunIndex runs = index_runs(records);
  std::deque<int> idle;
  int stopped = 0;
  auto dispatch = [&] {
    while (!idle.empty()) {
      const int i = detail::next_ready(s, order, started, runs);
      if (i < 0) {
        if (std::find(started.begin(), started.end(), 0) != started.end()) {
          // Wait for a guess, unless no worker is busy: then it cannot come.
          if (static_cast<int>(idle.size()) + stopped == size - 1)
            throw std::runtime_error(detail::no_guess_message(s, order, started));
          return;
        }
        for (const int w : idle) send("", w, kStop);
        stopped += static_cast<int>(idle.size());
        idle.clear();
        return;
      }
      // The task, its first guess and the recorded runs of its case and frequency.
      started[static_cast<std::size_t>(i)] = 1;
      const Task& t = order[static_cast<std::size_t>(i)];
      const auto guess = detail::guess_for(s, t, runs).mm;
      nlohmann::json lines = nlohmann::json::array();
      for (const RunRecord& r : records)
        if (r.case_name == s.cases[t.case_index].name && r.frequency_hz == s.frequencies_hz[t.frequency_index])
          lines.push_back(to_json_line(r, judge(r, s.criteria)));
      send(nlohmann::json{{"case_index", t.case_index},
                          {"frequency_index", t.frequency_index},
                          {"guess_mm", guess ? nlohmann::json(*guess) : nlohmann::json(nullptr)},
                          {"records", lines}}
               .dump(),
           idle.front(), kTask);
      idle.pop_front();
    }
  };
  while (stopped < size - 1) {
    int from = 0, tag = 0;
    const std::string msg = receive(MPI_ANY_SOURCE, &from, &tag);
    if (tag == kRecord) {
      log->append(msg);
      RunRecord r;
      const bool parsed = from_json_line(msg, &r);
      if (parsed) runs.emplace(run_key(r), r);
      const bool failed = parsed && !r.ok;
      ++rep.runs_executed;
      rep.runs_failed += failed;
      progress.run_done(failed);
      continue;
    }
    if (!msg.empty()) progress.task_done(std::stoi(msg));
    idle.push_back(from);
    dispatch();
  }
  detail::finish(s, opt, tasks, t0, rep);
  progress.finish(rep);
}

// Ranks > 0: run the searches handed out, sending every run back as soon as it is done.
void work(const Study& s, const SweepOptions& opt) {
  int ok = 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (!ok) return;
  send("", 0, kReady);
  for (;;) {
    int from = 0, tag = 0;
    const std::string msg = receive(0, &from, &tag);
    if (tag == kStop) return;
    const nlohmann::json j = nlohmann::json::parse(msg);
    const Task t{j.at("case_index").get<int>(), j.at("frequency_index").get<int>()};
    std::optional<double> guess;
    if (!j.at("guess_mm").is_null()) guess = j.at("guess_mm").get<double>();
    std::vector<RunRecord> records;
    for (const auto& line : j.at("records")) {
      RunRecord r;
      if (from_json_line(line.get<std::string>(), &r)) records.push_back(std::move(r));
    }
    detail::Executor ex = [&](const std::vector<std::string>& overrides, double a) {
      RunRecord r = detail::execute_and_log(s, t, overrides, a, opt.out_dir, nullptr);
      send(to_json_line(r, judge(r, s.criteria)), 0, kRecord);
      return r;
    };
    int n = 0;
    detail::search_task(s, t, index_runs(records), guess, &ex, &n);
    send(std::to_string(n), 0, kReady);
  }
}

}  // namespace

SweepReport run_sweep_mpi(const Study& s, const SweepOptions& opt, bool* is_root) {
  MpiSession session;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  *is_root = rank == 0;
  if (size == 1) return run_sweep(s, opt);
  if (rank == 0) return coordinate(s, opt, size);
  try {
    work(s, opt);
  } catch (const std::exception& e) {
    // A worker cannot report through rank 0 any more: stop the whole job.
    std::fprintf(stderr, "quakerail sweep, rank %d: %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  return {};
}

#endif

}  // namespace quakerail::study
