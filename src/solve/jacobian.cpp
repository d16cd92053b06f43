// Sparse pattern from the model's connectivity and coloured finite-difference Jacobian values.
#include "quakerail/solve/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace quakerail::solve {

using model::Body;
using model::Model;
using model::Part;

static bool selected(Part part, bool implicit) {
  return part == Part::All || (part == Part::Implicit) == implicit;
}

// Bodies coupled by each selected element (its two attachments and its frame body).
static std::vector<std::set<int>> body_neighbourhoods(const Model& m, Part part) {
  std::vector<std::set<int>> nb(m.bodies.size());
  for (size_t i = 0; i < m.bodies.size(); ++i) nb[i].insert(static_cast<int>(i));
  auto couple = [&](std::initializer_list<int> bodies) {
    for (int a : bodies)
      for (int b : bodies) nb[a].insert(b);
  };
  for (const auto& e : m.spring_dampers)
    if (selected(part, e.implicit)) couple({e.a.body, e.b.body, e.frame_body});
  for (const auto& e : m.multilinear_springs)
    if (selected(part, e.implicit)) couple({e.stroke.a.body, e.stroke.b.body, e.stroke.frame_body});
  for (const auto& e : m.windowed_dampers)
    if (selected(part, e.implicit)) couple({e.stroke.a.body, e.stroke.b.body, e.stroke.frame_body});
  for (const auto& e : m.couplers)
    if (selected(part, e.implicit)) couple({e.body_1, e.body_2});
  for (const auto& c : m.wheel_contacts)
    if (selected(part, c.implicit))
      for (const auto& f : c.targets) couple({c.wheelset, f.body});
  for (const auto& c : m.part_contacts)
    if (selected(part, c.implicit)) couple({c.vehicle.body, c.track.body});
  // Prescribed bodies carry no states: drop them.
  for (auto& s : nb)
    for (auto it = s.begin(); it != s.end();)
      it = m.bodies[*it].q_offset < 0 ? s.erase(it) : std::next(it);
  return nb;
}

// State columns owned by each body: its q block, its v block, then the internal states of the
// wheel contacts it carries (the bristles move with the wheel).
static std::vector<std::vector<int>> owned_columns(const Model& m) {
  std::vector<std::vector<int>> cols(m.bodies.size());
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const Body& b = m.bodies[i];
    if (b.q_offset < 0) continue;
    for (int l = 0; l < b.ndof; ++l) cols[i].push_back(b.q_offset + l);
    for (int l = 0; l < b.ndof; ++l) cols[i].push_back(b.v_offset + l);
  }
  for (const auto& c : m.wheel_contacts)
    for (size_t l = 0; l < c.contact->bristle_state_count(); ++l) cols[c.wheelset].push_back(c.z_offset + static_cast<int>(l));
  // A spring bearing's bristles move with its body b (or a, if b carries no states).
  for (const auto& e : m.spring_dampers) {
    if (e.z_offset < 0) continue;
    const int owner = m.bodies[e.b.body].q_offset >= 0 ? e.b.body : e.a.body;
    if (m.bodies[owner].q_offset < 0) continue;
    for (int l = 0; l < 2; ++l) cols[owner].push_back(e.z_offset + l);
  }
  return cols;
}

