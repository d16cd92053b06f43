// The implicit-part Jacobian J = d f_implicit / dy on a fixed sparse CSR pattern.
//
// The pattern follows the model's connectivity: the rows of body i depend on the states of i and
// of every body joined to i by an implicit element (and of that element's frame body); internal
// states depend on themselves. Every diagonal entry is present (explicit zeros), so ARKODE can
// form I - gamma J in place. Values come from finite differences with column colouring: columns
// that never share a row are perturbed together, so one Jacobian costs n_colours RHS evaluations.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "quakerail/solve/integrator.hpp"

namespace quakerail::solve {

struct SparsePattern {
  int n = 0;
  std::vector<long> row_ptr;   // CSR, size n + 1
  std::vector<long> col;       // column of each entry, rows sorted
  long nnz() const { return static_cast<long>(col.size()); }
};

class ColouredJacobian {
 public:
  /// reduce_wheels: evaluate each column group only with the wheel contacts its columns touch
  /// (same values up to rounding; off = every group evaluates the whole part).
  /// internal_columns = false: leave the internal-state (bristle) columns out of the column
  /// groups; their entries (still in the pattern) are not written. For callers that read only
  /// the q and v columns (the central difference's stable step).
  ColouredJacobian(const model::Model& model, model::Part part, bool reduce_wheels = true,
                   bool internal_columns = true);
  const SparsePattern& pattern() const { return pattern_; }
  int n_colours() const { return static_cast<int>(colour_columns_.size()); }
  /// Wheel-contact evaluations one Jacobian costs (sum over the column groups and the reduced
  /// base evaluations), and what it would cost evaluating every wheel for every group.
  long wheel_evaluations() const { return full_->wheel_evaluations; }
  long wheel_evaluations_full() const { return wheel_evaluations_full_; }
  /// The same for the last evaluate or evaluate_blocks call.
  long last_wheel_evaluations() const { return last_wheel_evaluations_; }
  /// Fills values (CSR order) with d f_part / dy at (t, y); f0 = f_part(t, y). Returns false if
  /// an evaluation was not finite.
  bool evaluate(OdeSystem& sys, double t, const double* y, const double* f0, double* values);

  /// Blocks (Body::block: the cars of a train) and a partial refresh. evaluate_blocks rewrites the
  /// columns of the bodies of every block with refresh[block] != 0 and of the bodies joined to them
  /// (their entries then equal a full evaluation's); the other columns keep their values. Costs
  /// about the sum of the refreshed blocks' shares of a full evaluation.
  int n_blocks() const { return n_blocks_; }
  const std::vector<int>& state_blocks() const { return state_block_; }  // block of each state
  bool evaluate_blocks(OdeSystem& sys, double t, const double* y, const double* f0, double* values,
                       const std::vector<char>& refresh);
  /// One hash per block of its discrete state: element modes, and for its contacts which zones
  /// touch, are in flange contact or slide (from the workspace of the last RHS evaluation).
  void mode_signatures(const model::Modes& modes, const model::Workspace& ws, std::vector<std::uint64_t>& out) const;

 private:
  struct Plan;
  Plan build_plan(const std::vector<char>& body_refreshed) const;
  bool run_plan(Plan& plan, OdeSystem& sys, double t, const double* y, const double* f0, double* values);
  bool evaluate_part_pairs(const Plan& plan, OdeSystem& sys, double t, const double* y, const double* f0,
                           double* values);
  const model::Model& model_;
  model::Part part_;
  bool reduce_wheels_ = true;
  bool internal_columns_ = true;
  SparsePattern pattern_;
  std::vector<std::vector<int>> colour_columns_;   // columns perturbed together
  std::vector<std::vector<long>> column_entries_;  // CSR positions of each column's entries
  std::vector<long> entry_row_;                    // row of each CSR entry
  std::vector<int> column_body_;                   // body owning each column (-1: a part pair's)
  std::vector<std::vector<int>> body_neighbours_;  // bodies joined to each body (incl. itself)
  int n_blocks_ = 1;
  std::vector<int> state_block_;
  std::vector<double> y_work_, f_work_;

  // Wheel contacts dominate the RHS. A group whose perturbed columns touch only some wheels is
  // evaluated with a mask that skips the untouched wheels, and the springs, stops, couplers and
  // part-contact body pairs none of the groups sharing the mask perturbs; the difference is taken
  // against the same reduced evaluation at y (exact: an element whose inputs are unperturbed
  // contributes nothing to the difference, and the rows are affine in the forces of unperturbed
  // bodies). One mask per distinct set of touched wheels.
  struct Reduced {
    model::ElementMask mask;     // the elements the group's columns touch
    std::vector<double> f_base;  // reduced RHS at the unperturbed state
  };
  // What one evaluation perturbs: per colour group the columns (all, or those of refreshed
  // bodies), its reduced model, and which part pairs are differenced.
  struct Plan {
    std::vector<std::vector<int>> columns;  // per group
    std::vector<int> group_reduced;         // per group: index into reduced, -1 = full model
    std::vector<Reduced> reduced;
    std::vector<char> base_done;            // per reduced model: f_base filled for this evaluation
    std::vector<char> pair_refreshed;       // per entry of pairs_
    long wheel_evaluations = 0;
  };
  std::unique_ptr<Plan> full_;
  std::vector<std::unique_ptr<Plan>> block_plans_;  // per block, built at its first refresh
  long wheel_evaluations_full_ = 0, last_wheel_evaluations_ = 0;
  // Part contacts of the part: their bristle columns are grouped at each evaluation, only the
  // pairs in contact differenced (the others have a closed-form column).
  struct PairColumns {
    int index = 0;            // into Model::part_contacts
    int z = 0;                // first bristle state
    std::vector<int> bodies;  // dynamic bodies of the pair
  };
  std::vector<PairColumns> pairs_;
  std::vector<double> relaxation_rate_;         // per part contact [1/s]
  std::vector<std::vector<int>> active_groups_;  // scratch
};

}  // namespace quakerail::solve
