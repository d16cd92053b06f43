// Profile file readers: SIMPACK .prw/.prr text and two-column "y z" files, with file:line errors.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "quakerail/common/error.hpp"
#include "quakerail/contact/profile.hpp"

namespace quakerail::contact {

namespace {

// One line of input with its 1-based number.
struct Line {
  std::string_view text;
  int number;
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int n = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view l = text.substr(pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    if (end == text.size() && l.empty() && n > 0) break;  // text ends with a newline
    lines.push_back({l, ++n});
    if (end == text.size()) break;
    pos = end + 1;
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\v\f");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\v\f");
  return s.substr(b, e - b + 1);
}

// Removes everything from the first comment character on.
std::string_view strip_comment(std::string_view s, std::string_view comment_chars) {
  const auto c = s.find_first_of(comment_chars);
  return c == std::string_view::npos ? s : s.substr(0, c);
}

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& key,
                       const std::string& message) {
  throw InputError(InputIssue{SourceLocation{file, line, column}, key, message});
}

// A token with its 1-based column.
struct Token {
  std::string_view text;
  int column;
};

std::vector<Token> tokenize(std::string_view line, std::string_view full_line,
                            std::string_view separators) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (separators.find(line[i]) != std::string_view::npos) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < line.size() && separators.find(line[j]) == std::string_view::npos) ++j;
    const auto col = static_cast<int>(line.data() + i - full_line.data()) + 1;
    out.push_back({line.substr(i, j - i), col});
    i = j;
  }
  return out;
}

bool parse_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

// "'token' <rest>" built by appending (GCC 12 warns falsely on "'" + std::string(...)).
std::string quoted(std::string_view token, std::string_view rest) {
  std::string s;
  s.reserve(token.size() + rest.size() + 2);
  s.push_back('\'');
  s.append(token);
  s.push_back('\'');
  s.append(rest);
  return s;
}

std::string mm(double v_m) {
  std::ostringstream o;
  o.precision(6);
  o << v_m * 1e3;
  return o.str();
}

std::string kind_name(ProfileKind k) {
  switch (k) {
    case ProfileKind::Wheel: return "wheel";
    case ProfileKind::Rail: return "rail";
    case ProfileKind::TrackSide: return "track-side";
  }
  return "?";
}

// Raw points in file coordinates with their lines.
struct RawPoints {
  std::vector<Vec2> p;
  std::vector<int> line;
  int end_line = 0;  // line to report "too few points" at
};

// --- two-column files ------------------------------------------------------------------------

RawPoints parse_two_column(const std::vector<Line>& lines, const std::string& file) {
  RawPoints raw;
  for (const Line& l : lines) {
    const std::string_view body = trim(strip_comment(l.text, "#!%"));
    if (body.empty()) continue;
    const auto tok = tokenize(body, l.text, " \t,;");
    for (const Token& t : tok) {
      double v;
      if (!parse_double(t.text, v))
        fail(file, l.number, t.column, "",
             quoted(t.text, " is not a number (expected two columns 'y z' in mm)"));
    }
    if (tok.size() != 2)
      fail(file, l.number, tok.size() > 2 ? tok[2].column : 1, "",
           "expected two columns 'y z' in mm, found " + std::to_string(tok.size()));
    double y, z;
    parse_double(tok[0].text, y);
    parse_double(tok[1].text, z);
    raw.p.emplace_back(y, z);
    raw.line.push_back(l.number);
  }
  raw.end_line = lines.empty() ? 0 : lines.back().number;
  return raw;
}

// --- SIMPACK profile files -------------------------------------------------------------------

// The spline-block settings we honour, with SIMPACK's defaults.
struct SimpackSettings {
  int type = -1;  // header: 0 rail, 1 wheel
  double point_dist_min = 0.0, shift_y = 0.0, shift_z = 0.0, rotate = 0.0;
  double bound_y_min = 1.0, bound_y_max = 0.0, bound_z_min = 1.0, bound_z_max = 0.0;
  int mirror_y = 0, mirror_z = 0, inversion = 0;
  double units_len_f = 1.0, units_ang_f = 1.0;
};

