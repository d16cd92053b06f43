// Output channels: what a run writes at each output time, grouped, with names and units
// (docs/outputs.md holds the definitions and sign conventions of every channel).
//
// A channel is data (a source, an element index, a component); ChannelEvaluator computes every
// channel of a model at one output time from one right-hand-side evaluation in its own
// Workspace. It runs between steps only (never inside the RHS), into a buffer sized once.
#pragma once

#include <string>
#include <vector>

#include "quakerail/model/dynamics.hpp"

namespace quakerail::io {

/// Channel groups, in the order they are written. The case key `outputs.groups` selects them
/// by name (group_name()).
enum class ChannelGroup { Bodies, Section, Floor, Elements, Couplers, Wheels, Safety };
inline constexpr int kChannelGroupCount = 7;

/// Case-file name of a group: "bodies", "section", "floor", "elements", "couplers", "wheels",
/// "safety".
const char* group_name(ChannelGroup g);
/// All group names in order (for messages and the schema docs).
const std::vector<std::string>& group_names();
/// What a group holds, one line (docs, HDF5 attribute).
const char* group_description(ChannelGroup g);

/// A point fixed in a body whose motion is written in the axes of a track frame: the carbody
/// floor above each bogie centre (railway cases).
struct OutputPoint {
  std::string name;          // e.g. "car1.floor.bogie1"
  int body = 0;              // body carrying the point
  Vec3 p_B = Vec3::Zero();   // point in body axes from the CG [m]
  int frame_body = -1;       // body whose axes are the track axes (the section); -1 = world axes
};

/// Per wheel contact: the static wheel load the unloading ratio is measured against.
struct WheelLoad {
  int contact = 0;           // index into Model::wheel_contacts
  int side = 0;              // 0 = left (+Y, field side +Y), 1 = right
  double static_load_N = 0;  // Q_static [N]
  int frame_body = -1;       // body whose axes are the track axes; -1 = world axes
};

/// The railway-level sites of the derived channels (empty for generic cases).
struct ChannelSites {
  std::vector<OutputPoint> floor_points;
  std::vector<WheelLoad> wheels;
};

/// Carbody floor points above each bogie centre at `floor_height_m` above rail top, and the
/// static load of every wheel, found by name in a railway model ("carN.carbody",
/// "carN.bogieJ", "carN.wheelsetK", "carN.section", wheel contacts "carN.wheelsetK.left").
/// Q_static = g (m_carbody / 8 + m_bogie / 4 + m_wheelset / 2), the share the car builder's
/// preloads give each wheel of a symmetric car.
ChannelSites railway_channel_sites(const model::Model& m, double floor_height_m);

/// One output column.
struct Channel {
  enum class Source {
    BodyQ, PrescribedDisp, PrescribedVel, PrescribedAcc,
    PointDisp, PointVel, PointAcc,
    SpringForce, SpringStroke, MlForce, MlStroke, WdForce, WdStroke, WdActive,
    CouplerForce1, CouplerForce2, CouplerBar, CouplerStroke,
    WheelRailNormal, WheelRailLateral, WheelFlange, WheelSlabNormal, WheelY, WheelQ,
    WheelRailDy, WheelRailDz, WheelYQ, WheelDQQ, WheelLift,
    DeckU, DeckDu, DeckDdu, DeckAcc, GroundAcc, DeckForce, DeckDuctility
  };
  std::string name;   // column name, unit last: "carbody.y_m", "car1.wheelset1.left.Y_Q"
  std::string unit;   // "m", "m/s^2", "N", "1" (dimensionless), ...
  ChannelGroup group = ChannelGroup::Bodies;
  Source source = Source::BodyQ;
  int index = 0;      // body, element, point or wheel-load index
  int component = 0;  // axis or generalized coordinate
};

/// Every channel of a model, in group order (bodies, section, floor, elements, couplers,
/// wheels, safety); within a group in model order.
std::vector<Channel> all_channels(const model::Model& m, const ChannelSites& sites);

/// The channels of the selected groups (`groups` lists ChannelGroup values), in group order.
std::vector<Channel> select_channels(const std::vector<Channel>& all, const std::vector<ChannelGroup>& groups);

/// Computes channel values at output times.
class ChannelEvaluator {
 public:
  ChannelEvaluator(const model::Model& m, ChannelSites sites, std::vector<Channel> channels);
  /// Evaluates the RHS at (t, y) and fills values() (one entry per channel, same order).
  void evaluate(double t, const double* y, const model::Modes& modes);
  const std::vector<double>& values() const { return values_; }
  const std::vector<Channel>& channels() const { return channels_; }
  /// The workspace of the last evaluation (element and contact results at that time).
  const model::Workspace& workspace() const { return ws_; }
  /// dy/dt of the last evaluation.
  const std::vector<double>& rates() const { return ydot_; }
  /// A fresh workspace (no contact caches from earlier evaluations), as at construction.
  void reset() { ws_ = model::Workspace(model_); }

 private:
  double value(const Channel& c, double t, const double* y, const model::Modes& modes) const;
  const model::Model& model_;
  ChannelSites sites_;
  std::vector<Channel> channels_;
  model::Workspace ws_;
  std::vector<double> ydot_;
  std::vector<double> values_;
};

}  // namespace quakerail::io
