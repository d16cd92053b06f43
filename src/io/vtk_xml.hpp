// VTK XML PolyData (.vtp) in binary form: every data array zlib-compressed in the raw appended
// section (VTK's vtkZLibDataCompressor layout, UInt64 headers), readable by vtkXMLPolyDataReader
// and ParaView.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace quakerail::io::vtk_xml {

/// One data array: its VTK type name, components per tuple and the values as little-endian bytes.
struct DataArray {
  std::string name;
  std::string type;   // Float32, Float64, Int32, UInt8
  int components = 1;
  std::string bytes;
  size_t tuples() const;

  template <class T>
  static DataArray of(std::string name, const std::vector<T>& values, int components = 1) {
    static_assert(std::is_arithmetic_v<T>);
    DataArray a;
    a.name = std::move(name);
    a.type = std::is_floating_point_v<T> ? (sizeof(T) == 4 ? "Float32" : "Float64")
             : std::is_signed_v<T>       ? "Int" + std::to_string(8 * sizeof(T))
                                         : "UInt" + std::to_string(8 * sizeof(T));
    a.components = components;
    a.bytes.resize(values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
    return a;
  }
};

/// One piece: points (Float32 or Float64, 3 components), vertex cells and/or triangles, and the
/// arrays on the points and on the cells (vertex cells first, then polygons, as VTK orders them).
struct Piece {
  DataArray points;
  std::vector<int32_t> verts;                    // one point index per vertex cell
  std::vector<int32_t> triangles;                // three point indices per triangle
  std::vector<DataArray> point_data, cell_data;
};

/// Writes the pieces to `path` (VTKFile type PolyData, header_type UInt64, zlib level 6).
/// Returns the bytes written; throws std::runtime_error if the file cannot be written.
size_t write_polydata(const std::string& path, const std::vector<Piece>& pieces);

/// The compressed form of `raw` as stored in the appended section (header + zlib blocks).
std::string compress_array(const std::string& raw);

}  // namespace quakerail::io::vtk_xml
