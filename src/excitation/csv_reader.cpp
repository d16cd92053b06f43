// Two-column CSV reader: time [s], acceleration [g or m/s^2]; optional header; uniform or not.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "quakerail/excitation/ground_motion_record.hpp"
#include "text_scan.hpp"

namespace quakerail::excitation {

using detail::fail;
using detail::NumberStatus;
using detail::TextLine;
using detail::Token;

namespace {

// A uniform record may deviate from t_begin + i*dt by this fraction of dt (printed digits).
constexpr double kUniformTolerance = 1e-3;
// Resampling beyond this many samples is refused (memory); resample_dt then has to be given.
constexpr double kMaxResampledSamples = 5e7;

// One data row as read, with its line for messages.
struct Row {
  double t = 0.0;  // [s]
  double a = 0.0;  // [input unit]
  int line = 0;
  int time_column = 0;
};

// Fields of a line: split at commas if it has any, otherwise at blanks; fields are trimmed.
void split_fields(std::string_view line, std::vector<Token>& out) {
  out.clear();
  if (line.find(',') == std::string_view::npos) {
    detail::split_whitespace(line, out);
    return;
  }
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', begin), line.size());
    std::size_t b = begin;
    std::size_t e = end;
    while (b < e && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(line[e - 1]))) --e;
    out.push_back({line.substr(b, e - b), static_cast<int>(b) + 1});
    if (end == line.size()) break;
    begin = end + 1;
  }
}

// Acceleration unit named in a header field, e.g. "acc (g)" or "a [m/s^2]"; nullopt if none.
std::optional<AccelerationUnit> unit_in_header(std::string_view field) {
  const std::size_t open = field.find_first_of("([");
  if (open == std::string_view::npos) return std::nullopt;
  const std::size_t close = field.find_first_of(")]", open + 1);
  if (close == std::string_view::npos) return std::nullopt;
  std::string unit;
  for (char c : field.substr(open + 1, close - open - 1))
    if (!std::isspace(static_cast<unsigned char>(c)))
      unit += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return parse_acceleration_unit(unit);
}

// Reads one numeric field or fails at its column.
double field_number(const std::string& source, int line, const Token& field, const char* what) {
  if (field.text.empty())
    fail(source, line, field.column, fmt::format("the {} field is empty", what));
  double value = 0.0;
  const NumberStatus status = detail::parse_number(field.text, value);
  if (status == NumberStatus::not_a_number)
    fail(source, line, field.column,
         fmt::format("{} is not a number ({} expected)", detail::quoted(field.text), what));
  if (status == NumberStatus::not_finite)
    fail(source, line, field.column,
         fmt::format("the {} is {}; every value must be finite", what, detail::quoted(field.text)));
  return value;
}

// Linear interpolation of the rows onto n_steps + 1 uniform times from rows.front().t.
std::vector<double> resample(const std::vector<Row>& rows, double dt, std::size_t n_steps) {
  std::vector<double> out(n_steps + 1);
  std::size_t k = 0;
  for (std::size_t i = 0; i <= n_steps; ++i) {
    const double t = i == n_steps ? rows.back().t : rows.front().t + static_cast<double>(i) * dt;
    while (k + 2 < rows.size() && rows[k + 1].t <= t) ++k;
    const double w = (t - rows[k].t) / (rows[k + 1].t - rows[k].t);
    out[i] = rows[k].a + std::clamp(w, 0.0, 1.0) * (rows[k + 1].a - rows[k].a);
  }
  return out;
}

}  // namespace

