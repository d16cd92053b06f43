// Post-derailment outcome of each car (docs/outputs.md, "Post-derailment outcome"): how far its
// wheelsets and carbody went from the track centre line after its first derailment, whether a part
// reached the parapet or the adjacent track, where the carbody came to rest, and which case-file
// part (device: guard, guide, stopper) carried how much force; on fasteners that can break, how
// many broke, how far the rails rolled and what the overturning prevention brackets carried. Samples are kept per output time;
// summary() reads them with the run's derailments. Also writes post_derailment.csv.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quakerail/solve/simulation.hpp"

namespace quakerail::io {

/// Half width of the Shinkansen vehicle gauge [m] (pub: 3,400 mm wide): a carbody corner closer
/// than this to the adjacent track's centre line is in the space of a train on that track.
inline constexpr double kAdjacentVehicleGaugeHalfWidth_m = 1.7;

class PostDerailmentObserver : public solve::Observer {
 public:
  /// `devices`: the case-file part names whose pairs are reported as device forces. The cars are
  /// found by their body names (carN.section, carN.wheelsetK, carN.carbody); the adjacent track
  /// and the parapets by their part names (adjacent_slab, parapet, far_parapet). An empty
  /// `csv_path` writes no file.
  PostDerailmentObserver(const model::Model& m, std::vector<std::string> devices, const std::string& csv_path);
  void sample(double t, const double* y, const model::Modes& modes) override;
  /// summary.json "post_derailment": one entry per car.
  nlohmann::json summary(const solve::RunResult& r) const;

 private:
  struct Car {
    int section = -1, carbody = -1;
    std::vector<int> wheelsets;
    std::vector<int> parapet_pairs, adjacent_pairs;   // part pairs of this car
    std::vector<std::vector<int>> device_pairs;       // per device
    Vec3 carbody_lo = Vec3::Zero(), carbody_hi = Vec3::Zero();  // carbody part bounds, body frame
    std::vector<int> rails;                           // rail pieces (bodies)
    std::vector<int> brackets;                        // overturning prevention brackets (multilinear springs)
  };
  struct Sample {
    double t;
    std::vector<double> wheelset_y;  // per wheelset: lateral offset from the centre line [m]
    double carbody_y, carbody_z, carbody_roll, carbody_nearest_y;  // [m, m, rad, m]
    bool parapet, adjacent;
    std::vector<double> device_N;    // per device: normal force at this sample
    double rail_roll = 0;            // largest |roll| of a rail piece from its reference, section axes [rad]
    double brackets_N = 0;           // sum of |force| over the overturning prevention brackets [N]
  };
  const model::Model& m_;
  std::vector<std::string> devices_;
  std::vector<Car> cars_;
  std::vector<std::vector<Sample>> samples_;  // per car
  double adjacent_y_ = 0;
  bool has_adjacent_ = false;
  model::Workspace ws_;
  std::vector<double> ydot_;
  std::ofstream csv_;
};

}  // namespace quakerail::io
