// PEER NGA .AT2 reader: 4 header lines (the 4th gives NPTS and DT), then the values in g.
#include <algorithm>
#include <cctype>
#include <cmath>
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

constexpr int kHeaderLines = 4;
constexpr const char* kHeaderExample =
    "expected e.g. 'NPTS=   5372, DT=   .0100 SEC' (NGA-West2) or '  5372   .0100   NPTS, DT' "
    "(older PEER files)";

// Number of points and time step from header line 4, with the columns where they were found.
struct At2Header {
  double npts = 0.0;
  double dt = 0.0;  // [s]
  int npts_column = 0;
  int dt_column = 0;
};

std::string to_upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// Position of `word` in `upper` not preceded or followed by a letter; npos if absent.
std::size_t find_word(const std::string& upper, std::string_view word) {
  std::size_t pos = upper.find(word);
  while (pos != std::string::npos) {
    const bool letter_before = pos > 0 && std::isalpha(static_cast<unsigned char>(upper[pos - 1]));
    const std::size_t after = pos + word.size();
    const bool letter_after =
        after < upper.size() && std::isalpha(static_cast<unsigned char>(upper[after]));
    if (!letter_before && !letter_after) return pos;
    pos = upper.find(word, pos + 1);
  }
  return std::string::npos;
}

// Index of the first non-blank character at or after `pos`.
std::size_t skip_blanks(std::string_view s, std::size_t pos) {
  while (pos < s.size() && (s[pos] == ' ' || s[pos] == '\t')) ++pos;
  return pos;
}

// The value token after "KEY =" (up to a blank or a comma), or an empty token if there is no '='.
Token value_after_equals(std::string_view line, std::size_t key_end) {
  std::size_t pos = skip_blanks(line, key_end);
  if (pos >= line.size() || (line[pos] != '=' && line[pos] != ':')) return {};
  pos = skip_blanks(line, pos + 1);
  std::size_t end = pos;
  while (end < line.size() && line[end] != ',' && line[end] != ' ' && line[end] != '\t') ++end;
  return {line.substr(pos, end - pos), static_cast<int>(pos) + 1};
}

// Reads one header number or fails at its column.
double header_number(const std::string& source, int line, const Token& token, const char* name) {
  double value = 0.0;
  if (token.text.empty())
    fail(source, line, token.column, fmt::format("{} has no value; {}", name, kHeaderExample));
  if (detail::parse_number(token.text, value) != NumberStatus::ok)
    fail(source, line, token.column,
         fmt::format("{} value {} is not a finite number; {}", name, detail::quoted(token.text),
                     kHeaderExample));
  return value;
}

// Header line 4 in either spelling: "NPTS= n, DT= dt [SEC]" (any order, '=' or ':', any case) or
// "n dt NPTS, DT" (values first, in the order of the keywords).
At2Header parse_npts_dt(const std::string& source, const TextLine& line) {
  const std::string upper = to_upper(line.text);
  const std::size_t npts_pos = find_word(upper, "NPTS");
  const std::size_t dt_pos = find_word(upper, "DT");
  if (npts_pos == std::string::npos || dt_pos == std::string::npos)
    fail(source, line.number, 1,
         fmt::format("header line 4 must give the number of points NPTS and the time step DT; "
                     "found {}; {}",
                     detail::quoted(line.text), kHeaderExample));

  At2Header header;
  const Token npts_token = value_after_equals(line.text, npts_pos + 4);
  const Token dt_token = value_after_equals(line.text, dt_pos + 2);
  if (npts_token.column > 0 && dt_token.column > 0) {
    // Keyword form: "NPTS= 5372, DT= .0100 SEC".
    header.npts = header_number(source, line.number, npts_token, "NPTS");
    header.dt = header_number(source, line.number, dt_token, "DT");
    header.npts_column = npts_token.column;
    header.dt_column = dt_token.column;
  } else if (npts_token.column == 0 && dt_token.column == 0) {
    // Values-first form: "  5380   .0100   NPTS, DT".
    std::vector<Token> tokens;
    detail::split_whitespace(line.text.substr(0, std::min(npts_pos, dt_pos)), tokens);
    if (tokens.size() != 2)
      fail(source, line.number, 1,
           fmt::format("header line 4 must hold two values before the keywords NPTS, DT; found "
                       "{}; {}",
                       tokens.size(), kHeaderExample));
    const bool npts_first = npts_pos < dt_pos;
    const Token& n = tokens[npts_first ? 0 : 1];
    const Token& d = tokens[npts_first ? 1 : 0];
    header.npts = header_number(source, line.number, n, "NPTS");
    header.dt = header_number(source, line.number, d, "DT");
    header.npts_column = n.column;
    header.dt_column = d.column;
  } else {
    fail(source, line.number, 1,
         fmt::format("header line 4 mixes 'KEY= value' and 'values KEYS' forms; {}",
                     kHeaderExample));
  }

  // NPTS a whole number of at least 2, DT positive.
  if (header.npts < 2.0 || header.npts != std::floor(header.npts) || header.npts > 1e9)
    fail(source, line.number, header.npts_column,
         fmt::format("NPTS must be a whole number of at least 2; found {}", header.npts));
  if (!(header.dt > 0.0))
    fail(source, line.number, header.dt_column,
         fmt::format("DT must be a positive time step in seconds; found {}", header.dt));
  return header;
}

