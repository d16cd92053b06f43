// ParaView animation: VTK XML binary PolyData frames, the static part once, and the .pvd index.
#include "quakerail/io/vtk_writer.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "quakerail/model/dynamics.hpp"
#include "quakerail/model/rotation.hpp"
#include "vtk_xml.hpp"

namespace {
// frame_000012.vtp, wheels_000012.vtp: zero-padded, so the frames sort by name in file browsers.
std::string frame_name(int k, const char* stem = "frame_") {
  std::ostringstream s;
  s << stem << std::setw(6) << std::setfill('0') << k << ".vtp";
  return s.str();
}

// Wheel channels written as point data of the wheel vertices, in this order.
const char* const kWheelArrays[] = {"rail_normal_N", "rail_lateral_N", "slab_normal_N", "Y_N", "Q_N",
                                    "Y_Q", "dQ_Q", "lift_m", "dy_rel_m", "dz_rel_m"};
}  // namespace

namespace quakerail::io {

model::VisualMesh body_mesh(const model::Body& b) {
  if (!b.visual.vertices_B.empty()) return b.visual;
  // Box of uniform density with the same mass and principal moments: Ixx = m (b^2 + c^2) / 12 ...
  Vec3 half(0.5, 0.5, 0.5);
  if (b.mass_kg > 0) {
    const Vec3 I = b.inertia_B.diagonal();
    const double m = b.mass_kg;
    const Vec3 sq(6 * (I.y() + I.z() - I.x()) / m, 6 * (I.x() + I.z() - I.y()) / m, 6 * (I.x() + I.y() - I.z()) / m);
    for (int k = 0; k < 3; ++k) half[k] = 0.5 * std::sqrt(std::max(sq[k], 1e-6));
  }
  model::VisualMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices_B.push_back(Vec3((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z()));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

namespace {

// A body's surface at pose (p, R) as one piece with the body index as cell data.
vtk_xml::Piece body_piece(const model::VisualMesh& mesh, int body, const Vec3& p, const Mat3& R) {
  vtk_xml::Piece piece;
  std::vector<float> xyz;
  xyz.reserve(3 * mesh.vertices_B.size());
  for (const Vec3& v : mesh.vertices_B) {
    const Vec3 w = p + R * v;
    for (int k = 0; k < 3; ++k) xyz.push_back(static_cast<float>(w[k]));
  }
  piece.points = vtk_xml::DataArray::of("Points", xyz, 3);
  piece.triangles.reserve(3 * mesh.triangles.size());
  for (const auto& tri : mesh.triangles) piece.triangles.insert(piece.triangles.end(), tri.begin(), tri.end());
  piece.cell_data.push_back(vtk_xml::DataArray::of("body", std::vector<int32_t>(mesh.triangles.size(), body)));
  return piece;
}

}  // namespace

VtkWriter::VtkWriter(const model::Model& m, const std::string& dir, double frame_dt_s)
    : model_(m), dir_(dir), frame_dt_s_(frame_dt_s), ws_(m) {
  std::filesystem::create_directories(dir_);
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    meshes_.push_back(body_mesh(m.bodies[i]));
    const bool fixed = m.bodies[i].kind == model::BodyKind::Prescribed && m.bodies[i].motion < 0;
    (fixed ? fixed_ : moving_).push_back(static_cast<int>(i));
  }
  // Wheel data: the wheels and safety channels, by wheel and quantity.
  if (!m.wheel_contacts.empty()) {
    const auto all = all_channels(m, railway_channel_sites(m, 1.3));
    auto chans = select_channels(all, {ChannelGroup::Wheels, ChannelGroup::Safety});
    wheel_arrays_.assign(std::begin(kWheelArrays), std::end(kWheelArrays));
    wheel_arrays_.push_back("flange_contact");
    wheel_channel_.assign(wheel_arrays_.size(), std::vector<int>(m.wheel_contacts.size(), -1));
    for (size_t c = 0; c < chans.size(); ++c)
      for (size_t w = 0; w < m.wheel_contacts.size(); ++w)
        for (size_t a = 0; a < wheel_arrays_.size(); ++a)
          if (chans[c].name == m.wheel_contacts[w].name + "." + wheel_arrays_[a]) wheel_channel_[a][w] = static_cast<int>(c);
    derailed_.assign(m.wheel_contacts.size(), 0);
    wheels_ = std::make_unique<ChannelEvaluator>(m, railway_channel_sites(m, 1.3), std::move(chans));
  }
  write_static();
}

VtkWriter::~VtkWriter() {
  try {
    write_index();
  } catch (...) {
  }
}

void VtkWriter::write_static() {
  if (fixed_.empty()) return;
  std::vector<vtk_xml::Piece> pieces;
  for (int i : fixed_) {
    const model::Body& b = model_.bodies[i];
    pieces.push_back(body_piece(meshes_[i], i, b.position0_W, model::rotation_from_cardan(b.angles0.x(), b.angles0.y(), b.angles0.z())));
  }
  static_bytes_ = vtk_xml::write_polydata(dir_ + "/static.vtp", pieces);
}

void VtkWriter::sample(double t, const double* y, const model::Modes& modes) {
  if (t < next_t_ - 1e-9 * frame_dt_s_) return;
  next_t_ = t + frame_dt_s_;
  model::compute_kinematics(model_, modes, t, y, ws_);
  const int frame = static_cast<int>(times_.size());
  std::vector<vtk_xml::Piece> pieces;
  for (int i : moving_) pieces.push_back(body_piece(meshes_[i], i, ws_.p_W[i], ws_.R_WB[i]));
  frame_bytes_ += vtk_xml::write_polydata(dir_ + "/" + frame_name(frame), pieces);

  // One vertex per wheel at its wheel frame origin, with its forces and flags.
  if (wheels_) {
    wheels_->reset();
    wheels_->evaluate(t, y, modes);
    const auto& v = wheels_->values();
    const size_t n = model_.wheel_contacts.size();
    vtk_xml::Piece w;
    std::vector<float> xyz;
    for (size_t k = 0; k < n; ++k) {
      const auto& wc = model_.wheel_contacts[k];
      const Vec3 p = ws_.p_W[wc.wheelset] + ws_.R_WB[wc.wheelset] * wc.wheel_origin_B;
      for (int c = 0; c < 3; ++c) xyz.push_back(static_cast<float>(p[c]));
      w.verts.push_back(static_cast<int32_t>(k));
    }
    w.points = vtk_xml::DataArray::of("Points", xyz, 3);
    std::vector<int32_t> index(n);
    for (size_t k = 0; k < n; ++k) index[k] = static_cast<int32_t>(k);
    w.point_data.push_back(vtk_xml::DataArray::of("wheel", index));
    for (size_t a = 0; a < wheel_arrays_.size(); ++a) {
      if (wheel_arrays_[a] == "flange_contact") continue;
      std::vector<double> values(n, std::nan(""));
      for (size_t k = 0; k < n; ++k)
        if (wheel_channel_[a][k] >= 0) values[k] = v[wheel_channel_[a][k]];
      w.point_data.push_back(vtk_xml::DataArray::of(wheel_arrays_[a], values));
    }
    // Flags: flange contact and rail contact now; derailed = the wheel has reached a derailment
    // criterion (docs/case_file.md, derailment) by now (its event, event()).
    std::vector<uint8_t> flange(n, 0), rail(n, 0);
    for (size_t k = 0; k < n; ++k) {
      const int fl = wheel_channel_[wheel_arrays_.size() - 1][k], rn = wheel_channel_[0][k];
      flange[k] = fl >= 0 && v[fl] > 0.5;
      rail[k] = rn >= 0 && v[rn] > 0;
    }
    w.point_data.push_back(vtk_xml::DataArray::of("flange_contact", flange));
    w.point_data.push_back(vtk_xml::DataArray::of("rail_contact", rail));
    w.point_data.push_back(vtk_xml::DataArray::of("derailed", derailed_));
    frame_bytes_ += vtk_xml::write_polydata(dir_ + "/" + frame_name(frame, "wheels_"), {w});
  }
  times_.push_back(t);
}

void VtkWriter::event(const model::EventRecord& ev) {
  if (ev.criterion.empty()) return;
  for (size_t k = 0; k < derailed_.size(); ++k)
    if (model_.wheel_contacts[k].name == ev.element) derailed_[k] = 1;
}

void VtkWriter::write_index() const {
  std::ofstream out(dir_ + "/animation.pvd");
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  // Parts: the static bodies (if any), the moving bodies, the wheels (railway cases).
  for (size_t k = 0; k < times_.size(); ++k) {
    int part = 0;
    auto dataset = [&](const std::string& file) {
      out << "<DataSet timestep=\"" << times_[k] << "\" part=\"" << part++ << "\" file=\"" << file << "\"/>\n";
    };
    if (!fixed_.empty()) dataset("static.vtp");
    dataset(frame_name(static_cast<int>(k)));
    if (wheels_) dataset(frame_name(static_cast<int>(k), "wheels_"));
  }
  out << "</Collection>\n</VTKFile>\n";
}

}  // namespace quakerail::io
