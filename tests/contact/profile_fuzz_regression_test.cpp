// Inputs found by the fuzzer (fuzz/fuzz_profile.cpp, scripts/fuzz.sh) that crashed the profile
// readers or what is built from them, each now rejected with an InputError at file:line.
#include <gtest/gtest.h>

#include <string>

#include "quakerail/common/error.hpp"
#include "quakerail/contact/profile.hpp"
#include "test_paths.hpp"

namespace quakerail::contact {
namespace {

using testing::data_path;

// The first issue of the InputError thrown by f(); fails the test if none is thrown.
template <class F>
InputIssue first_issue(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    if (!e.issues().empty()) return e.issues().front();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

// A point at y = -2.1e25 mm: the chord-length parameter of the smooth curve lost the short
// segments to rounding and ProfileCurve::hermite threw std::invalid_argument ("parameters not
// increasing"), which escaped the loader as an internal error. Now the coordinate is refused.
TEST(ProfileFuzzRegression, HugeCoordinateIsRejectedWithItsLine) {
  const std::string path = data_path("fuzz_huge_coordinate.dat");
  const InputIssue i = first_issue([&] { read_rail_profile(path); });
  EXPECT_EQ(i.where.file, path);
  EXPECT_EQ(i.where.line, 5);
  EXPECT_NE(i.message.find("outside +-2000 mm"), std::string::npos) << i.message;
  EXPECT_NE(i.message.find("check the unit"), std::string::npos) << i.message;
}

TEST(ProfileFuzzRegression, CoordinateLimitIsTwoMetres) {
  // 1999 mm is a (strange but) usable point; 2001 mm is not.
  const std::string ok = "-10 0\n0 1\n10 0\n1999 -5\n";
  EXPECT_NO_THROW(make_rail_profile(parse_profile_points(ok, "ok.dat", ProfileKind::Rail)));
  const InputIssue i = first_issue(
      [] { parse_profile_points("-10 0\n0 1\n10 0\n2001 -5\n", "far.dat", ProfileKind::Rail); });
  EXPECT_EQ(i.where.line, 4);
  EXPECT_NE(i.message.find("(2001, -5) mm"), std::string::npos) << i.message;
}

TEST(ProfileFuzzRegression, SimpackShiftOutOfRangeIsRejected) {
  // A SIMPACK shift of 1e300 mm (finite) overflows nothing but puts every point far away.
  const std::string text = "header.begin\n type = 0\nheader.end\nspline.begin\n shift.y = 1e300\n"
                           " point.begin\n-10 0\n0 -1\n10 0\n20 5\n point.end\nspline.end\n";
  const InputIssue i = first_issue([&] { parse_profile_points(text, "far.prr", ProfileKind::Rail); });
  EXPECT_EQ(i.where.line, 7);
  EXPECT_NE(i.message.find("outside +-2000 mm"), std::string::npos) << i.message;
}

TEST(ProfileFuzzRegression, ExactDuplicatesAreDroppedEvenWithoutMinimumDistance) {
  // With min_point_distance 0 an exact duplicate used to reach ProfileCurve::interpolate
  // ("coincident points", std::invalid_argument).
  ProfileReadOptions opt;
  opt.min_point_distance = 0.0;
  const ProfilePoints p =
      parse_profile_points("-10 0\n0 1\n0 1\n10 0\n20 -5\n", "dup.dat", ProfileKind::Rail, opt);
  ASSERT_EQ(p.points.size(), 4u);
  EXPECT_NO_THROW(make_rail_profile(p));
}

}  // namespace
}  // namespace quakerail::contact
