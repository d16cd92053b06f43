// Post-derailment outcome per car: lateral deviations after the first derailment, parapet and
// adjacent-track reach, resting pose, device forces.
#include "quakerail/io/post_derailment.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace quakerail::io {

namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

}  // namespace

PostDerailmentObserver::PostDerailmentObserver(const model::Model& m, std::vector<std::string> devices,
                                               const std::string& csv_path)
    : m_(m), devices_(std::move(devices)), ws_(m), ydot_(m.n_state()) {
  for (int n = 1;; ++n) {
    const std::string car = "car" + std::to_string(n) + ".";
    Car c;
    c.section = m.body_index(car + "section");
    c.carbody = m.body_index(car + "carbody");
    if (c.section < 0 || c.carbody < 0) break;
    for (int k = 1;; ++k) {
      const int w = m.body_index(car + "wheelset" + std::to_string(k));
      if (w < 0) break;
      c.wheelsets.push_back(w);
    }
    c.device_pairs.resize(devices_.size());
    for (int k = 1;; ++k) {
      const int left = m.body_index(car + "rail" + std::to_string(k) + ".left");
      const int right = m.body_index(car + "rail" + std::to_string(k) + ".right");
      if (left < 0 || right < 0) break;
      c.rails.push_back(left);
      c.rails.push_back(right);
    }
    for (size_t i = 0; i < m.multilinear_springs.size(); ++i)
      if (starts_with(m.multilinear_springs[i].name, car) &&
          m.multilinear_springs[i].name.find(".overturning_device") != std::string::npos)
        c.brackets.push_back(static_cast<int>(i));
    bool have_box = false;
    for (size_t i = 0; i < m.part_contacts.size(); ++i) {
      const model::PartContact& pc = m.part_contacts[i];
      if (!starts_with(pc.name, car)) continue;
      const std::string& track = pc.track_part->spec.name;
      if (track == "parapet" || track == "far_parapet") c.parapet_pairs.push_back(static_cast<int>(i));
      if (starts_with(track, "adjacent_")) c.adjacent_pairs.push_back(static_cast<int>(i));
      for (size_t d = 0; d < devices_.size(); ++d)
        if (pc.vehicle_part->name == devices_[d] || track == devices_[d]) c.device_pairs[d].push_back(static_cast<int>(i));
      if (!have_box && pc.vehicle.body == c.carbody && pc.vehicle_part->name == "carbody") {
        have_box = true;
        c.carbody_lo = c.carbody_hi = pc.vehicle_part->points.front();
        for (const Vec3& p : pc.vehicle_part->points) {
          c.carbody_lo = c.carbody_lo.cwiseMin(p);
          c.carbody_hi = c.carbody_hi.cwiseMax(p);
        }
      }
      if (!has_adjacent_ && track == "adjacent_slab") {  // its centre line: the slab's mid-width
        double lo = 1e300, hi = -1e300;
        for (const Vec2& v : pc.track_part->spec.section.vertices) lo = std::min(lo, v.x()), hi = std::max(hi, v.x());
        adjacent_y_ = 0.5 * (lo + hi);
        has_adjacent_ = true;
      }
    }
    cars_.push_back(std::move(c));
  }
  samples_.resize(cars_.size());
  if (csv_path.empty() || cars_.empty()) return;
  csv_.open(csv_path);
  csv_ << "t_s";
  for (size_t n = 0; n < cars_.size(); ++n) {
    const std::string car = "car" + std::to_string(n + 1) + ".";
    for (size_t k = 0; k < cars_[n].wheelsets.size(); ++k) csv_ << "," << car << "wheelset" << k + 1 << ".y_track_m";
    csv_ << "," << car << "carbody.y_track_m," << car << "carbody.z_track_m," << car << "carbody.roll_deg";
    for (const std::string& d : devices_) csv_ << "," << car << d << ".normal_N";
  }
  csv_ << "\n";
}