// Header line 3 names the quantity and unit: only an acceleration in g is accepted.
void check_quantity_and_unit(const std::string& source, const TextLine& line) {
  const std::string upper = to_upper(line.text);
  if (upper.find("VELOCITY") != std::string::npos ||
      upper.find("DISPLACEMENT") != std::string::npos)
    fail(source, line.number, 1,
         fmt::format("header line 3 {} describes a velocity or displacement series (.VT2/.DT2); "
                     "give the acceleration file (.AT2)",
                     detail::quoted(line.text)));
  if (upper.find("CM/S") != std::string::npos || find_word(upper, "GAL") != std::string::npos ||
      upper.find("M/S") != std::string::npos)
    fail(source, line.number, 1,
         fmt::format("header line 3 {} gives a unit other than g; PEER .AT2 values are read in g "
                     "(convert the file, or use the CSV reader with unit m/s^2)",
                     detail::quoted(line.text)));
}

}  // namespace

GroundMotionRecord parse_peer_at2(std::string_view text, const std::string& source) {
  const std::vector<TextLine> lines = detail::split_lines(text);

  // An empty file, or one that stops inside the header.
  if (std::all_of(lines.begin(), lines.end(),
                  [](const TextLine& l) { return detail::is_blank(l.text); }))
    fail(source, 1, 0,
         "the file is empty; a PEER .AT2 file has 4 header lines (the 4th with NPTS and DT) "
         "followed by the acceleration values in g");
  if (lines.size() < kHeaderLines)
    fail(source, static_cast<int>(lines.size()), 0,
         fmt::format("the file ends after {} line(s), inside the header; a PEER .AT2 file has 4 "
                     "header lines, the 4th giving NPTS and DT",
                     lines.size()));

  // Header: line 3 quantity/unit, line 4 NPTS and DT.
  check_quantity_and_unit(source, lines[2]);
  const At2Header header = parse_npts_dt(source, lines[3]);
  const auto npts = static_cast<std::size_t>(header.npts);

  // Values: any number per line, separated by blanks; converted from g to m/s^2.
  GroundMotionRecord record;
  record.source = source;
  record.t_begin = 0.0;
  record.dt = header.dt;
  // NPTS comes from the file: reserve no more than the text can hold (a value takes at least two
  // bytes, a digit and a separator), so a header that claims 1e9 points allocates nothing big.
  record.acceleration.reserve(std::min(npts, text.size() / 2 + 1));
  std::vector<Token> tokens;
  int last_data_line = kHeaderLines;
  for (std::size_t k = kHeaderLines; k < lines.size(); ++k) {
    const TextLine& line = lines[k];
    tokens.clear();
    detail::split_whitespace(line.text, tokens);
    if (!tokens.empty()) last_data_line = line.number;
    for (const Token& token : tokens) {
      double value = 0.0;
      const NumberStatus status = detail::parse_number(token.text, value);
      if (status == NumberStatus::not_a_number)
        fail(source, line.number, token.column,
             fmt::format("{} is not a number (acceleration value {} in g expected)",
                         detail::quoted(token.text), record.acceleration.size() + 1));
      if (status == NumberStatus::not_finite)
        fail(source, line.number, token.column,
             fmt::format("acceleration value {} is {}; every value must be finite",
                         record.acceleration.size() + 1, detail::quoted(token.text)));
      if (record.acceleration.size() == npts)
        fail(source, line.number, token.column,
             fmt::format("more values than NPTS = {} given on line 4 (this is value {}); the "
                         "header and the data disagree",
                         npts, npts + 1));
      record.acceleration.push_back(value * kStandardGravity);
    }
  }

  // Fewer values than announced: a truncated file or a wrong header.
  if (record.acceleration.size() != npts)
    fail(source, lines[3].number, header.npts_column,
         fmt::format("NPTS = {} but the file holds {} values (data ends on line {}); the header "
                     "and the data disagree (truncated file?)",
                     npts, record.acceleration.size(), last_data_line));
  return record;
}

GroundMotionRecord read_peer_at2(const std::filesystem::path& file) {
  return parse_peer_at2(detail::read_text_file(file), file.string());
}

}  // namespace quakerail::excitation
