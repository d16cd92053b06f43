// ParaView animation output (open OUTDIR/vtk/animation.pvd): VTK XML PolyData in binary form,
// zlib-compressed (src/io/vtk_xml.hpp).
//   static.vtp          the bodies that never move (prescribed bodies without a motion), once
//   frame_NNNNNN.vtp    per frame, zero-padded: every moving body's surface in world coordinates
//                       (one piece per body, cell data `body`)
//   wheels_NNNNNN.vtp   per frame (railway cases): one vertex per wheel (at the wheel frame
//                       origin) with the wheel's contact forces and flags as point data (the
//                       `wheels` and `safety` channels, docs/outputs.md)
//   animation.pvd       the index: at each time the static part and that frame's files (parts)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "quakerail/io/channels.hpp"
#include "quakerail/solve/simulation.hpp"

namespace quakerail::io {

/// The mesh drawn for a body: its visual mesh, or a box with the body's mass and principal
/// moments of inertia (a fallback that shows size and orientation).
model::VisualMesh body_mesh(const model::Body& body);

class VtkWriter : public solve::Observer {
 public:
  /// Writes frames into `dir` (created) at most every `frame_dt_s` of simulated time.
  VtkWriter(const model::Model& m, const std::string& dir, double frame_dt_s);
  ~VtkWriter() override;
  void sample(double t, const double* y, const model::Modes& modes) override;
  void event(const model::EventRecord& ev) override;  ///< derailment events set the wheel's flag
  int frames() const { return static_cast<int>(times_.size()); }
  /// Bytes written: the static part, and all frames together.
  size_t static_bytes() const { return static_bytes_; }
  size_t frame_bytes() const { return frame_bytes_; }

 private:
  void write_static();
  void write_index() const;
  const model::Model& model_;
  std::string dir_;
  double frame_dt_s_;
  double next_t_ = -1e300;
  model::Workspace ws_;
  std::vector<model::VisualMesh> meshes_;
  std::vector<int> moving_, fixed_;      // body indices
  std::unique_ptr<ChannelEvaluator> wheels_;
  std::vector<std::vector<int>> wheel_channel_;  // per wheel array, per wheel: channel index (-1: none)
  std::vector<std::string> wheel_arrays_;        // channel suffixes written as point data
  std::vector<uint8_t> derailed_;                // per wheel contact: a criterion reached (latched)
  size_t static_bytes_ = 0, frame_bytes_ = 0;
  std::vector<double> times_;
};
/// Sends every sample and event to several observers (e.g. time series, animation, progress).
class ObserverFan : public solve::Observer {
 public:
  explicit ObserverFan(std::vector<solve::Observer*> observers) : observers_(std::move(observers)) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    for (auto* o : observers_) o->sample(t, y, modes);
  }
  void event(const model::EventRecord& ev) override {
    for (auto* o : observers_) o->event(ev);
  }
  void checkpoint(const solve::ResumePoint& p) override {
    for (auto* o : observers_) o->checkpoint(p);
  }

 private:
  std::vector<solve::Observer*> observers_;
};

}  // namespace quakerail::io