RawPoints parse_simpack(const std::vector<Line>& lines, const std::string& file, ProfileKind kind,
                        SimpackSettings& set) {
  enum class Block { None, Header, Spline, Points, Done };
  Block block = Block::None;
  RawPoints raw;
  int type_line = 0;
  int point_begin_line = 0;
  bool seen_header = false, seen_points = false;

  // Numeric keys of the spline block and where their value goes.
  std::map<std::string, double*, std::less<>> real_keys = {
      {"approx.smooth", nullptr},       {"point.dist.min", &set.point_dist_min},
      {"shift.y", &set.shift_y},        {"shift.z", &set.shift_z},
      {"rotate", &set.rotate},          {"bound.y.min", &set.bound_y_min},
      {"bound.y.max", &set.bound_y_max}, {"bound.z.min", &set.bound_z_min},
      {"bound.z.max", &set.bound_z_max}, {"units.len.f", &set.units_len_f},
      {"units.ang.f", &set.units_ang_f}, {"file.mtime", nullptr}};
  std::map<std::string, int*, std::less<>> flag_keys = {
      {"mirror.y", &set.mirror_y}, {"mirror.z", &set.mirror_z}, {"inversion", &set.inversion}};
  const std::vector<std::string_view> text_keys = {"file", "comment", "units.len", "units.ang"};

  for (const Line& l : lines) {
    const std::string_view body = trim(strip_comment(l.text, "!"));
    if (body.empty()) continue;
    // Block delimiters.
    if (body == "header.begin") {
      block = Block::Header;
      seen_header = true;
      continue;
    }
    if (body == "header.end" || body == "spline.end") {
      block = body == "spline.end" ? Block::Done : Block::None;
      continue;
    }
    if (body == "spline.begin") {
      block = Block::Spline;
      continue;
    }
    if (body == "point.begin") {
      if (block != Block::Spline) fail(file, l.number, 1, "point.begin", "outside spline.begin/end");
      block = Block::Points;
      point_begin_line = l.number;
      seen_points = true;
      continue;
    }
    if (body == "point.end") {
      if (block != Block::Points) fail(file, l.number, 1, "point.end", "without point.begin");
      block = Block::Spline;
      raw.end_line = l.number;
      continue;
    }
    // Profile points: y z [weight].
    if (block == Block::Points) {
      const auto tok = tokenize(body, l.text, " \t,;");
      for (const Token& t : tok) {
        double v;
        if (!parse_double(t.text, v))
          fail(file, l.number, t.column, "",
               quoted(t.text, " is not a number (expected 'y z [weight]')"));
      }
      if (tok.size() < 2 || tok.size() > 3)
        fail(file, l.number, 1, "",
             "expected 'y z [weight]', found " + std::to_string(tok.size()) + " values");
      double y, z;
      parse_double(tok[0].text, y);
      parse_double(tok[1].text, z);
      raw.p.emplace_back(y, z);
      raw.line.push_back(l.number);
      continue;
    }
    // key = value.
    const auto eq = body.find('=');
    if (eq == std::string_view::npos || (block != Block::Header && block != Block::Spline))
      fail(file, l.number, 1, "", "unexpected text '" + std::string(body) + "' in a SIMPACK profile");
    const std::string_view key = trim(body.substr(0, eq));
    const std::string_view value = trim(body.substr(eq + 1));
    const int vcol = static_cast<int>(value.data() - l.text.data()) + 1;
    if (block == Block::Header) {
      double v;
      if (key != "version" && key != "type")
        fail(file, l.number, 1, std::string(key), "unknown SIMPACK header key");
      if (!parse_double(value, v))
        fail(file, l.number, vcol, std::string(key), "value '" + std::string(value) + "' is not a number");
      if (key == "type") {
        if (v != 0.0 && v != 1.0)
          fail(file, l.number, vcol, "type", "must be 0 (rail profile) or 1 (wheel profile)");
        set.type = static_cast<int>(v);
        type_line = l.number;
      }
      continue;
    }
    if (std::find(text_keys.begin(), text_keys.end(), key) != text_keys.end()) continue;
    if (auto it = real_keys.find(key); it != real_keys.end()) {
      double v;
      if (!parse_double(value, v))
        fail(file, l.number, vcol, std::string(key), "value '" + std::string(value) + "' is not a number");
      if (key == "units.len.f" && !(v > 0.0))
        fail(file, l.number, vcol, std::string(key), "must be > 0 (length unit per metre, mm: 1000)");
      if (key == "units.ang.f" && !(v > 0.0))
        fail(file, l.number, vcol, std::string(key), "must be > 0 (angle unit per radian)");
      if (key == "point.dist.min" && v < 0.0)
        fail(file, l.number, vcol, std::string(key), "must be >= 0");
      if (it->second) *it->second = v;
      continue;
    }
    if (auto it = flag_keys.find(key); it != flag_keys.end()) {
      double v;
      if (!parse_double(value, v) || (v != 0.0 && v != 1.0))
        fail(file, l.number, vcol, std::string(key), "must be 0 or 1, found '" + std::string(value) + "'");
      *it->second = static_cast<int>(v);
      continue;
    }
    if (key == "type" || key == "version") continue;  // spline data type: original file type
    fail(file, l.number, 1, std::string(key), "unknown SIMPACK spline key (not supported)");
  }
  const int last = lines.empty() ? 0 : lines.back().number;
  if (!seen_points) fail(file, last, 0, "point.begin", "no 'point.begin' block in the SIMPACK profile");
  if (block == Block::Points)
    fail(file, last, 0, "point.end", "'point.begin' at line " + std::to_string(point_begin_line) +
                                         " is not closed by 'point.end'");
  // The header type must match what the caller expects.
  if (seen_header && set.type >= 0 && kind != ProfileKind::TrackSide) {
    const int want = kind == ProfileKind::Wheel ? 1 : 0;
    if (set.type != want)
      fail(file, type_line, 1, "type",
           std::string("file is a ") + (set.type == 1 ? "wheel" : "rail") + " profile (type = " +
               std::to_string(set.type) + ") but a " + kind_name(kind) + " profile is expected");
  }
  return raw;
}

