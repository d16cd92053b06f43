// Fuzz target: wheel/rail profile readers (src/contact/profile_io.cpp), SIMPACK (.prw/.prr) and
// two-column text (the format is chosen from the content, as for a file). The first byte picks
// what the file is read as: wheel, rail or track-side shape. An accepted profile is also turned
// into its smooth curve (make_*_profile), as read_wheel_profile/read_rail_profile do, and a
// wheel is measured, so what the checks let through must be usable downstream.
#include "fuzz_common.hpp"
#include "quakerail/contact/profile.hpp"

using namespace quakerail::contact;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 64 * 1024) return -1;
  const ProfileKind kind = data[0] % 3 == 0 ? ProfileKind::Wheel : data[0] % 3 == 1 ? ProfileKind::Rail
                                                                                    : ProfileKind::TrackSide;
  const std::string_view text = quakerail::fuzz::as_text(data + 1, size - 1);
  quakerail::fuzz::accept_or_reject([&] {
    ProfileReadOptions opt;
    opt.require_monotonic = kind != ProfileKind::TrackSide;
    const ProfilePoints pts = parse_profile_points(text, "fuzz.prof", kind, opt);
    if (kind == ProfileKind::Wheel) {
      (void)make_wheel_profile(pts);
    } else {
      (void)make_rail_profile(pts);
    }
  });
  return 0;
}
