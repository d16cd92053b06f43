// `quakerail motion`: intensity measures and response spectra of a record; `quakerail synth`:
// spectrum-compatible synthetic records (docs/ground_motions.md, sections 7 and 8).
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "quakerail/common/error.hpp"
#include "quakerail/excitation/intensity_measures.hpp"
#include "quakerail/excitation/synthetic_record.hpp"
#include "quakerail/study/plots.hpp"

namespace quakerail::cli {

namespace {

namespace ex = quakerail::excitation;
namespace fs = std::filesystem;

struct MotionArgs {
  std::string record, format, unit = "g", baseline = "quadratic", out_dir;
  bool spectrum = false, plot = true;
  std::vector<double> damping{0.05};
  double period_from = 0.02, period_to = 10;
  int period_count = 100;
};

[[noreturn]] void bad_option(const std::string& option, const std::string& message) {
  InputIssue i;
  i.key = option;
  i.message = message;
  throw InputError(std::move(i));
}

ex::GroundMotionRecord read_record(const std::string& file, const std::string& format, const std::string& unit) {
  std::string ext = fs::path(file).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool at2 = format.empty() ? ext == ".at2" : format == "at2";
  if (at2) return ex::read_peer_at2(file);
  return ex::read_csv_record(file, {unit == "g" ? ex::AccelerationUnit::g : ex::AccelerationUnit::m_per_s2, 0.0});
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) bad_option("-o", "cannot write " + p.string());
}

void run_motion(const MotionArgs& a) {
  const ex::GroundMotionRecord r = read_record(a.record, a.format, a.unit);
  const std::vector<double> periods = a.spectrum ? ex::log_periods(a.period_from, a.period_to, a.period_count) : std::vector<double>{};
  if (a.spectrum)
    for (double z : a.damping) ex::spectral_value(r, periods.front(), z);  // bad damping before any output
  ex::ProcessingOptions po;
  po.baseline = *ex::parse_baseline(a.baseline);
  const ex::IntensityMeasures m = ex::intensity_measures(r, po);
  const double g = ex::kStandardGravity;

  // The scalar measures.
  fmt::print("{}: {} samples, dt {} s, {:.3f} to {:.3f} s{}\n", r.source, r.size(), r.dt, r.t_begin, r.t_end(),
             r.resampled ? " (resampled)" : "");
  fmt::print("  PGA          {:10.4f} m/s^2 ({:.4f} g) at {:.3f} s\n", m.peaks.acceleration.value, m.peaks.acceleration.value / g,
             m.peaks.acceleration.time);
  fmt::print("  PGV          {:10.4f} m/s at {:.3f} s      (baseline {})\n", m.peaks.velocity.value, m.peaks.velocity.time, a.baseline);
  fmt::print("  PGD          {:10.4f} m at {:.3f} s\n", m.peaks.displacement.value, m.peaks.displacement.time);
  fmt::print("  Housner SI   {:10.4f} m        (integral of PSv, 5 %, 0.1-2.5 s)\n", m.housner_si_m);
  fmt::print("  Japanese SI  {:10.4f} m/s      (mean Sv, 20 %, 0.1-2.5 s; {:.1f} kine)\n", m.japanese_si_mps, m.japanese_si_mps * 100);
  fmt::print("  Arias        {:10.4f} m/s\n", m.arias_mps);
  fmt::print("  D5-95        {:10.3f} s        ({:.3f} to {:.3f} s)\n", m.d5_95.duration_s(), m.d5_95.t_from_s, m.d5_95.t_to_s);

  // Spectra: a table on stdout, the CSV and figure with -o.
  std::string csv = "period_s,damping,Sd_m,Sv_mps,Sa_mps2,PSv_mps,PSa_mps2\n";
  if (a.spectrum) {
    for (double z : a.damping) {
      const auto sp = ex::response_spectrum(r, periods, z);
      fmt::print("  spectrum, damping {}: T [s], Sa [g], Sv [m/s], Sd [m]\n", z);
      for (std::size_t i = 0; i < sp.size(); i += std::max<std::size_t>(1, sp.size() / 12))
        fmt::print("    {:8.3f} {:8.4f} {:8.4f} {:8.4f}\n", sp[i].period_s, sp[i].sa / g, sp[i].sv, sp[i].sd);
      for (const auto& s : sp)
        csv += fmt::format("{:.6g},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", s.period_s, z, s.sd, s.sv, s.sa, s.psv, s.psa);
    }
  }
  if (a.out_dir.empty()) return;
  fs::create_directories(a.out_dir);
  const nlohmann::ordered_json j = {
      {"record", r.source}, {"samples", r.size()}, {"dt_s", r.dt}, {"baseline", a.baseline},
      {"pga_mps2", m.peaks.acceleration.value}, {"pga_g", m.peaks.acceleration.value / g}, {"t_pga_s", m.peaks.acceleration.time},
      {"pgv_mps", m.peaks.velocity.value}, {"t_pgv_s", m.peaks.velocity.time},
      {"pgd_m", m.peaks.displacement.value}, {"t_pgd_s", m.peaks.displacement.time},
      {"housner_si_m", m.housner_si_m}, {"japanese_si_mps", m.japanese_si_mps}, {"arias_mps", m.arias_mps},
      {"d5_95_s", m.d5_95.duration_s()}, {"t5_s", m.d5_95.t_from_s}, {"t95_s", m.d5_95.t_to_s}};
  write_file(fs::path(a.out_dir) / "intensity_measures.json", j.dump(2) + "\n");
  fmt::print("wrote {}/intensity_measures.json\n", a.out_dir);
  if (!a.spectrum) return;
  const fs::path spectra = fs::path(a.out_dir) / "spectra.csv";
  write_file(spectra, csv);
  fmt::print("wrote {}\n", spectra.string());
  if (!a.plot) return;
  const std::vector<std::string> argv{study::default_python(), study::default_plot_scripts_dir() + "/response_spectrum.py",
                                      spectra.string(), "--out", a.out_dir + "/figures/spectra", "--title", r.source};
  if (study::run_program(argv) != 0) fmt::print(stderr, "warning: figure not made (response_spectrum.py failed)\n");
  else fmt::print("wrote {}/figures/spectra.png, .svg\n", a.out_dir);
}

struct SynthArgs {
  std::string target, out;
  double damping = 0.05;
  int count = 1;
  ex::SyntheticOptions o;
};

void run_synth(const SynthArgs& a) {
  const ex::TargetSpectrum target = ex::read_target_spectrum(a.target, a.damping);
  if (a.count < 1 || a.count > 10000) bad_option("--count", fmt::format("must be in 1..10000, got {}", a.count));
  if (a.count > 1) fs::create_directories(a.out);
  for (int k = 0; k < a.count; ++k) {
    ex::SyntheticOptions o = a.o;
    o.seed = a.o.seed + static_cast<std::uint64_t>(k);
    const ex::SyntheticRecord s = ex::generate_synthetic_record(target, o);
    const fs::path file = a.count == 1 ? fs::path(a.out) : fs::path(a.out) / fmt::format("synthetic_seed{}.csv", o.seed);
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    write_file(file, ex::synthetic_record_csv(s.record));
    fmt::print("{}: seed {}, {} samples, PGA {:.4f} g, spectrum within {:.1f} % of the target over {}-{} s "
               "(realisation {}, {} iterations){}\n",
               file.string(), o.seed, s.record.size(), std::abs(ex::peak_acceleration(s.record).value) / ex::kStandardGravity,
               100 * s.max_error, target.period_s.front(), target.period_s.back(), s.attempts, s.iterations,
               s.max_error > o.tolerance ? " (tolerance not reached: more --attempts, --iterations or a longer --duration)" : "");
  }
}

}  // namespace