// Applies the SIMPACK processing steps 1-7 in their numbered order; result in metres.
void apply_simpack(RawPoints& raw, const SimpackSettings& s) {
  // 1: minimum point distance.
  if (s.point_dist_min > 0.0 && !raw.p.empty()) {
    RawPoints kept;
    kept.end_line = raw.end_line;
    for (std::size_t i = 0; i < raw.p.size(); ++i) {
      if (!kept.p.empty() && (raw.p[i] - kept.p.back()).norm() < s.point_dist_min) continue;
      kept.p.push_back(raw.p[i]);
      kept.line.push_back(raw.line[i]);
    }
    raw = std::move(kept);
  }
  // 2: shift; 3: rotation about x.
  const double a = s.rotate / s.units_ang_f;
  const double c = std::cos(a), sn = std::sin(a);
  for (Vec2& q : raw.p) {
    q += Vec2(s.shift_y, s.shift_z);
    q = Vec2(c * q.x() - sn * q.y(), sn * q.x() + c * q.y());
  }
  // 4: boundaries (active where min < max).
  const bool by = s.bound_y_min < s.bound_y_max, bz = s.bound_z_min < s.bound_z_max;
  if (by || bz) {
    RawPoints kept;
    kept.end_line = raw.end_line;
    for (std::size_t i = 0; i < raw.p.size(); ++i) {
      const Vec2& q = raw.p[i];
      if (by && (q.x() < s.bound_y_min || q.x() > s.bound_y_max)) continue;
      if (bz && (q.y() < s.bound_z_min || q.y() > s.bound_z_max)) continue;
      kept.p.push_back(q);
      kept.line.push_back(raw.line[i]);
    }
    raw = std::move(kept);
  }
  // 5: mirroring; 6: inversion of the order; 7: units.
  for (Vec2& q : raw.p) {
    if (s.mirror_y) q.x() = -q.x();
    if (s.mirror_z) q.y() = -q.y();
    q /= s.units_len_f;
  }
  if (s.inversion) {
    std::reverse(raw.p.begin(), raw.p.end());
    std::reverse(raw.line.begin(), raw.line.end());
  }
}

// --- checks common to both formats -----------------------------------------------------------

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// Largest |coordinate| of a profile point after unit conversion [m]. Wheel and rail profiles span
// a few hundred mm; a point metres away is a unit or shift mistake, and a huge one would make the
// chord-length parameter of the smooth curve lose the short segments to rounding.
constexpr double kMaxCoordinate_m = 2.0;

