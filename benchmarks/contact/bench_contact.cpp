// Contact micro benchmarks. Each fixture builds the S1002 / UIC60 wheelset models once; every
// iteration is one call of the measured function. Numbers and their meaning: README.md.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "quakerail/contact/wheel_contact.hpp"

namespace {

using namespace quakerail;
using namespace quakerail::contact;

std::string shared(const std::string& rel) { return std::string(QUAKERAIL_SHARED_DIR) + "/" + rel; }

// Left wheel of an S1002 / UIC60 wheelset (1435 / 1360) against its rail, loaded to ~70 kN.
struct LoadedWheel {
  ContactDevice device;
  PlacedWheel wheel;
  PlacedRail rail;
  std::shared_ptr<const ContactTarget> target;
  WheelContactModel model;
  double z_touch = 0.0;
  explicit LoadedWheel(double strip_width) {
    const WheelProfile w = read_wheel_profile(shared("reference/profiles/manchester_benchmark/MBench_S1002_v3.prw"));
    const RailProfile r = read_rail_profile(shared("reference/profiles/manchester_benchmark/MBench_UIC60_v3.prr"));
    wheel = place_wheel(w, Side::Left, WheelsetLayout{});
    rail = place_rail(r, Side::Left, TrackLayout{});
    const RigidContactSolver rigid(wheel, place_wheel(w, Side::Right, WheelsetLayout{}), rail,
                                   place_rail(r, Side::Right, TrackLayout{}));
    z_touch = rigid.solve(0.0).z + rigid.mean_nominal_radius();
    target = compile_target(device, rail_target(rail));
    WheelSpec spec;
    spec.wheel = wheel;
    spec.strip_width = strip_width;
    model = compile_wheel_contact(device, spec, {target});
  }
  TargetMotion motion(double y, double approach) const {
    TargetMotion m;
    m.X_TW.p = Vec3(0.0, wheel.y_taping + y - rail.p_TR.x(), z_touch - approach - rail.p_TR.y());
    m.V_TW.v = Vec3(0.0, 1e-3, 0.0);
    return m;
  }
};

// Contact evaluation of one loaded wheel at (nearly) rest: the ARKODE stage-to-stage case
// (the wheel moves by microns, the broad phase stays cached).
// Evaluates the wheel in pose m, moving it by +-1 um per call; counters for strips.
void run_per_wheel(benchmark::State& st, const LoadedWheel& f, TargetMotion m) {
  auto ws = make_workspace(f.model);
  auto r = make_result(f.model);
  const std::vector<double> z(f.model.bristle_state_count(), 0.0);
  evaluate_wheel(f.model, &m, z.data(), ws, r);
  const long s0 = ws.strip_evaluations, e0 = ws.evaluations;
  long i = 0;
  for (auto _ : st) {
    m.X_TW.p.y() += (++i & 1) ? 1e-6 : -1e-6;
    evaluate_wheel(f.model, &m, z.data(), ws, r);
    benchmark::DoNotOptimize(r.wrench[0].force);
  }
  st.counters["strips_in_contact"] = r.zone[0].strips_in_contact + r.zone[1].strips_in_contact;
  st.counters["strip_evals_per_call"] =
      static_cast<double>(ws.strip_evaluations - s0) / static_cast<double>(ws.evaluations - e0);
}

void BM_ContactEvalPerWheel(benchmark::State& st) {
  const LoadedWheel f(st.range(0) * 1e-3);
  run_per_wheel(st, f, f.motion(0.0, 0.1e-3));
}
BENCHMARK(BM_ContactEvalPerWheel)->Arg(1)->Arg(2)->Arg(3);

// The same with the wheel yawed by 5 mrad and rolled by 2 mrad relative to the rail (as in a
// running vehicle): the strips' fixed point needs more than one projection.
void BM_ContactEvalPerWheelYawed(benchmark::State& st) {
  const LoadedWheel f(st.range(0) * 1e-3);
  TargetMotion m = f.motion(0.0, 0.1e-3);
  m.X_TW.R = (Eigen::AngleAxisd(5e-3, Vec3::UnitZ()) * Eigen::AngleAxisd(2e-3, Vec3::UnitX())).toRotationMatrix();
  run_per_wheel(st, f, m);
}
BENCHMARK(BM_ContactEvalPerWheelYawed)->Arg(2);

// A wheelset swaying +-5 mm (10 um per call): includes the cached broad-phase re-queries.
void BM_ContactEvalSwaying(benchmark::State& st) {
  const LoadedWheel f(2e-3);
  auto ws = make_workspace(f.model);
  auto r = make_result(f.model);
  const std::vector<double> z(f.model.bristle_state_count(), 0.0);
  long i = 0;
  for (auto _ : st) {
    const double y = 5e-3 * std::sin(1e-3 * static_cast<double>(++i) * 2.0);
    const TargetMotion m = f.motion(y, 0.1e-3);
    evaluate_wheel(f.model, &m, z.data(), ws, r);
    benchmark::DoNotOptimize(r.wrench[0].force);
  }
  st.counters["queries_per_call"] = static_cast<double>(ws.broad_phase_queries) / static_cast<double>(ws.evaluations);
  st.counters["rays"] = benchmark::Counter(static_cast<double>(ws.rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ContactEvalSwaying);

// A broad-phase query on every call (the wheel jumps by more than the margin): one Embree ray per
// strip plus the full narrow-phase sweep of the candidates.
void BM_BroadPhaseQuery(benchmark::State& st) {
  const LoadedWheel f(2e-3);
  auto ws = make_workspace(f.model);
  auto r = make_result(f.model);
  const std::vector<double> z(f.model.bristle_state_count(), 0.0);
  long i = 0;
  for (auto _ : st) {
    const TargetMotion m = f.motion((++i & 1) ? 3e-3 : -3e-3, 0.1e-3);
    evaluate_wheel(f.model, &m, z.data(), ws, r);
    benchmark::DoNotOptimize(r.wrench[0].force);
  }
  st.counters["rays"] = benchmark::Counter(static_cast<double>(ws.rays), benchmark::Counter::kIsRate);
  st.counters["rays_per_query"] = static_cast<double>(ws.rays) / static_cast<double>(ws.broad_phase_queries);
}
BENCHMARK(BM_BroadPhaseQuery);

// Plain Embree: rtcIntersect1 against the same extruded rail mesh, random rays from above the
// rail head downwards (the machine's reference ray rate).
void BM_PlainEmbreeRays(benchmark::State& st) {
  const LoadedWheel f(2e-3);
  RTCDevice dev = rtcNewDevice("isa=avx2,threads=1");
  RTCScene scene = rtcNewScene(dev);
  RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  const auto& s = f.target->mesh_s;
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), 2 * s.size()));
  auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), 2 * (s.size() - 1)));
  for (std::size_t j = 0; j < s.size(); ++j) {
    const Vec2 q = f.target->profile.point(s[j]);
    for (int e = 0; e < 2; ++e) {
      v[6 * j + 3 * e] = e ? 1.0f : -1.0f;
      v[6 * j + 3 * e + 1] = static_cast<float>(q.x());
      v[6 * j + 3 * e + 2] = static_cast<float>(q.y());
    }
  }
  for (std::size_t j = 0; j + 1 < s.size(); ++j) {
    const auto a = static_cast<unsigned>(2 * j);
    const unsigned t[6] = {a, a + 2, a + 3, a, a + 3, a + 1};
    std::copy(t, t + 6, ix + 6 * j);
  }
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);
  std::mt19937 gen(1);
  std::uniform_real_distribution<float> U(-0.04f, 0.04f);
  std::vector<RTCRayHit> rays(4096);
  for (auto& rh : rays) {
    rh = RTCRayHit{};
    rh.ray.org_x = U(gen) * 10.0f;
    rh.ray.org_y = U(gen);
    rh.ray.org_z = 0.05f;
    rh.ray.dir_x = 0.1f * U(gen);
    rh.ray.dir_y = U(gen);
    rh.ray.dir_z = -1.0f;
    rh.ray.mask = 0xFFFFFFFFu;
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  std::size_t k = 0;
  long hits = 0;
  for (auto _ : st) {
    RTCRayHit& rh = rays[k++ & 4095];
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = 1.0f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  st.counters["rays"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(st.iterations());
  rtcReleaseScene(scene);
  rtcReleaseDevice(dev);
}
BENCHMARK(BM_PlainEmbreeRays);

// Contact Jacobian of one wheel against its rail (central differences: 24 target evaluations
// for pose and twist, 8 for the 4 bristle states).
void BM_ContactJacobian(benchmark::State& st) {
  const LoadedWheel f(2e-3);
  auto ws = make_workspace(f.model);
  auto r = make_result(f.model), scratch = make_result(f.model);
  auto jac = make_jacobian(f.model);
  const std::vector<double> z(f.model.bristle_state_count(), 1e-6);
  const TargetMotion m = f.motion(0.0, 0.1e-3);
  evaluate_wheel(f.model, &m, z.data(), ws, r);
  JacobianSteps steps;
  steps.central = st.range(0) != 0;
  for (auto _ : st) {
    evaluate_wheel_jacobian(f.model, &m, z.data(), ws, scratch, jac, steps);
    benchmark::DoNotOptimize(jac.wrench_pose[0](2, 2));
  }
}
BENCHMARK(BM_ContactJacobian)->Arg(1)->Arg(0);

// Rigid contact geometry of the wheelset at one lateral shift (the geometry command's unit).
void BM_RigidGeometryPerShift(benchmark::State& st) {
  const WheelProfile w = read_wheel_profile(shared("reference/profiles/manchester_benchmark/MBench_S1002_v3.prw"));
  const RailProfile r = read_rail_profile(shared("reference/profiles/manchester_benchmark/MBench_UIC60_v3.prr"));
  const RigidContactSolver solver(place_wheel(w, Side::Left, {}), place_wheel(w, Side::Right, {}),
                                  place_rail(r, Side::Left, {}), place_rail(r, Side::Right, {}));
  long i = 0;
  for (auto _ : st) {
    const auto s = solver.solve(1e-3 * static_cast<double>(++i % 7));
    benchmark::DoNotOptimize(s.roll);
  }
}
BENCHMARK(BM_RigidGeometryPerShift)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
