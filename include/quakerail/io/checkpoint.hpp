// Checkpoints of a run (`quakerail run --checkpoint-every S`, `run --resume OUTDIR`): the resume
// point of the solver and how far the outputs had been written, as JSON in
// OUTDIR/checkpoints/checkpoint_NNNNNNNN.json (N = the output number; doubles round-trip exactly).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quakerail/model/model.hpp"
#include "quakerail/solve/simulation.hpp"

namespace quakerail::io {

/// How far the time-series writer had got at a checkpoint.
struct WriterState {
  long rows = 0;                       // samples written
  std::uintmax_t csv_bytes = 0;        // length of timeseries.csv
  std::uintmax_t parts_bytes = 0;      // length of part_contacts.csv (0: none)
  std::vector<double> pc_first_s, pc_last_s, pc_peak_N;  // part-contact summary so far
  std::vector<double> deck_peaks;      // responding decks: kDeckPeaks running maxima per deck
};

struct Checkpoint {
  solve::ResumePoint point;
  WriterState writer;
  double checkpoint_every_s = 0;       // the schedule, kept by the resumed run
};

/// Writes the checkpoint atomically (temporary file, then rename).
void write_checkpoint(const std::string& path, const Checkpoint& c);

/// Reads a checkpoint of a run of `m`. Throws InputError naming the file if it cannot be read
/// or does not belong to the model (state size, mode counts).
Checkpoint read_checkpoint(const std::string& path, const model::Model& m);

/// The file of the last checkpoint in OUTDIR/checkpoints ("" if there is none).
std::string latest_checkpoint(const std::string& out_dir);

/// OUTDIR/checkpoints/checkpoint_NNNNNNNN.json of output number k.
std::string checkpoint_path(const std::string& out_dir, long k);

}  // namespace quakerail::io
