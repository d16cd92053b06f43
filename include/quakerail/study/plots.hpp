// Figures of saved results, drawn by the matplotlib scripts in scripts/plot/:
//   limits.csv      -> limit_diagram.py (amplitude just before derailment vs frequency, with lines
//                      of constant acceleration) and limit_ratio.py (each case / the reference case)
//   fragility.csv   -> fragility.py (probability of derailment vs the intensity measure, the
//                      lognormal fit and its bootstrap band)
//   timeseries.csv  -> time_histories.py (excitation, wheel/rail displacement, carbody relative to
//                      the section, Y/Q and ΔQ/Q, coupler buffers, yaw damper; only the figures
//                      whose channels exist; a generic case: one figure per channel group), or the
//                      channels / channel groups asked for
// Figures go to <folder>/figures/ as PNG (300 dpi) and SVG (and PDF on request).
#pragma once

#include <string>
#include <vector>

namespace quakerail::study {

/// The folder of the figure scripts in the source tree this program was built from.
std::string default_plot_scripts_dir();

/// A Python with matplotlib: /usr/bin/python3 (Debian's, which sees python3-matplotlib) if it
/// exists, else `python3` from PATH.
std::string default_python();

struct PlotOptions {
  std::string scripts_dir = default_plot_scripts_dir();
  std::string python = default_python();
  std::string reference_case = "single_car";   ///< denominator of limit_ratio.py
  std::string scale = "loglog";                ///< limit diagram axes: loglog | linear
  std::string formats = "png,svg";             ///< png (300 dpi), svg, pdf
  std::vector<std::string> channels;           ///< time histories of these channels only (globs, or re:REGEX)
  std::vector<std::string> groups;             ///< time histories of these channel groups (docs/outputs.md)
};

/// One script call: argv[0] is the Python, argv[1] the script.
struct PlotJob {
  std::vector<std::string> argv;
  std::string what;   ///< for messages, e.g. "limit diagram of out/limits.csv"
};

/// The script calls that regenerate the figures of a results folder: its limits.csv (the ratio
/// figure only if the reference case and another case are in it) and the timeseries.csv in it and
/// in every folder below its runs/. Throws std::runtime_error if the folder has neither, or if a
/// script is missing from scripts_dir.
std::vector<PlotJob> plot_jobs(const std::string& results_dir, const PlotOptions& opt);

/// Runs a program with its arguments (no shell) and waits; returns its exit status, or -1 if it
/// could not be started or did not exit normally.
int run_program(const std::vector<std::string>& argv);

}  // namespace quakerail::study