ColouredJacobian::ColouredJacobian(const Model& m, Part part, bool reduce_wheels, bool internal_columns)
    : model_(m), part_(part), reduce_wheels_(reduce_wheels), internal_columns_(internal_columns) {
  const int n = m.n_state();
  const auto nb = body_neighbourhoods(m, part);
  const bool kinematics = selected(part, m.split.kinematics_implicit);

  // Columns of every row: q rows depend on the body's own q and v (kinematics); v rows and the
  // rows of the internal states a body owns depend on every column of its neighbourhood.
  const auto owned = owned_columns(m);
  std::vector<std::set<long>> row_cols(n);
  for (int r = 0; r < n; ++r) row_cols[r].insert(r);
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const Body& b = m.bodies[i];
    if (b.q_offset < 0) continue;
    for (int k = 0; k < b.ndof; ++k)
      if (kinematics)
        for (int l = 0; l < 2 * b.ndof; ++l) row_cols[b.q_offset + k].insert(owned[i][l]);
    for (size_t l = b.ndof; l < owned[i].size(); ++l)
      for (int j : nb[i])
        row_cols[owned[i][l]].insert(owned[j].begin(), owned[j].end());
  }
  // Part contacts own their two bristle states (not a body: a vehicle body has dozens of pairs):
  // their rows depend on both bodies' states and their own, the bodies' v rows on them.
  for (size_t k = 0; k < m.part_contacts.size(); ++k) {
    const auto& c = m.part_contacts[k];
    if (!selected(part, c.implicit)) continue;
    PairColumns pc;
    pc.index = static_cast<int>(k);
    pc.z = c.z_offset;
    for (int body : {c.vehicle.body, c.track.body}) {
      const Body& b = m.bodies[body];
      if (b.q_offset < 0) continue;
      pc.bodies.push_back(body);
      for (int l = 0; l < 2; ++l) row_cols[c.z_offset + l].insert(owned[body].begin(), owned[body].begin() + 2 * b.ndof);
      for (int d = 0; d < b.ndof; ++d)
        for (int l = 0; l < 2; ++l) row_cols[b.v_offset + d].insert(c.z_offset + l);
    }
    for (int l = 0; l < 2; ++l)
      for (int j = 0; j < 2; ++j) row_cols[c.z_offset + l].insert(c.z_offset + j);
    pairs_.push_back(pc);
  }
  relaxation_rate_.clear();
  for (const auto& c : m.part_contacts) relaxation_rate_.push_back(c.law.friction.relaxation_rate);
  pattern_.n = n;
  pattern_.row_ptr.assign(n + 1, 0);
  for (int r = 0; r < n; ++r) {
    pattern_.row_ptr[r + 1] = pattern_.row_ptr[r] + static_cast<long>(row_cols[r].size());
    pattern_.col.insert(pattern_.col.end(), row_cols[r].begin(), row_cols[r].end());
  }
  column_entries_.assign(n, {});
  entry_row_.assign(pattern_.nnz(), 0);
  for (int r = 0; r < n; ++r)
    for (long p = pattern_.row_ptr[r]; p < pattern_.row_ptr[r + 1]; ++p) {
      column_entries_[pattern_.col[p]].push_back(p);
      entry_row_[p] = r;
    }

  // Distance-2 greedy colouring of the bodies: two bodies may share a colour only if no row
  // depends on both, i.e. their neighbourhoods are disjoint.
  std::vector<int> colour(m.bodies.size(), -1);
  int n_body_colours = 0;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    if (m.bodies[i].q_offset < 0) continue;
    std::set<int> taken;
    for (int a : nb[i])
      for (int b : nb[a])
        if (colour[b] >= 0) taken.insert(colour[b]);
    int c = 0;
    while (taken.count(c)) ++c;
    colour[i] = c;
    n_body_colours = std::max(n_body_colours, c + 1);
  }
  size_t max_owned = 0;
  for (const auto& o : owned) max_owned = std::max(max_owned, o.size());
  for (int c = 0; c < n_body_colours; ++c) {
    for (size_t l = 0; l < max_owned; ++l) {
      std::vector<int> cols;
      for (size_t i = 0; i < m.bodies.size(); ++i)
        if (colour[i] == c && l < owned[i].size() && (internal_columns || owned[i][l] < m.nq + m.nv))
          cols.push_back(owned[i][l]);
      if (!cols.empty()) colour_columns_.push_back(cols);
    }
  }
  y_work_.assign(n, 0.0);
  f_work_.assign(n, 0.0);
  column_body_.assign(n, -1);
  for (size_t i = 0; i < owned.size(); ++i)
    for (int j : owned[i]) column_body_[j] = static_cast<int>(i);
  body_neighbours_.resize(m.bodies.size());
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    body_neighbours_[i].assign(nb[i].begin(), nb[i].end());
    n_blocks_ = std::max(n_blocks_, m.bodies[i].block + 1);
  }
  state_block_.assign(n, 0);
  for (int j = 0; j < n; ++j)
    if (column_body_[j] >= 0) state_block_[j] = m.bodies[column_body_[j]].block;
  for (const auto& c : m.part_contacts)
    for (int l = 0; l < 2; ++l) state_block_[c.z_offset + l] = m.bodies[c.vehicle.body].block;
  full_ = std::make_unique<Plan>(build_plan(std::vector<char>(m.bodies.size(), 1)));
  long n_sel = 0;
  for (const auto& c : m.wheel_contacts) n_sel += selected(part_, c.implicit);
  wheel_evaluations_full_ = n_sel * (n_colours() + 1);
}

