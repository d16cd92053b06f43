// Inputs found by the fuzzers (fuzz/fuzz_ground_motion.cpp, scripts/fuzz.sh) that crashed a
// reader, each now rejected with a clean InputError at the right place, or read correctly.
#include <gtest/gtest.h>

#include <string>

#include "expect_input_error.hpp"
#include "quakerail/excitation/ground_motion_record.hpp"

namespace quakerail::excitation {
namespace {

using testing::expect_input_error;

const std::string kDataDir = std::string(QUAKERAIL_TEST_DATA_DIR) + "/data/";

// A line holding only a form feed: split_fields found no field and fields[0] was read out of
// bounds (UBSan: reference binding to null pointer). The file's real mistake comes later: a row
// with four fields on line 15 (the third field starts in column 5).
TEST(excitation_FuzzRegression, FormFeedLineIsBlankInCsv) {
  const std::string path = kDataDir + "fuzz_blank_formfeed_line.csv";
  expect_input_error([&] { read_csv_record(path, {AccelerationUnit::g, 0.0}); }, path, 15, 5,
                     "expected 2 columns (time [s], acceleration [g]), found 4");
}

TEST(excitation_FuzzRegression, LinesOfOnlyControlBlanksAreSkipped) {
  // Form feed, vertical tab and a lone carriage return are blanks like spaces and tabs.
  const GroundMotionRecord r =
      parse_csv_record("time,acc\n\f\n0,0\n\v\n0.01,0.5\n\r\r\n0.02,-0.5\n", "inline.csv",
                       {AccelerationUnit::m_per_s2, 0.0});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r.dt, 0.01);
  EXPECT_DOUBLE_EQ(r.acceleration[1], 0.5);
  EXPECT_DOUBLE_EQ(r.acceleration[2], -0.5);
}

// A header that claims a billion points before giving three: rejected by the count check, without
// first reserving 8 GB for them.
TEST(excitation_FuzzRegression, HugeNptsDoesNotAllocateBeforeTheCountCheck) {
  const std::string text = "PEER\nrecord\nACCELERATION TIME SERIES IN UNITS OF G\n"
                           "NPTS=  999999999, DT=   .0100 SEC\n0.1 0.2 0.3\n";
  expect_input_error([&] { parse_peer_at2(text, "huge.AT2"); }, "huge.AT2", 4, 8,
                     "NPTS = 999999999 but the file holds 3 values");
}

}  // namespace
}  // namespace quakerail::excitation
