// Run outputs: timeseries.csv (first column t_s, then the channels of the selected groups,
// quakerail/io/channels.hpp, with units in the names) written as the run goes, and summary.json with status, solver statistics, events and failure.
#pragma once

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quakerail/io/case_file.hpp"
#include "quakerail/io/channels.hpp"
#include "quakerail/io/checkpoint.hpp"
#include "quakerail/io/hdf5_writer.hpp"

namespace quakerail::io {

/// Streams samples to CSV (flushed every few rows, so a failed or killed run keeps them). With part
/// contacts, also part_contacts.csv beside it: one row per sample and pair in contact (long format,
/// so only pairs that ever touch appear): t_s, pair, normal_N, friction_N, points, penetration_mm,
/// and the force-weighted contact point in the track part's frame x_m, y_m, z_m.
class TimeseriesWriter : public solve::Observer {
 public:
  /// Writes `dir`/timeseries.csv and/or `dir`/timeseries.h5 (c.outputs.csv, c.outputs.hdf5) with
  /// the channels of the case's output groups.
  TimeseriesWriter(const Case& c, const std::string& dir);
  /// Continues the outputs of a checkpointed run in `dir`: the files are cut back to where they
  /// were at the checkpoint and appended to (CSV only; throws for HDF5 outputs).
  TimeseriesWriter(const Case& c, const std::string& dir, const WriterState& resume);
  ~TimeseriesWriter() override;
  /// Pairs that touched at a sample: first and last time, largest normal force, in order of first
  /// contact (summary.json "part_contacts").
  nlohmann::json part_contact_summary() const;
  /// Responding decks: peaks over the samples of |u|, |du/dt|, |absolute acceleration|, |R| and the
  /// ductility demand max |u| / u_y (summary.json "viaduct_response").
  nlohmann::json deck_summary() const;
  void sample(double t, const double* y, const model::Modes& modes) override;
  void event(const model::EventRecord& ev) override { events_.push_back(ev); }
  /// At a checkpoint: flushes and starts the channel evaluation afresh (as a resumed run does).
  void checkpoint(const solve::ResumePoint& p) override;
  /// How far the files are written (after flush()), for a checkpoint.
  WriterState state();
  /// Writes what is buffered (CSV rows, the HDF5 chunk being filled) and flushes the files.
  void flush();
  long rows() const { return rows_; }

 private:
  const model::Model& model_;
  ChannelEvaluator eval_;
  bool csv_ = true;
  std::ofstream out_;
  std::unique_ptr<Hdf5Series> h5_;
  std::string line_;  // one formatted row, reused (no allocation per sample)
  std::vector<model::EventRecord> events_;
  long rows_ = 0;
  std::ofstream parts_out_;
  std::vector<double> pc_first_s_, pc_last_s_, pc_peak_N_;
  std::vector<double> deck_peaks_;  // kDeckPeaks per deck (run_output.cpp)
};

/// The solver statistics of a run as JSON (steps, failures, evaluations, Jacobians, roots...).
nlohmann::json solver_stats_json(const solve::SolverStats& s);

/// summary.json content for a run.
nlohmann::json run_summary(const Case& c, const solve::RunResult& r, const std::string& scheme,
                           const solve::EquilibriumResult* eq);

/// Writes JSON atomically (temporary file, then rename).
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace quakerail::io