ProfilePoints finalize(RawPoints raw, const std::string& file, ProfileKind kind,
                       const ProfileReadOptions& opt, double min_distance) {
  ProfilePoints out;
  out.file = file;
  for (std::size_t i = 0; i < raw.p.size(); ++i)
    if (!(std::abs(raw.p[i].x()) <= kMaxCoordinate_m && std::abs(raw.p[i].y()) <= kMaxCoordinate_m))
      fail(file, raw.line[i], 0, "",
           "profile point (" + mm(raw.p[i].x()) + ", " + mm(raw.p[i].y()) + ") mm is outside +-" +
               mm(kMaxCoordinate_m) + " mm (after the unit and any SIMPACK shift/rotation); check the "
               "unit (two-column files are in mm) and the shift");
  // Drop near-duplicates (exact duplicates too, whatever min_distance).
  for (std::size_t i = 0; i < raw.p.size(); ++i) {
    const double d = out.points.empty() ? 1.0 : (raw.p[i] - out.points.back()).norm();
    if (!out.points.empty() && (d < min_distance || d == 0.0)) continue;
    out.points.push_back(raw.p[i]);
    out.lines.push_back(raw.line[i]);
  }
  const int end_line = out.lines.empty() ? raw.end_line : out.lines.back();
  if (out.points.size() < 4)
    fail(file, end_line, 0, "",
         "only " + std::to_string(out.points.size()) + " distinct profile point(s); at least 4 are needed");

  // Orientation: wheel/rail profiles run towards increasing lateral coordinate; a track-side shape
  // is turned so that its material (below the outline) is on the right (clockwise).
  if (opt.require_monotonic) {
    if (out.points.front().x() > out.points.back().x()) {
      std::reverse(out.points.begin(), out.points.end());
      std::reverse(out.lines.begin(), out.lines.end());
    }
  } else {
    double area2 = 0.0;
    for (std::size_t i = 0; i < out.points.size(); ++i) {
      const Vec2& a = out.points[i];
      const Vec2& b = out.points[(i + 1) % out.points.size()];
      area2 += a.x() * b.y() - b.x() * a.y();
    }
    if (area2 > 0.0) {
      std::reverse(out.points.begin(), out.points.end());
      std::reverse(out.lines.begin(), out.lines.end());
    }
  }

  // Monotonic lateral coordinate.
  const auto& P = out.points;
  if (opt.require_monotonic) {
    for (std::size_t i = 0; i + 1 < P.size(); ++i) {
      if (P[i + 1].x() < P[i].x() - 1e-9)
        fail(file, out.lines[i + 1], 0, "",
             "profile is not monotonic: y goes back from " + mm(P[i].x()) + " mm (line " +
                 std::to_string(out.lines[i]) + ") to " + mm(P[i + 1].x()) +
                 " mm; the points must run from one side of the " + kind_name(kind) +
                 " profile to the other");
    }
  }
  // Turning back on itself (a spike).
  for (std::size_t i = 1; i + 1 < P.size(); ++i) {
    const Vec2 d0 = P[i] - P[i - 1], d1 = P[i + 1] - P[i];
    if (d0.dot(d1) < -0.95 * d0.norm() * d1.norm())
      fail(file, out.lines[i + 1], 0, "",
           "profile turns back on itself at line " + std::to_string(out.lines[i]) +
               " (non-monotonic point order)");
  }
  // Self-intersection (loops), with a bounding-box prefilter.
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    const double xi0 = std::min(P[i].x(), P[i + 1].x()), xi1 = std::max(P[i].x(), P[i + 1].x());
    const double yi0 = std::min(P[i].y(), P[i + 1].y()), yi1 = std::max(P[i].y(), P[i + 1].y());
    for (std::size_t j = i + 2; j + 1 < P.size(); ++j) {
      if (std::max(P[j].x(), P[j + 1].x()) < xi0 || std::min(P[j].x(), P[j + 1].x()) > xi1) continue;
      if (std::max(P[j].y(), P[j + 1].y()) < yi0 || std::min(P[j].y(), P[j + 1].y()) > yi1) continue;
      if (segments_cross(P[i], P[i + 1], P[j], P[j + 1]))
        fail(file, out.lines[j + 1], 0, "",
             "profile crosses itself (loop): segment ending at line " + std::to_string(out.lines[j + 1]) +
                 " crosses the segment from line " + std::to_string(out.lines[i]) + " to line " +
                 std::to_string(out.lines[i + 1]));
    }
  }
  // A wheel's flange must be at negative lateral coordinate.
  if (kind == ProfileKind::Wheel) {
    const auto it = std::max_element(P.begin(), P.end(),
                                     [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); });
    if (it->x() > 0.0)
      fail(file, out.lines[static_cast<std::size_t>(it - P.begin())], 0, "",
           "the flange (largest radius, y = " + mm(it->x()) +
               " mm) is at positive y; the flange side must be at negative y (mirror the profile)");
  }
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(InputIssue{SourceLocation{path, 0, 0}, "", "cannot open the profile file"});
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ProfilePoints parse_profile_points(std::string_view text, const std::string& name, ProfileKind kind,
                                   const ProfileReadOptions& options) {
  const auto lines = split_lines(text);
  const bool simpack = text.find("header.begin") != std::string_view::npos ||
                       text.find("spline.begin") != std::string_view::npos;
  RawPoints raw;
  double min_distance = options.min_point_distance;
  if (simpack) {
    SimpackSettings set;
    raw = parse_simpack(lines, name, kind, set);
    apply_simpack(raw, set);
    min_distance = std::max(min_distance, set.point_dist_min / set.units_len_f);
    // SIMPACK z points down: wheel f = z, rail v = -z.
    if (kind != ProfileKind::Wheel)
      for (Vec2& q : raw.p) q.y() = -q.y();
  } else {
    raw = parse_two_column(lines, name);
    // Two-column: mm, z up; wheel f = -z, rail v = z.
    for (Vec2& q : raw.p) {
      q /= options.two_column_units_per_m;
      if (kind == ProfileKind::Wheel) q.y() = -q.y();
    }
  }
  return finalize(std::move(raw), name, kind, options, min_distance);
}

