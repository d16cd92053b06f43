// VTK XML PolyData with zlib-compressed raw appended data.
#include "vtk_xml.hpp"

#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace quakerail::io::vtk_xml {

namespace {

constexpr size_t kBlockBytes = size_t{1} << 16;  // uncompressed bytes per zlib block

size_t type_bytes(const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Float32" || type == "Int32" || type == "UInt32") return 4;
  if (type == "Int16" || type == "UInt16") return 2;
  return 1;
}

void put_u64(std::string& out, uint64_t v) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));  // little endian
}

// Arrays in file order with their offsets into the appended section.
struct Appended {
  std::string data;
  std::string add(const DataArray& a) {
    std::ostringstream tag;
    tag << "<DataArray type=\"" << a.type << "\"";
    if (!a.name.empty()) tag << " Name=\"" << a.name << "\"";
    if (a.components != 1) tag << " NumberOfComponents=\"" << a.components << "\"";
    tag << " format=\"appended\" offset=\"" << data.size() << "\"/>\n";
    data += compress_array(a.bytes);
    return tag.str();
  }
};

std::vector<int32_t> running_offsets(size_t cells, int32_t per_cell) {
  std::vector<int32_t> off(cells);
  for (size_t k = 0; k < cells; ++k) off[k] = static_cast<int32_t>(k + 1) * per_cell;
  return off;
}

}  // namespace

size_t DataArray::tuples() const { return bytes.size() / (type_bytes(type) * static_cast<size_t>(components)); }

std::string compress_array(const std::string& raw) {
  const size_t blocks = (raw.size() + kBlockBytes - 1) / kBlockBytes;
  std::string header, body;
  put_u64(header, blocks);
  put_u64(header, kBlockBytes);
  put_u64(header, raw.size() % kBlockBytes);  // the last, partial block (0: it is full)
  std::vector<Bytef> buf(compressBound(kBlockBytes));
  for (size_t b = 0; b < blocks; ++b) {
    const size_t n = std::min(kBlockBytes, raw.size() - b * kBlockBytes);
    uLongf out_len = static_cast<uLongf>(buf.size());
    if (compress2(buf.data(), &out_len, reinterpret_cast<const Bytef*>(raw.data() + b * kBlockBytes), static_cast<uLong>(n), 6) != Z_OK)
      throw std::runtime_error("zlib compression failed");
    put_u64(header, out_len);
    body.append(reinterpret_cast<const char*>(buf.data()), out_len);
  }
  return header + body;
}

size_t write_polydata(const std::string& path, const std::vector<Piece>& pieces) {
  Appended app;
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<PolyData>\n";
  for (const Piece& p : pieces) {
    const size_t n_tri = p.triangles.size() / 3;
    xml << "<Piece NumberOfPoints=\"" << p.points.tuples() << "\" NumberOfVerts=\"" << p.verts.size()
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << n_tri << "\">\n";
    xml << "<PointData>\n";
    for (const auto& a : p.point_data) xml << app.add(a);
    xml << "</PointData>\n<CellData>\n";
    for (const auto& a : p.cell_data) xml << app.add(a);
    xml << "</CellData>\n<Points>\n" << app.add(p.points) << "</Points>\n";
    if (!p.verts.empty())
      xml << "<Verts>\n" << app.add(DataArray::of("connectivity", p.verts))
          << app.add(DataArray::of("offsets", running_offsets(p.verts.size(), 1))) << "</Verts>\n";
    if (n_tri > 0)
      xml << "<Polys>\n" << app.add(DataArray::of("connectivity", p.triangles))
          << app.add(DataArray::of("offsets", running_offsets(n_tri, 3))) << "</Polys>\n";
    xml << "</Piece>\n";
  }
  xml << "</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  const std::string head = xml.str(), tail = "\n</AppendedData>\n</VTKFile>\n";
  std::ofstream out(path, std::ios::binary);
  out << head << app.data << tail;
  out.close();
  if (!out) throw std::runtime_error("cannot write VTK file " + path);
  return head.size() + app.data.size() + tail.size();
}

}  // namespace quakerail::io::vtk_xml
