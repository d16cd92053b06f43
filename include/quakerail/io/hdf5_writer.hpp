// timeseries.h5: the time series in HDF5 (Debian's libhdf5, C API), as an alternative to CSV.
//
// Layout: dataset `t_s` (rows), and one dataset per channel group (`bodies`, `wheels`, ...) of
// shape rows x channels, float64, chunked along the rows and deflate-compressed (with shuffle).
// Each group dataset has the attributes `columns` (channel names, as in the CSV header),
// `units` (one per column: "m", "N", "m/s^2", "1", ...) and `description`; the file has
// `case` and `quakerail_version`. Rows are buffered one chunk at a time and written whole;
// flush() writes the partial chunk and flushes the file, so a failed run keeps its samples.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "quakerail/io/channels.hpp"

namespace quakerail::io {

class Hdf5Series {
 public:
  /// Creates `path` (truncating it) with one dataset per group present in `channels`.
  Hdf5Series(const std::string& path, const std::vector<Channel>& channels, const std::string& case_name);
  ~Hdf5Series();
  Hdf5Series(const Hdf5Series&) = delete;
  Hdf5Series& operator=(const Hdf5Series&) = delete;

  /// Appends one row: t and one value per channel (same order as the constructor's list).
  void append(double t, const std::vector<double>& values);
  /// Writes the buffered rows and flushes the file to disk.
  void flush();
  long rows() const;

  /// Reads a whole dataset back (tests, tools): rows x columns, row-major; `columns` gets the
  /// `columns` attribute (empty for t_s), `units` the `units` attribute.
  static std::vector<double> read(const std::string& path, const std::string& dataset, long* rows, long* cols,
                                  std::vector<std::string>* columns = nullptr, std::vector<std::string>* units = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quakerail::io