ProfilePoints read_profile_points(const std::string& path, ProfileKind kind,
                                  const ProfileReadOptions& options) {
  return parse_profile_points(read_file(path), path, kind, options);
}

WheelProfile make_wheel_profile(const ProfilePoints& pts) {
  WheelProfile w;
  w.curve = ProfileCurve::interpolate(pts.points);
  w.source = pts.file;
  return w;
}

RailProfile make_rail_profile(const ProfilePoints& pts) {
  RailProfile r;
  r.curve = ProfileCurve::interpolate(pts.points);
  r.source = pts.file;
  return r;
}

WheelProfile read_wheel_profile(const std::string& path, const ProfileReadOptions& options) {
  return make_wheel_profile(read_profile_points(path, ProfileKind::Wheel, options));
}

RailProfile read_rail_profile(const std::string& path, const ProfileReadOptions& options) {
  return make_rail_profile(read_profile_points(path, ProfileKind::Rail, options));
}

RailProfile read_track_side_profile(const std::string& path, ProfileReadOptions options) {
  options.require_monotonic = false;
  return make_rail_profile(read_profile_points(path, ProfileKind::TrackSide, options));
}

double WheelProfile::f_at_taping_line() const {
  // First parameter where u(s) crosses 0, by bisection on the bracketing segment.
  for (std::size_t i = 0; i < curve.segment_count(); ++i) {
    double a = curve.knot(i), b = curve.knot(i + 1);
    const double ua = curve.point(a).x(), ub = curve.point(b).x();
    if ((ua <= 0.0 && ub >= 0.0) || (ua >= 0.0 && ub <= 0.0)) {
      for (int it = 0; it < 100; ++it) {
        const double m = 0.5 * (a + b);
        if ((curve.point(m).x() <= 0.0) == (ua <= 0.0)) a = m; else b = m;
      }
      return curve.point(0.5 * (a + b)).y();
    }
  }
  throw std::logic_error("WheelProfile::f_at_taping_line: the profile does not contain u = 0");
}

}  // namespace quakerail::contact