void PostDerailmentObserver::sample(double t, const double* y, const model::Modes& modes) {
  if (cars_.empty()) return;
  // What the samples read: the poses, the element forces (brackets) and the part contacts; the
  // wheel contacts, the costliest stage, are left out.
  model::compute_kinematics(m_, modes, t, y, ws_);
  for (size_t i = 0; i < m_.bodies.size(); ++i) {
    ws_.force_W[i].setZero();
    ws_.torque_B[i].setZero();
  }
  model::apply_elements(m_, modes, model::Part::All, ws_);
  model::apply_part_contacts(m_, model::Part::All, y, ydot_.data(), ws_);
  if (csv_.is_open()) csv_ << fmt::format("{:.6f}", t);
  for (size_t n = 0; n < cars_.size(); ++n) {
    const Car& c = cars_[n];
    const Mat3 RsT = ws_.R_WB[c.section].transpose();
    const Vec3 ps = ws_.p_W[c.section];
    Sample s;
    s.t = t;
    for (int w : c.wheelsets) s.wheelset_y.push_back((RsT * (ws_.p_W[w] - ps)).y());
    const Vec3 cb = RsT * (ws_.p_W[c.carbody] - ps);
    const Mat3 R = RsT * ws_.R_WB[c.carbody];
    s.carbody_y = cb.y();
    s.carbody_z = cb.z();
    s.carbody_roll = std::atan2(R(2, 1), R(2, 2));
    s.carbody_nearest_y = 1e300;  // the carbody corner nearest the adjacent track (smallest y)
    for (int i = 0; i < 8; ++i) {
      const Vec3 corner(i & 1 ? c.carbody_hi.x() : c.carbody_lo.x(), i & 2 ? c.carbody_hi.y() : c.carbody_lo.y(),
                        i & 4 ? c.carbody_hi.z() : c.carbody_lo.z());
      s.carbody_nearest_y = std::min(s.carbody_nearest_y, (R * corner + cb).y());
    }
    auto touching = [&](const std::vector<int>& pairs) {
      for (int k : pairs)
        if (ws_.pc_result[k].points_in_contact > 0) return true;
      return false;
    };
    s.parapet = touching(c.parapet_pairs);
    s.adjacent = touching(c.adjacent_pairs);
    for (const auto& pairs : c.device_pairs) {
      double f = 0;
      for (int k : pairs) f += ws_.pc_result[k].normal_force;
      s.device_N.push_back(f);
    }
    for (int b : c.rails) {
      const Mat3 Rr = RsT * ws_.R_WB[b];
      s.rail_roll = std::max(s.rail_roll, std::abs(std::atan2(Rr(2, 1), Rr(2, 2)) - m_.bodies[b].angles0.x()));
    }
    for (int k : c.brackets) s.brackets_N += std::abs(ws_.ml_force[k]);
    if (csv_.is_open()) {
      for (double v : s.wheelset_y) csv_ << fmt::format(",{:.6g}", v);
      csv_ << fmt::format(",{:.6g},{:.6g},{:.6g}", s.carbody_y, s.carbody_z, s.carbody_roll * 180 / kPi);
      for (double f : s.device_N) csv_ << fmt::format(",{:.6g}", f);
    }
    samples_[n].push_back(std::move(s));
  }
  if (csv_.is_open()) csv_ << "\n";
}