ColouredJacobian::Plan ColouredJacobian::build_plan(const std::vector<char>& body_refreshed) const {
  const Model& m = model_;
  Plan plan;
  const int n_groups = n_colours();
  plan.columns.resize(n_groups);
  for (int g = 0; g < n_groups; ++g)
    for (int j : colour_columns_[g])
      if (column_body_[j] >= 0 && body_refreshed[column_body_[j]]) plan.columns[g].push_back(j);
  for (const auto& pc : pairs_) {
    bool refreshed = false;
    for (int b : pc.bodies) refreshed = refreshed || body_refreshed[b];
    plan.pair_refreshed.push_back(refreshed);
  }
  // Only for the implicit part: the reduced model moves untouched wheels out of it.
  plan.group_reduced.assign(n_groups, -1);
  std::vector<int> selected_wheels;
  for (size_t k = 0; k < m.wheel_contacts.size(); ++k)
    if (selected(part_, m.wheel_contacts[k].implicit)) selected_wheels.push_back(static_cast<int>(k));
  const long n_sel = static_cast<long>(selected_wheels.size());
  long n_active_groups = 0;
  for (const auto& cols : plan.columns) n_active_groups += !cols.empty();
  plan.wheel_evaluations = n_sel * (n_active_groups + 1);
  if (!reduce_wheels_ || part_ != Part::Implicit || n_sel == 0) return plan;
  // Columns whose perturbation changes the inputs of each wheel: the states of its wheelset and
  // of its target bodies, and its own bristle states.
  const int n = pattern_.n;
  std::vector<std::vector<char>> touches(m.wheel_contacts.size(), std::vector<char>(n, 0));
  for (int k : selected_wheels) {
    const auto& c = m.wheel_contacts[k];
    auto mark_body = [&](int body) {
      const Body& b = m.bodies[body];
      if (b.q_offset < 0) return;
      for (int l = 0; l < b.ndof; ++l) touches[k][b.q_offset + l] = touches[k][b.v_offset + l] = 1;
    };
    mark_body(c.wheelset);
    for (const auto& f : c.targets) mark_body(f.body);
    for (size_t l = 0; l < c.contact->bristle_state_count(); ++l) touches[k][c.z_offset + l] = 1;
  }
  // Other elements of the implicit part are left out too when none of their bodies is
  // perturbed by any group sharing the reduced model (they cost ~14 % of an RHS on the single
  // car: 150 rail fasteners).
  std::vector<int> body_of_column(n, -1);
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const Body& b = m.bodies[i];
    if (b.q_offset < 0) continue;
    for (int l = 0; l < b.ndof; ++l) body_of_column[b.q_offset + l] = body_of_column[b.v_offset + l] = static_cast<int>(i);
  }
  // The bearing (bristle) columns of broken spring-dampers: their spring must stay in a reduced
  // evaluation that perturbs them, whether or not one of its bodies moves.
  std::vector<int> bearing_of_column(n, -1);
  for (size_t e = 0; e < m.spring_dampers.size(); ++e)
    if (m.spring_dampers[e].z_offset >= 0)
      for (int l = 0; l < 2; ++l) bearing_of_column[m.spring_dampers[e].z_offset + l] = static_cast<int>(e);
  // One per distinct set of touched wheels, shared by the groups that touch that set.
  struct WheelSet {
    std::vector<char> wheels;     // the touched wheels
    std::vector<char> perturbed;  // bodies perturbed by one of its groups
    std::vector<char> owners;     // bodies owning a perturbed column (bristles too)
    std::vector<char> bearings;   // spring-dampers whose bearing columns it perturbs
  };
  std::vector<WheelSet> sets;
  plan.wheel_evaluations = n_sel;  // f0
  for (int g = 0; g < n_groups; ++g) {
    if (plan.columns[g].empty()) continue;
    std::vector<char> set(m.wheel_contacts.size(), 0);
    long count = 0;
    for (int k : selected_wheels)
      for (int j : plan.columns[g])
        if (touches[k][j]) {
          set[k] = 1;
          ++count;
          break;
        }
    if (count == n_sel) {
      plan.wheel_evaluations += n_sel;
      continue;
    }
    const auto it = std::find_if(sets.begin(), sets.end(), [&](const WheelSet& s) { return s.wheels == set; });
    if (it != sets.end()) {
      plan.group_reduced[g] = static_cast<int>(it - sets.begin());
    } else {
      plan.group_reduced[g] = static_cast<int>(sets.size());
      sets.push_back({set, std::vector<char>(m.bodies.size(), 0), std::vector<char>(m.bodies.size(), 0),
                      std::vector<char>(m.spring_dampers.size(), 0)});
      plan.wheel_evaluations += count;  // the reduced base evaluation
    }
    WheelSet& wheel_set = sets[plan.group_reduced[g]];
    for (int j : plan.columns[g]) {
      if (body_of_column[j] >= 0) wheel_set.perturbed[body_of_column[j]] = 1;
      if (column_body_[j] >= 0) wheel_set.owners[column_body_[j]] = 1;
      if (bearing_of_column[j] >= 0) wheel_set.bearings[bearing_of_column[j]] = 1;
    }
    plan.wheel_evaluations += count;
  }
  for (const WheelSet& wheel_set : sets) {
    const auto& set = wheel_set.wheels;
    const auto& pb = wheel_set.perturbed;
    auto touched = [&](std::initializer_list<int> bodies) {
      for (int b : bodies)
        if (pb[b]) return true;
      return false;
    };
    // Kept elements: those with a perturbed body (and the wheels of the set). Bodies evaluated:
    // the owners of the perturbed columns and their neighbours (the rows read) and every body a
    // kept element reads; the train's other cars are skipped.
    std::vector<char> body_kept(m.bodies.size(), 0);
    for (size_t b = 0; b < m.bodies.size(); ++b)
      if (wheel_set.owners[b])
        for (int nb : body_neighbours_[b]) body_kept[nb] = 1;
    Reduced r;
    model::ElementMask& k = r.mask;
    auto keep_if = [&](std::vector<int>& list, size_t e, bool kept, std::initializer_list<int> bodies) {
      if (!kept) return;
      list.push_back(static_cast<int>(e));
      for (int b : bodies) body_kept[b] = 1;
    };
    for (size_t e = 0; e < m.wheel_contacts.size(); ++e) {
      const auto& c = m.wheel_contacts[e];
      keep_if(k.wheel_contacts, e, set[e] != 0, {c.wheelset});
      if (set[e])
        for (const auto& f : c.targets) body_kept[f.body] = 1;
    }
    for (size_t e = 0; e < m.spring_dampers.size(); ++e) {
      const auto& sd = m.spring_dampers[e];
      const bool kept = touched({sd.a.body, sd.b.body, sd.frame_body}) || wheel_set.bearings[e] != 0;
      keep_if(k.spring_dampers, e, kept, {sd.a.body, sd.b.body, sd.frame_body});
    }
    for (size_t e = 0; e < m.multilinear_springs.size(); ++e) {
      const auto& st = m.multilinear_springs[e].stroke;
      keep_if(k.multilinear_springs, e, touched({st.a.body, st.b.body, st.frame_body}), {st.a.body, st.b.body, st.frame_body});
    }
    for (size_t e = 0; e < m.windowed_dampers.size(); ++e) {
      const auto& st = m.windowed_dampers[e].stroke;
      keep_if(k.windowed_dampers, e, touched({st.a.body, st.b.body, st.frame_body}), {st.a.body, st.b.body, st.frame_body});
    }
    for (size_t e = 0; e < m.couplers.size(); ++e) {
      const auto& c = m.couplers[e];
      keep_if(k.couplers, e, touched({c.body_1, c.body_2}), {c.body_1, c.body_2});
    }
    std::vector<char> pair_kept(m.part_body_pairs.size(), 0);
    for (size_t e = 0; e < m.part_body_pairs.size(); ++e) {
      const auto& bp = m.part_body_pairs[e];
      pair_kept[e] = touched({bp[0], bp[1]});
      keep_if(k.part_body_pairs, e, pair_kept[e] != 0, {bp[0], bp[1]});
    }
    for (size_t e = 0; e < m.part_contacts.size(); ++e)
      if (pair_kept[m.part_contacts[e].body_pair]) k.part_contacts.push_back(static_cast<int>(e));
    for (size_t b = 0; b < m.bodies.size(); ++b)
      if (body_kept[b]) k.bodies.push_back(static_cast<int>(b));
    r.f_base.assign(n, 0.0);
    plan.reduced.push_back(std::move(r));
  }
  plan.base_done.assign(plan.reduced.size(), 0);
  return plan;
}