void add_motion_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("motion", "intensity measures of a ground-motion record (PGA, PGV, PGD, SI, Arias, D5-95) and response spectra");
  auto a = std::make_shared<MotionArgs>();
  cmd->add_option("record", a->record, "record file: PEER .AT2 or two-column CSV (time [s], acceleration)")->required();
  cmd->add_option("--format", a->format, "at2 or csv (default: from the extension)")->check(CLI::IsMember({"at2", "csv"}));
  cmd->add_option("--unit", a->unit, "acceleration unit of a CSV file")->check(CLI::IsMember({"g", "mps2"}))->capture_default_str();
  cmd->add_option("--baseline", a->baseline, "baseline correction for PGV/PGD")
      ->check(CLI::IsMember({"none", "linear", "quadratic"}))->capture_default_str();
  cmd->add_flag("--spectrum", a->spectrum, "also the elastic response spectra (Nigam-Jennings)");
  cmd->add_option("--damping", a->damping, "damping ratios of the spectra (fractions of critical, in [0, 1))")->delimiter(',')->capture_default_str();
  cmd->add_option("--period-from", a->period_from, "shortest period [s]")->capture_default_str();
  cmd->add_option("--period-to", a->period_to, "longest period [s]")->capture_default_str();
  cmd->add_option("--periods", a->period_count, "number of log-spaced periods")->capture_default_str();
  cmd->add_option("-o,--out", a->out_dir, "folder for intensity_measures.json, spectra.csv and figures/spectra.png/svg");
  cmd->add_flag("!--no-plot", a->plot, "do not draw the figure");
  cmd->callback([a] { run_motion(*a); });
}

void add_synth_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "synth", "synthetic spectrum-compatible ground accelerations (SIMQKE-type, seeded), as CSV files the record readers accept");
  auto a = std::make_shared<SynthArgs>();
  cmd->add_option("--target", a->target, "target spectrum table: period [s], Sa [g] (two columns, optional header)")->required();
  cmd->add_option("-o,--out", a->out, "output CSV file (with --count > 1: a folder of synthetic_seed<N>.csv)")->required();
  cmd->add_option("--seed", a->o.seed, "random seed (with --count: the first)")->capture_default_str();
  cmd->add_option("--count", a->count, "number of records, seeds seed..seed+count-1")->capture_default_str();
  cmd->add_option("--damping", a->damping, "damping ratio of the target spectrum")->capture_default_str();
  cmd->add_option("--dt", a->o.dt, "sample interval [s]")->capture_default_str();
  cmd->add_option("--duration", a->o.duration_s, "record length [s]")->capture_default_str();
  cmd->add_option("--rise", a->o.rise_s, "envelope: end of the (t/t1)^2 rise [s]")->capture_default_str();
  cmd->add_option("--strong-end", a->o.strong_end_s, "envelope: end of the strong phase [s]")->capture_default_str();
  cmd->add_option("--decay", a->o.decay_per_s, "envelope: decay rate after the strong phase [1/s]")->capture_default_str();
  cmd->add_option("--iterations", a->o.iterations, "largest number of matching iterations")->capture_default_str();
  cmd->add_option("--tolerance", a->o.tolerance, "matching tolerance, max |Sa/target - 1|")->capture_default_str();
  cmd->add_option("--attempts", a->o.attempts, "realisations tried until one meets the tolerance")->capture_default_str();
  cmd->callback([a] { run_synth(*a); });
}

}  // namespace quakerail::cli
