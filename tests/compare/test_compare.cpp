// The scheme comparison: CSV columns, errors falling as tolerances tighten, deterministic runs.
#include <gtest/gtest.h>

#include <fstream>

#include "quakerail/compare/compare.hpp"

using namespace quakerail;

namespace {

io::Case short_case() {
  return io::load_case(std::string(QUAKERAIL_SOURCE_DIR) + "/cases/two_body_stopper_damper.yaml", {"time.end_s=2.0"});
}

}  // namespace

TEST(Compare, WritesTheWorkPrecisionColumns) {
  compare::CompareOptions opt;
  opt.schemes = {solve::Scheme::Imex, solve::Scheme::CentralDifference};
  opt.levels = 2;
  const auto rows = compare::run_comparison(short_case(), opt);
  ASSERT_EQ(rows.size(), 4u);
  const std::string path = testing::TempDir() + "/work_precision.csv";
  compare::write_work_precision_csv(path, rows);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "scheme,setting,wall_time_s,rhs_evals,steps,err_rel_lateral_mm,err_carbody_roll_rad,derailed,"
            "derailment_time_s,derailment_time_error_s");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 4);
}

TEST(Compare, ErrorsFallAsTolerancesTighten) {
  compare::CompareOptions opt;
  opt.schemes = {solve::Scheme::Imex, solve::Scheme::Erk};
  opt.levels = 3;
  const auto rows = compare::run_comparison(short_case(), opt);
  for (size_t s = 0; s < 2; ++s) {
    const auto& loose = rows[3 * s];
    const auto& tight = rows[3 * s + 2];
    EXPECT_TRUE(loose.ok && tight.ok);
    EXPECT_GT(loose.err_rel_lateral_mm, 0.0) << loose.scheme;
    EXPECT_LT(tight.err_rel_lateral_mm, 0.1 * loose.err_rel_lateral_mm) << tight.scheme;
    EXPECT_LT(tight.err_carbody_roll_rad, 0.1 * loose.err_carbody_roll_rad) << tight.scheme;
  }
}

TEST(Compare, ReferenceAndRunsAreDeterministic) {
  compare::CompareOptions opt;
  opt.schemes = {solve::Scheme::Imex};
  opt.levels = 1;
  const auto a = compare::run_comparison(short_case(), opt);
  const auto b = compare::run_comparison(short_case(), opt);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0].err_rel_lateral_mm, b[0].err_rel_lateral_mm);
  EXPECT_EQ(a[0].err_carbody_roll_rad, b[0].err_carbody_roll_rad);
  EXPECT_EQ(a[0].steps, b[0].steps);
  EXPECT_EQ(a[0].rhs_evals, b[0].rhs_evals);
}

TEST(Compare, ParsesSchemeVariants) {
  const auto v = compare::parse_variant("imex:imex_table=ARK548L2SA:split.kinematics=explicit");
  EXPECT_EQ(v.scheme, solve::Scheme::Imex);
  EXPECT_EQ(v.label, "imex:imex_table=ARK548L2SA:split.kinematics=explicit");
  ASSERT_EQ(v.solver_sets.size(), 2u);
  EXPECT_EQ(v.solver_sets[0], "solver.imex_table=ARK548L2SA");
  EXPECT_EQ(v.solver_sets[1], "solver.split.kinematics=explicit");
  EXPECT_TRUE(compare::parse_variant("cd").solver_sets.empty());
  EXPECT_THROW(compare::parse_variant("imex:ARK548L2SA"), std::invalid_argument);
  EXPECT_THROW(compare::parse_variant("rk4"), std::invalid_argument);
}

TEST(Compare, VariantsRunWithTheirOwnSolverBlock) {
  // The same scheme with another ARK table: a different method, so other step counts, and both
  // converge to the same reference.
  const io::Case base = short_case();
  const auto v548 = compare::parse_variant("imex:imex_table=ARK548L2SA");
  const io::Case c548 = io::load_case(std::string(QUAKERAIL_SOURCE_DIR) + "/cases/two_body_stopper_damper.yaml",
                                      {"time.end_s=2.0", v548.solver_sets[0]});
  EXPECT_EQ(c548.solver.imex_table, "ARK548L2SA");
  compare::CompareOptions opt;
  opt.levels = 2;
  const auto rows = compare::run_comparison(base, {compare::parse_variant("imex"), v548}, {&base, &c548}, opt);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].scheme, "imex:imex_table=ARK548L2SA");
  EXPECT_NE(rows[1].steps, rows[3].steps);
  for (const auto& r : rows) EXPECT_TRUE(r.ok) << r.scheme << " " << r.setting;
  EXPECT_LT(rows[3].err_rel_lateral_mm, 0.1 * rows[2].err_rel_lateral_mm);
}