bool ColouredJacobian::evaluate(OdeSystem& sys, double t, const double* y, const double* f0,
                                double* values) {
  return run_plan(*full_, sys, t, y, f0, values);
}

bool ColouredJacobian::evaluate_blocks(OdeSystem& sys, double t, const double* y, const double* f0,
                                       double* values, const std::vector<char>& refresh) {
  // One plan per block (built at its first refresh): the block's bodies and those joined to them.
  // Blocks are refreshed one after the other; a body joined to two of them is refreshed twice, to
  // the same values.
  const Model& m = model_;
  block_plans_.resize(n_blocks_);
  bool finite = true;
  long wheel_evaluations = 0;
  for (int blk = 0; blk < n_blocks_; ++blk) {
    if (!refresh[blk]) continue;
    if (!block_plans_[blk]) {
      std::vector<char> body_refreshed(m.bodies.size(), 0);
      for (size_t i = 0; i < m.bodies.size(); ++i)
        if (m.bodies[i].block == blk)
          for (int b : body_neighbours_[i]) body_refreshed[b] = 1;
      block_plans_[blk] = std::make_unique<Plan>(build_plan(body_refreshed));
    }
    finite = run_plan(*block_plans_[blk], sys, t, y, f0, values) && finite;
    wheel_evaluations += block_plans_[blk]->wheel_evaluations;
  }
  last_wheel_evaluations_ = wheel_evaluations;
  return finite;
}

