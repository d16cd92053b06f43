// The implicit-part Jacobian J = d f_implicit / dy on a fixed sparse CSR pattern.
//
// The pattern follows the model's connectivity: the rows of body i depend on the states of i and
// of every body joined to i by an implicit element (and of that element's frame body); internal
// states depend on themselves. Every diagonal entry is present (explicit zeros), so ARKODE can
// form I - gamma J in place. Values come from finite differences with column colouring: columns
// that never share a row are perturbed together, so one Jacobian costs n_colours RHS evaluations.
#pragma once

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
  long wheel_evaluations() const { return wheel_evaluations_; }
  long wheel_evaluations_full() const { return wheel_evaluations_full_; }
  /// Fills values (CSR order) with d f_part / dy at (t, y); f0 = f_part(t, y). Returns false if
  /// an evaluation was not finite.
  bool evaluate(OdeSystem& sys, double t, const double* y, const double* f0, double* values);

 private:
  void build_reduced(const model::Model& model, bool reduce_wheels);
  bool evaluate_part_pairs(OdeSystem& sys, double t, const double* y, const double* f0, double* values);
  model::Part part_;
  bool internal_columns_ = true;
  SparsePattern pattern_;
  std::vector<std::vector<int>> colour_columns_;   // columns perturbed together
  std::vector<std::vector<long>> column_entries_;  // CSR positions of each column's entries
  std::vector<long> entry_row_;                    // row of each CSR entry
  std::vector<double> y_work_, f_work_;

  // Wheel contacts dominate the RHS. A group whose perturbed columns touch only some wheels is
  // evaluated on a reduced copy of the model in which the untouched wheels are left out of the
  // part; the difference is taken against the same reduced model at y (exact: an element whose
  // inputs are unperturbed contributes nothing to the difference, and the rows are affine in the
  // forces of unperturbed bodies). One reduced model per distinct set of touched wheels.
  struct Reduced {
    std::unique_ptr<model::Model> model;
    std::vector<double> f_base;  // reduced RHS at the unperturbed state
  };
  std::vector<Reduced> reduced_;
  std::vector<int> group_reduced_;       // per group: index into reduced_, -1 = full model
  std::vector<char> base_done_;          // per reduced model: f_base filled for this evaluation
  long wheel_evaluations_ = 0, wheel_evaluations_full_ = 0;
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
