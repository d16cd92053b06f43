// Sweeps of a small real study (two-body case, ARKODE runs): limits against a brute-force scan
// written independently of the study code, resume after an interruption, threads, failures.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "quakerail/io/case_file.hpp"
#include "quakerail/study/sweep.hpp"

namespace quakerail::study {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(QUAKERAIL_TEST_DATA_DIR) + "/data";
const std::string kStudy = kData + "/two_body.study.yaml";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string fresh_dir(const std::string& name) {
  const std::string d = testing::TempDir() + "/quakerail_sweep_" + name;
  fs::remove_all(d);
  return d;
}

SweepReport sweep(const Study& s, const std::string& out, int jobs = 1, bool limits_only = false) {
  SweepOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.limits_only = limits_only;
  o.progress = false;
  return run_sweep(s, o);
}

// Did the stopper engage? One run straight through io and solve, keys written by hand.
bool stopper_reached(double f, double a_mm, const std::vector<std::string>& extra) {
  std::ostringstream end;
  end.precision(12);
  end << 5.0 / f + 2.0;
  std::ostringstream amp;
  amp << a_mm / 1000.0;
  std::vector<std::string> sets = extra;
  sets.push_back("motions.base_motion.sines[0].frequency_hz=" + std::to_string(f));
  sets.push_back("motions.base_motion.sines[0].amplitude_m=" + amp.str());
  sets.push_back("motions.base_motion.sines[0].cycles=5");
  sets.push_back("time.end_s=" + end.str());
  io::Case c = io::load_case(kData + "/two_body_study.yaml", sets);
  std::vector<double> y = model::reference_state(c.model);
  EXPECT_TRUE(solve::solve_static_equilibrium(c.model, 0, y).converged);
  const solve::RunResult r = solve::simulate(c.model, c.solver, c.run, y, nullptr);
  EXPECT_TRUE(r.ok) << r.failure;
  for (const auto& e : r.events)
    if (e.element == "stopper") return true;
  return false;
}

// The whole grid 10..80 mm for each task, then the paper's definition by a scan from below.
TEST(Sweep, LimitsMatchABruteForceScan) {
  const std::map<std::string, std::vector<std::string>> cases = {
      {"base", {}},
      {"stiff_secondary",
       {"spring_dampers.secondary_left.stiffness_N_per_m=[2.8e5, 2.8e5, 4.0e5]",
        "spring_dampers.secondary_right.stiffness_N_per_m=[2.8e5, 2.8e5, 4.0e5]"}}};
  const Study stepping = load_study(kStudy);
  const Study bisection = load_study(kStudy, {"amplitude.method=bisection"});
  const SweepReport rs = sweep(stepping, fresh_dir("scan_stepping"));
  const SweepReport rb = sweep(bisection, fresh_dir("scan_bisection"));
  const Study guessed = load_study(kStudy, {"amplitude.method=bisection", "amplitude.guess_from=base"});
  const SweepReport rg = sweep(guessed, fresh_dir("scan_guessed"));
  ASSERT_EQ(rs.limits.size(), 4u);
  ASSERT_EQ(rb.limits.size(), 4u);
  ASSERT_EQ(rg.limits.size(), 4u);

  for (std::size_t i = 0; i < rs.limits.size(); ++i) {
    const TaskLimit& l = rs.limits[i];
    SCOPED_TRACE(l.case_name + " at " + std::to_string(l.frequency_hz) + " Hz");
    std::vector<bool> derailed;
    for (double a = 10; a <= 80; a += 5) derailed.push_back(stopper_reached(l.frequency_hz, a, cases.at(l.case_name)));
    std::size_t first = 0;
    while (first < derailed.size() && !derailed[first]) ++first;
    ASSERT_GT(first, 0u) << "the test study must not derail at from_mm";
    ASSERT_LT(first, derailed.size()) << "the test study must derail below to_mm";
    const bool monotone = std::all_of(derailed.begin() + first, derailed.end(), [](bool d) { return d; });

    ASSERT_TRUE(l.complete);
    EXPECT_EQ(l.result.status, LimitResult::Status::Found);
    EXPECT_DOUBLE_EQ(*l.result.limit_mm, 10 + 5.0 * (first - 1));
    EXPECT_DOUBLE_EQ(*l.result.first_derailing_mm, 10 + 5.0 * first);
    if (monotone) {
      EXPECT_TRUE(l.result.monotone);
      EXPECT_EQ(rb.limits[i].result.limit_mm, l.result.limit_mm);  // bisection agrees when monotone
      EXPECT_LT(rb.limits[i].result.runs(), static_cast<int>(derailed.size()));
      EXPECT_EQ(rg.limits[i].result.limit_mm, l.result.limit_mm);  // and so does the guessed bracket
    }
  }
  EXPECT_EQ(rs.runs_failed, 0);

  // The guess case searches as plain bisection; the other case starts at its limit.
  for (std::size_t i = 0; i < 2; ++i) {
    const LimitResult& base_g = rg.limits[i].result;  // base, 0.8 and 2.0 Hz
    ASSERT_EQ(rg.limits[i].case_name, "base");
    ASSERT_EQ(rg.limits[i + 2].case_name, "stiff_secondary");
    ASSERT_TRUE(base_g.limit_mm && rg.limits[i + 2].result.limit_mm);
    EXPECT_EQ(base_g.runs(), rb.limits[i].result.runs());
    const LimitResult& other = rg.limits[i + 2].result;
    ASSERT_FALSE(other.evaluations.empty());
    EXPECT_DOUBLE_EQ(other.evaluations.front().amplitude_mm, *base_g.limit_mm);
    // Bracketing from the guess costs about twice log2 of its distance to the limit, in steps.
    const double d = std::abs(*other.limit_mm - *base_g.limit_mm) / 5;
    EXPECT_LE(other.runs(), 2 * static_cast<int>(std::ceil(std::log2(d + 1))) + 4);
  }
}

// A sweep killed after k runs (runs.jsonl cut there, with or without a torn half line) resumes,
// runs exactly the missing runs and writes the same limits.csv.
void check_resume(const Study& s, const std::string& name) {
  const std::string full = fresh_dir(name + "_full");
  const SweepReport ref = sweep(s, full);
  const auto all = lines(full + "/runs.jsonl");
  const int n = static_cast<int>(all.size());
  ASSERT_EQ(ref.runs_executed, n);
  ASSERT_GT(n, 10);
  std::multiset<std::string> all_keys;
  for (const auto& l : all) {
    RunRecord r;
    ASSERT_TRUE(from_json_line(l, &r));
    all_keys.insert(run_key(r));
  }

  for (const int k : {n / 3, 2 * n / 3}) {
    for (const bool torn : {false, true}) {
      SCOPED_TRACE("k = " + std::to_string(k) + (torn ? ", torn last line" : ""));
      const std::string dir = fresh_dir(name + "_" + std::to_string(k) + (torn ? "_torn" : ""));
      fs::create_directories(dir);
      {
        std::ofstream out(dir + "/runs.jsonl", std::ios::binary);
        for (int i = 0; i < k; ++i) out << all[i] << '\n';
        if (torn) out << all[k].substr(0, all[k].size() / 2);
      }
      const SweepReport rep = sweep(s, dir);
      EXPECT_EQ(rep.runs_executed, n - k);
      EXPECT_EQ(rep.runs_reused, k);
      EXPECT_EQ(rep.skipped_lines, torn ? 1 : 0);
      EXPECT_EQ(read(dir + "/limits.csv"), read(full + "/limits.csv"));
      // Every run exactly once (the torn half line aside).
      std::multiset<std::string> keys;
      for (const auto& r : read_run_log(dir + "/runs.jsonl")) keys.insert(run_key(r));
      EXPECT_EQ(keys, all_keys);
    }
  }

  // Restarting a finished sweep runs nothing and rewrites the same limits.
  const SweepReport again = sweep(s, full);
  EXPECT_EQ(again.runs_executed, 0);
  EXPECT_EQ(again.runs_reused, n);
}

TEST(Sweep, ResumeRunsExactlyTheRest) {
  check_resume(load_study(kStudy), "resume");
  // Cut inside the guess case's searches or after them: the other case's guesses replay alike.
  check_resume(load_study(kStudy, {"amplitude.method=bisection", "amplitude.guess_from=base"}), "resume_guessed");
}

// Sweeps s on one and on two threads; returns the -j 1 output directory after comparing.
std::string expect_same_bytes_on_one_and_two_threads(const Study& s, const std::string& name) {
  const std::string one = fresh_dir(name + "_j1"), two = fresh_dir(name + "_j2");
  const SweepReport r1 = sweep(s, one, 1);
  const SweepReport r2 = sweep(s, two, 2);
  EXPECT_EQ(r2.workers, 2);
  EXPECT_EQ(r1.runs_executed, r2.runs_executed);
  EXPECT_EQ(read(one + "/limits.csv"), read(two + "/limits.csv"));
  EXPECT_EQ(read(one + "/limits.json"), read(two + "/limits.json"));
  return one;
}

TEST(Sweep, ThreadsGiveTheSameBytesWithGuessedBrackets) {
  expect_same_bytes_on_one_and_two_threads(
      load_study(kStudy, {"amplitude.method=bisection", "amplitude.guess_from=base", "frequencies_hz=[0.8, 1.4, 2.0]"}),
      "guess");
}

TEST(Sweep, ThreadsGiveTheSameBytes) {
  const std::string one = expect_same_bytes_on_one_and_two_threads(load_study(kStudy), "plain");
  const std::string csv = read(one + "/limits.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case,frequency_hz,limit_amplitude_mm,first_derailing_amplitude_mm,limit_acceleration_mps2,runs,monotone");
}

TEST(Sweep, LimitsOnlyReportsIncompleteTasks) {
  const Study s = load_study(kStudy);
  const std::string full = fresh_dir("lo_full");
  sweep(s, full);
  const auto all = lines(full + "/runs.jsonl");
  const std::string dir = fresh_dir("lo_part");
  fs::create_directories(dir);
  {
    std::ofstream out(dir + "/runs.jsonl");
    for (std::size_t i = 0; i < all.size() / 2; ++i) out << all[i] << '\n';
  }
  const SweepReport rep = sweep(s, dir, 1, true);
  EXPECT_EQ(rep.runs_executed, 0);
  EXPECT_GT(rep.incomplete(), 0);
  const int rows = static_cast<int>(lines(dir + "/limits.csv").size()) - 1;
  EXPECT_EQ(rows, static_cast<int>(rep.limits.size()) - rep.incomplete());
  EXPECT_EQ(lines(dir + "/runs.jsonl").size(), all.size() / 2);  // nothing run, nothing added
}

// Shards split the tasks; merging their logs and resuming rewrites the full limits, running nothing.
TEST(Sweep, ShardsMergeIntoTheFullResult) {
  const Study s = load_study(kStudy);
  const std::string full = fresh_dir("shard_full");
  sweep(s, full);
  std::vector<std::string> logs;
  for (int i = 0; i < 3; ++i) {
    SweepOptions o;
    o.out_dir = fresh_dir("shard_" + std::to_string(i));
    o.shard_index = i;
    o.shard_count = 3;
    o.progress = false;
    const SweepReport r = run_sweep(s, o);
    EXPECT_EQ(r.limits.size(), study_tasks(s, i, 3).size());
    logs.push_back(o.out_dir + "/runs.jsonl");
  }
  const std::string merged = fresh_dir("shard_merged");
  merge_run_logs(merged + "/runs.jsonl", logs);
  const SweepReport rep = sweep(s, merged);
  EXPECT_EQ(rep.runs_executed, 0);
  EXPECT_EQ(read(merged + "/limits.csv"), read(full + "/limits.csv"));
}

TEST(Sweep, FailedRunsAreRecordedAndTheSweepGoesOn) {
  const Study s = load_study(kStudy, {"excitation_cases={failing: [\"solver.max_steps=3\"], base: []}",
                                      "frequencies_hz=[2.0]", "amplitude.to_mm=20"});
  const std::string dir = fresh_dir("failing");
  const SweepReport rep = sweep(s, dir);
  EXPECT_EQ(rep.runs_failed, 3 + 0);  // 10, 15, 20 mm of `failing`; `base` runs fine
  ASSERT_EQ(rep.limits.size(), 2u);
  EXPECT_EQ(rep.limits[1].case_name, "failing");
  EXPECT_EQ(rep.limits[1].result.status, LimitResult::Status::NeverDerails);
  EXPECT_EQ(rep.limits[1].result.unknown, 3);
  bool seen = false;
  for (const auto& r : read_run_log(dir + "/runs.jsonl"))
    if (r.case_name == "failing") {
      EXPECT_FALSE(r.ok);
      EXPECT_FALSE(r.failure.empty());
      seen = true;
    }
  EXPECT_TRUE(seen);
  EXPECT_NE(read(dir + "/limits.csv").find("\nfailing,2,,,,3,true\n"), std::string::npos) << read(dir + "/limits.csv");
}

// The message of the InputError that preflight(s) must throw ("" and a failure if it does not).
std::string preflight_error(const Study& s) {
  try {
    preflight(s);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected InputError";
  return "";
}

TEST(Sweep, PreflightNamesUnknownEventElements) {
  const std::string m = preflight_error(load_study(kStudy, {"criteria=[event:buffer]"}));
  EXPECT_NE(m.find("no element 'buffer'"), std::string::npos) << m;
  EXPECT_NE(m.find("stopper, yaw_damper"), std::string::npos) << m;
  const Study bad = load_study(kStudy, {"excitation_cases={typo: [\"solver.rtoll=1e-7\"]}"});
  EXPECT_THROW(preflight(bad), InputError);
  // With the breakpoints passed the stopper has no events: a study counting them would call every
  // run safe, so the preflight refuses it.
  const std::string passed =
      preflight_error(load_study(kStudy, {"excitation_cases={base: [\"solver.locate_spring_breakpoints=false\"]}"}));
  EXPECT_NE(passed.find("no element 'stopper'"), std::string::npos) << passed;
  EXPECT_NE(passed.find("locate_spring_breakpoints"), std::string::npos) << passed;
}

TEST(Sweep, ShardsPartitionTheTasks) {
  const Study s = load_study(kStudy, {"frequencies_hz={from: 0.5, step: 0.1, to: 1.5}"});
  const auto all = study_tasks(s);
  EXPECT_EQ(all.size(), 2u * 11u);
  std::size_t total = 0;
  for (int i = 0; i < 4; ++i) total += study_tasks(s, i, 4).size();
  EXPECT_EQ(total, all.size());
  EXPECT_THROW(study_tasks(s, 4, 4), std::invalid_argument);

  // With a guess case, shards split the frequencies: each task's guess source is in its shard.
  const Study g = load_study(kStudy, {"frequencies_hz={from: 0.5, step: 0.1, to: 1.5}", "amplitude.method=bisection",
                                      "amplitude.guess_from=base"});
  total = 0;
  for (int i = 0; i < 4; ++i) {
    const auto shard = study_tasks(g, i, 4);
    total += shard.size();
    for (const Task& t : shard) {
      EXPECT_EQ(t.frequency_index % 4, i);
      EXPECT_TRUE(std::any_of(shard.begin(), shard.end(), [&](const Task& u) {
        return u.case_index == g.guess_case && u.frequency_index == t.frequency_index;
      }));
    }
  }
  EXPECT_EQ(total, all.size());
}

}  // namespace
}  // namespace quakerail::study