bool ColouredJacobian::run_plan(Plan& plan, OdeSystem& sys, double t, const double* y, const double* f0,
                                double* values) {
  last_wheel_evaluations_ = plan.wheel_evaluations;
  const int n = pattern_.n;
  std::copy(y, y + n, y_work_.begin());
  const double sqrt_eps = std::sqrt(std::numeric_limits<double>::epsilon());
  bool finite = true;
  std::fill(plan.base_done.begin(), plan.base_done.end(), 0);
  for (size_t g = 0; g < plan.columns.size(); ++g) {
    const auto& cols = plan.columns[g];
    if (cols.empty()) continue;
    // The group's reference: the full RHS at y (f0), or its reduced model's RHS at y.
    const double* base = f0;
    const model::ElementMask* mask = nullptr;
    const int ri = plan.group_reduced[g];
    if (ri >= 0) {
      Reduced& r = plan.reduced[ri];
      mask = &r.mask;
      if (!plan.base_done[ri]) {
        finite = sys.rhs_masked(*mask, part_, t, y, r.f_base.data()) && finite;
        plan.base_done[ri] = 1;
      }
      base = r.f_base.data();
    }
    // Perturb every column of the group at once, evaluate, and scatter the differences.
    for (int j : cols) y_work_[j] = y[j] + sqrt_eps * std::max(std::abs(y[j]), 1.0);
    finite = (mask ? sys.rhs_masked(*mask, part_, t, y_work_.data(), f_work_.data())
                      : sys.rhs(part_, t, y_work_.data(), f_work_.data())) && finite;
    for (int j : cols) {
      const double h = y_work_[j] - y[j];
      for (long p : column_entries_[j]) {
        const long r = entry_row_[p];
        values[p] = (f_work_[r] - base[r]) / h;
      }
      y_work_[j] = y[j];
    }
  }
  return evaluate_part_pairs(plan, sys, t, y, f0, values) && finite;
}

