// VTK XML PolyData frames and the ParaView .pvd index.
#include "quakerail/io/vtk_writer.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "quakerail/model/dynamics.hpp"

namespace {
// frame_000012.vtp: zero-padded, so the frames sort by name in file browsers.
std::string frame_name(int k) {
  std::ostringstream s;
  s << "frame_" << std::setw(6) << std::setfill('0') << k << ".vtp";
  return s.str();
}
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

VtkWriter::VtkWriter(const model::Model& m, const std::string& dir, double frame_dt_s)
    : model_(m), dir_(dir), frame_dt_s_(frame_dt_s), ws_(m) {
  std::filesystem::create_directories(dir_);
  for (const auto& b : m.bodies) meshes_.push_back(body_mesh(b));
}

VtkWriter::~VtkWriter() {
  try {
    write_index();
  } catch (...) {
  }
}

void VtkWriter::sample(double t, const double* y, const model::Modes& modes) {
  if (t < next_t_ - 1e-9 * frame_dt_s_) return;
  next_t_ = t + frame_dt_s_;
  model::compute_kinematics(model_, modes, t, y, ws_);

  // One piece per body: points in world axes, triangles, and the body index as cell data.
  const int frame = static_cast<int>(times_.size());
  std::ofstream out(dir_ + "/" + frame_name(frame));
  if (!out) throw std::runtime_error("cannot write VTK frame in " + dir_);
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  for (size_t i = 0; i < meshes_.size(); ++i) {
    const auto& mesh = meshes_[i];
    out << "<Piece NumberOfPoints=\"" << mesh.vertices_B.size() << "\" NumberOfPolys=\"" << mesh.triangles.size() << "\">\n";
    out << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& v : mesh.vertices_B) {
      const Vec3 p = ws_.p_W[i] + ws_.R_WB[i] * v;
      out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    out << "</DataArray></Points>\n<CellData Scalars=\"body\"><DataArray type=\"Int32\" Name=\"body\" format=\"ascii\">\n";
    for (size_t k = 0; k < mesh.triangles.size(); ++k) out << i << (k + 1 < mesh.triangles.size() ? ' ' : '\n');
    out << "</DataArray></CellData>\n<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& tri : mesh.triangles) out << tri[0] << ' ' << tri[1] << ' ' << tri[2] << '\n';
    out << "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    for (size_t k = 0; k < mesh.triangles.size(); ++k) out << 3 * (k + 1) << (k + 1 < mesh.triangles.size() ? ' ' : '\n');
    out << "</DataArray></Polys>\n</Piece>\n";
  }
  out << "</PolyData>\n</VTKFile>\n";
  times_.push_back(t);
}

void VtkWriter::write_index() const {
  std::ofstream out(dir_ + "/animation.pvd");
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (size_t k = 0; k < times_.size(); ++k)
    out << "<DataSet timestep=\"" << times_[k] << "\" file=\"" << frame_name(static_cast<int>(k)) << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
}

}  // namespace quakerail::io
