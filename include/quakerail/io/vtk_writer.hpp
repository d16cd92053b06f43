// ParaView animation output: one VTK PolyData file (.vtp) per frame with every body's surface in
// world coordinates, and a .pvd index (open OUTDIR/vtk/animation.pvd in ParaView).
#pragma once

#include <string>
#include <vector>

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
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  void write_index() const;
  const model::Model& model_;
  std::string dir_;
  double frame_dt_s_;
  double next_t_ = -1e300;
  std::vector<model::VisualMesh> meshes_;
  model::Workspace ws_;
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