nlohmann::json PostDerailmentObserver::summary(const solve::RunResult& r) const {
  nlohmann::json out = nlohmann::json::array();
  for (size_t n = 0; n < cars_.size(); ++n) {
    const std::string car = "car" + std::to_string(n + 1) + ".";
    double t_d = 1e300;
    for (const solve::Derailment& d : r.derailments)
      if (starts_with(d.wheel, car)) t_d = std::min(t_d, d.t_s);
    nlohmann::json j;
    j["car"] = n + 1;
    j["derailed"] = t_d < 1e299;
    j["first_derailment_s"] = t_d < 1e299 ? nlohmann::json(t_d) : nlohmann::json(nullptr);
    const std::vector<Sample>& ss = samples_[n];
    std::vector<double> ws_max(cars_[n].wheelsets.size(), 0.0);
    double cb_max = 0, nearest = 1e300;
    nlohmann::json first_parapet = nullptr, first_adjacent = nullptr;
    for (const Sample& s : ss) {
      if (s.parapet && first_parapet.is_null()) first_parapet = s.t;
      if (s.adjacent && first_adjacent.is_null()) first_adjacent = s.t;
      nearest = std::min(nearest, s.carbody_nearest_y);
      if (s.t < t_d) continue;
      for (size_t k = 0; k < ws_max.size(); ++k) ws_max[k] = std::max(ws_max[k], std::abs(s.wheelset_y[k]));
      cb_max = std::max(cb_max, std::abs(s.carbody_y));
    }
    j["max_lateral_deviation_m"] = t_d < 1e299 ? nlohmann::json(*std::max_element(ws_max.begin(), ws_max.end()))
                                               : nlohmann::json(nullptr);
    j["wheelset_max_lateral_deviation_m"] = t_d < 1e299 ? nlohmann::json(ws_max) : nlohmann::json(nullptr);
    j["carbody_max_lateral_deviation_m"] = t_d < 1e299 ? nlohmann::json(cb_max) : nlohmann::json(nullptr);
    j["reached_parapet_s"] = first_parapet;
    j["touched_adjacent_track_s"] = first_adjacent;
    if (has_adjacent_ && !ss.empty()) {
      j["carbody_nearest_to_adjacent_centre_m"] = nearest - adjacent_y_;
      j["intruded_adjacent_vehicle_gauge"] = nearest - adjacent_y_ < kAdjacentVehicleGaugeHalfWidth_m;
    }
    if (!ss.empty()) {
      const Sample& last = ss.back();
      j["final_pose"] = {{"t_s", last.t},
                         {"carbody_y_m", last.carbody_y},
                         {"carbody_z_m", last.carbody_z},
                         {"carbody_roll_deg", last.carbody_roll * 180 / kPi},
                         {"wheelset_y_m", last.wheelset_y}};
    }
    nlohmann::json dev = nlohmann::json::array();
    for (size_t d = 0; d < devices_.size(); ++d) {
      double peak = 0, impulse = 0;
      nlohmann::json first = nullptr;
      for (size_t i = 0; i < ss.size(); ++i) {
        const double f = ss[i].device_N[d];
        peak = std::max(peak, f);
        if (f > 0 && first.is_null()) first = ss[i].t;
        if (i > 0) impulse += 0.5 * (f + ss[i - 1].device_N[d]) * (ss[i].t - ss[i - 1].t);
      }
      dev.push_back({{"part", devices_[d]}, {"first_contact_s", first}, {"peak_normal_N", peak}, {"impulse_Ns", impulse}});
    }
    j["devices"] = dev;
    // Rails: clips broken (events), the largest rail roll, the overturning brackets' peak force.
    int broken = 0;
    nlohmann::json first_break = nullptr;
    for (const model::EventRecord& e : r.events)
      if (starts_with(e.element, car + "rail") && e.element.find(".fastener") != std::string::npos &&
          starts_with(e.what, "breaks")) {
        ++broken;
        if (first_break.is_null()) first_break = e.t_s;
      }
    double roll = 0, brackets = 0;
    for (const Sample& s : ss) roll = std::max(roll, s.rail_roll), brackets = std::max(brackets, s.brackets_N);
    j["rails"] = {{"fastener_clips_broken", broken},
                  {"first_clip_break_s", first_break},
                  {"max_rail_roll_deg", roll * 180 / kPi},
                  {"overturning_device_peak_N", cars_[n].brackets.empty() ? nlohmann::json(nullptr) : nlohmann::json(brackets)}};
    out.push_back(j);
  }
  return out;
}

}  // namespace quakerail::io
