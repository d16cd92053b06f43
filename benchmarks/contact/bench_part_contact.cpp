// Part-contact micro benchmarks: one pair's evaluation in contact (a box resting on a slab, the
// candidates all evaluated), an idle pair (far, cached), and a re-query, per call.
#include <benchmark/benchmark.h>

#include "quakerail/contact/part_contact.hpp"

using namespace quakerail;
using namespace quakerail::contact;

namespace {

struct Scene {
  std::shared_ptr<const TrackPart> slab;
  VehiclePart box = box_part("axle_box", "steel", Vec3::Zero(), Vec3(0.2, 0.12, 0.15), 0.05);
  PartLaw law;
  Scene() {
    TrackPartSpec s;
    s.name = "slab";
    s.section = rectangle_section(-1.17, 1.17, -0.16, 0);
    s.from_m = -14.5;
    s.to_m = 14.5;
    slab = compile_track_part(s);
  }
};

// Box resting on the slab, 0.05 mm deep: every bottom-face point in contact.
void BM_PartPairInContact(benchmark::State& state) {
  Scene sc;
  PartPairWorkspace ws = make_part_workspace(sc.box);
  PartPairResult res;
  TargetMotion m;
  m.X_TW.p = Vec3(0, 0, 0.15 - 5e-5);
  const double z[2] = {0, 0};
  for (auto _ : state) {
    evaluate_part_pair(sc.box, *sc.slab, sc.law, {}, m, z, ws, res);
    benchmark::DoNotOptimize(res.normal_force);
  }
  state.counters["points_in_contact"] = res.points_in_contact;
  state.counters["candidates"] = ws.candidate_count;
  state.counters["ns_per_candidate"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * ws.candidate_count,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PartPairInContact);

// The box 0.2 m above the slab: after the first query the pair only compares poses.
void BM_PartPairIdle(benchmark::State& state) {
  Scene sc;
  PartPairWorkspace ws = make_part_workspace(sc.box);
  PartPairResult res;
  TargetMotion m;
  m.X_TW.p = Vec3(0, 0, 0.35);
  const double z[2] = {0, 0};
  for (auto _ : state) {
    evaluate_part_pair(sc.box, *sc.slab, sc.law, {}, m, z, ws, res);
    benchmark::DoNotOptimize(res.normal_force);
  }
  state.counters["queries"] = static_cast<double>(ws.queries);
}
BENCHMARK(BM_PartPairIdle);

// A query of every call (the part moved beyond its slack each time): transforms all its points.
void BM_PartPairQuery(benchmark::State& state) {
  Scene sc;
  PartPairWorkspace ws = make_part_workspace(sc.box);
  PartPairResult res;
  TargetMotion m;
  const double z[2] = {0, 0};
  double dz = 0;
  for (auto _ : state) {
    dz = dz > 0 ? -0.05 : 0.05;
    m.X_TW.p = Vec3(0, 0, 0.3 + dz);
    evaluate_part_pair(sc.box, *sc.slab, sc.law, {}, m, z, ws, res);
    benchmark::DoNotOptimize(res.normal_force);
  }
  state.counters["points"] = static_cast<double>(sc.box.points.size());
}
BENCHMARK(BM_PartPairQuery);

}  // namespace

BENCHMARK_MAIN();