GroundMotionRecord parse_csv_record(std::string_view text, const std::string& source,
                                    const CsvRecordOptions& options) {
  if (!(options.resample_dt >= 0.0) || !std::isfinite(options.resample_dt))
    throw std::invalid_argument("parse_csv_record: options.resample_dt must be finite and >= 0");
  const char* unit_name = options.unit == AccelerationUnit::g ? "g" : "m/s^2";
  const std::string acc_what = fmt::format("acceleration [{}]", unit_name);

  // Rows: skip blank and '#' lines; the first other line may be a header (non-numeric first field).
  std::vector<Row> rows;
  std::vector<Token> fields;
  bool first_content = true;
  int last_line = 0;
  for (const TextLine& line : detail::split_lines(text)) {
    last_line = line.number;
    // Blank: every character a separator (also '\r', '\f', '\v', which split_fields drops).
    const std::size_t first = line.text.find_first_not_of(" \t\r\f\v");
    if (first == std::string_view::npos || line.text[first] == '#') continue;
    split_fields(line.text, fields);
    if (fields.empty()) continue;

    // Header line: names the columns, may name the acceleration unit, which must agree.
    double probe = 0.0;
    if (first_content &&
        detail::parse_number(fields[0].text, probe) == NumberStatus::not_a_number) {
      first_content = false;
      if (fields.size() >= 2) {
        const auto header_unit = unit_in_header(fields[1].text);
        if (header_unit && *header_unit != options.unit)
          fail(source, line.number, fields[1].column,
               fmt::format("the header says the acceleration is in {} but the record is read as {} (the record's "
                           "`unit` key: g or mps2); give the unit of the file",
                           to_string(*header_unit), unit_name));
      }
      continue;
    }
    first_content = false;

    // Exactly two fields: time and acceleration.
    if (fields.size() < 2)
      fail(source, line.number, static_cast<int>(line.text.size()) + 1,
           fmt::format("missing column: expected 2 columns (time [s], {}), found 1", acc_what));
    if (fields.size() > 2)
      fail(source, line.number, fields[2].column,
           fmt::format("expected 2 columns (time [s], {}), found {}", acc_what, fields.size()));
    Row row;
    row.t = field_number(source, line.number, fields[0], "time [s]");
    row.a = field_number(source, line.number, fields[1], acc_what.c_str());
    row.line = line.number;
    row.time_column = fields[0].column;

    // Time strictly increasing (steps need not be equal: a non-uniform record is resampled).
    if (!rows.empty() && !(row.t > rows.back().t))
      fail(source, line.number, row.time_column,
           fmt::format("time {} s is not after the previous time {} s (line {}); times must "
                       "increase strictly (unequal steps are allowed and are resampled)",
                       row.t, rows.back().t, rows.back().line));
    rows.push_back(row);
  }

  // Enough data.
  if (last_line == 0 || (rows.empty() && first_content))
    fail(source, 1, 0,
         fmt::format("the file is empty; expected rows of time [s], {} (an optional header line "
                     "first)",
                     acc_what));
  if (rows.size() < 2)
    fail(source, rows.empty() ? last_line : rows.front().line, 0,
         fmt::format("the file holds {} data row(s); at least 2 are needed", rows.size()));

  // Uniform step if every time lies on t_begin + i*dt to a small fraction of dt.
  const double duration = rows.back().t - rows.front().t;  // [s]
  const double dt_mean = duration / static_cast<double>(rows.size() - 1);
  bool uniform = true;
  double dt_min = duration;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double on_grid = rows.front().t + static_cast<double>(i) * dt_mean;
    if (std::abs(rows[i].t - on_grid) > kUniformTolerance * dt_mean) uniform = false;
    if (i > 0) dt_min = std::min(dt_min, rows[i].t - rows[i - 1].t);
  }

  // Convert to m/s^2 once; resample a non-uniform record by linear interpolation.
  const double to_si = options.unit == AccelerationUnit::g ? kStandardGravity : 1.0;
  GroundMotionRecord record;
  record.source = source;
  record.t_begin = rows.front().t;
  if (uniform) {
    record.dt = dt_mean;
    record.acceleration.reserve(rows.size());
    for (const Row& row : rows) record.acceleration.push_back(row.a * to_si);
    return record;
  }
  const double dt_wanted = options.resample_dt > 0.0 ? options.resample_dt : dt_min;
  const double steps = std::ceil(duration / dt_wanted * (1.0 - 1e-12));
  if (steps > kMaxResampledSamples)
    fail(source, rows.front().line, 0,
         fmt::format("the times are unequally spaced and resampling at {} s would need {} "
                     "samples; give a coarser resample step",
                     dt_wanted, steps));
  const auto n_steps = static_cast<std::size_t>(steps);
  record.dt = duration / static_cast<double>(n_steps);
  record.acceleration = resample(rows, record.dt, n_steps);
  for (double& a : record.acceleration) a *= to_si;
  record.resampled = true;
  return record;
}

GroundMotionRecord read_csv_record(const std::filesystem::path& file,
                                   const CsvRecordOptions& options) {
  return parse_csv_record(detail::read_text_file(file), file.string(), options);
}

}  // namespace quakerail::excitation