bool ColouredJacobian::evaluate_part_pairs(const Plan& plan, OdeSystem& sys, double t, const double* y,
                                           const double* f0, double* values) {
  if (pairs_.empty() || !internal_columns_) return true;
  // Which pairs touch at y: inactive ones have the closed-form column of a relaxing bristle
  // (dz/dt = -beta z, no force); active ones are differenced, pairs without a common body together.
  bool finite = sys.rhs(part_, t, y, f_work_.data());
  const auto& results = sys.workspace().pc_result;
  active_groups_.clear();
  std::vector<int>* group = nullptr;
  for (size_t p = 0; p < pairs_.size(); ++p) {
    const PairColumns& pc = pairs_[p];
    if (!plan.pair_refreshed[p]) continue;
    if (results[pc.index].points_in_contact > 0) {
      group = nullptr;
      for (auto& g : active_groups_) {
        bool shares = false;
        for (int q : g)
          for (int a : pairs_[q].bodies)
            for (int b : pc.bodies) shares = shares || a == b;
        if (!shares) {
          group = &g;
          break;
        }
      }
      if (!group) group = &active_groups_.emplace_back();
      group->push_back(static_cast<int>(p));
      continue;
    }
    for (int l = 0; l < 2; ++l)
      for (long e : column_entries_[pc.z + l])
        values[e] = entry_row_[e] == pc.z + l ? -relaxation_rate_[pc.index] : 0.0;
  }
  const double sqrt_eps = std::sqrt(std::numeric_limits<double>::epsilon());
  for (const auto& g : active_groups_)
    for (int l = 0; l < 2; ++l) {
      for (int p : g) {
        const int j = pairs_[p].z + l;
        y_work_[j] = y[j] + sqrt_eps * std::max(std::abs(y[j]), 1e-6);
      }
      finite = sys.rhs(part_, t, y_work_.data(), f_work_.data()) && finite;
      for (int p : g) {
        const int j = pairs_[p].z + l;
        const double h = y_work_[j] - y[j];
        for (long e : column_entries_[j]) values[e] = (f_work_[entry_row_[e]] - f0[entry_row_[e]]) / h;
        y_work_[j] = y[j];
      }
    }
  return finite;
}

}  // namespace quakerail::solve

namespace quakerail::solve {

void ColouredJacobian::mode_signatures(const model::Modes& modes, const model::Workspace& ws,
                                       std::vector<std::uint64_t>& out) const {
  const Model& m = model_;
  out.assign(n_blocks_, 1469598103934665603ull);  // FNV-1a offset basis
  auto mix = [&](int body, std::uint64_t value) {
    std::uint64_t& h = out[m.bodies[body].block];
    h = (h ^ (value + 1)) * 1099511628211ull;
  };
  auto mix2 = [&](int a, int b, std::uint64_t value) {
    mix(a, value);
    if (m.bodies[b].block != m.bodies[a].block) mix(b, value);
  };
  // (Springs whose breakpoints are not located keep their segment out of the modes.)
  for (size_t i = 0; m.locate_spring_breakpoints && i < m.multilinear_springs.size(); ++i)
    mix2(m.multilinear_springs[i].stroke.a.body, m.multilinear_springs[i].stroke.b.body, modes.ml_segment[i]);
  for (size_t i = 0; i < m.windowed_dampers.size(); ++i)
    mix2(m.windowed_dampers[i].stroke.a.body, m.windowed_dampers[i].stroke.b.body, modes.wd_active[i]);
  for (size_t i = 0; i < m.couplers.size(); ++i)
    mix2(m.couplers[i].body_1, m.couplers[i].body_2, 16u * modes.cp_segment[2 * i] + modes.cp_segment[2 * i + 1]);
  for (size_t i = 0; i < m.spring_dampers.size(); ++i)
    if (m.spring_dampers[i].breakable()) mix2(m.spring_dampers[i].a.body, m.spring_dampers[i].b.body, modes.sd_broken[i]);
  for (size_t i = 0; i < m.deck_sdofs.size(); ++i) mix(m.deck_sdofs[i].body, static_cast<std::uint64_t>(modes.hy_state[i].branch));
  // Contacts: per zone whether it touches, is in flange contact, slides.
  for (size_t k = 0; k < m.wheel_contacts.size(); ++k)
    for (const auto& z : ws.wc_result[k].zone)
      mix(m.wheel_contacts[k].wheelset, (z.strips_in_contact > 0) + 2u * z.flange_contact + 4u * (z.sliding > 0));
  for (size_t k = 0; k < m.part_contacts.size(); ++k)
    if (ws.pc_result[k].points_in_contact > 0) mix2(m.part_contacts[k].vehicle.body, m.part_contacts[k].track.body, k);
}

}  // namespace quakerail::solve
