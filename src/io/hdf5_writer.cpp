// timeseries.h5 through the HDF5 C API: one extendable, chunked, compressed dataset per group.
#include "quakerail/io/hdf5_writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

namespace quakerail::io {

namespace {

// An HDF5 identifier closed by its own close function (RAII for every handle).
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t), const char* what) : id_(id), close_(close) {
    if (id < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
  }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  ~Handle() {
    if (id_ >= 0 && close_) close_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

void check(herr_t rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}

Handle vlen_string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  check(H5Tset_size(t.get(), H5T_VARIABLE), "H5Tset_size");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "H5Tset_cset");
  return t;
}

void write_string_attr(hid_t obj, const char* name, const std::string& value) {
  const Handle type = vlen_string_type();
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  const Handle attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
  const char* p = value.c_str();
  check(H5Awrite(attr.get(), type.get(), &p), name);
}

void write_strings_attr(hid_t obj, const char* name, const std::vector<std::string>& values) {
  const Handle type = vlen_string_type();
  const hsize_t n = values.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple");
  const Handle attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  check(H5Awrite(attr.get(), type.get(), p.data()), name);
}

std::vector<std::string> read_strings_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  const Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, name);
  const Handle space(H5Aget_space(attr.get()), H5Sclose, "H5Aget_space");
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<char*> p(static_cast<size_t>(std::max<hssize_t>(n, 0)), nullptr);
  const Handle type = vlen_string_type();
  check(H5Aread(attr.get(), type.get(), p.data()), name);
  std::vector<std::string> out;
  for (char* s : p) out.emplace_back(s ? s : "");
  check(H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, p.data()), "H5Dvlen_reclaim");
  return out;
}

// One extendable dataset of `cols` columns and its buffer of whole chunks.
struct Series {
  Handle dataset;
  hsize_t cols = 0;
  hsize_t chunk_rows = 0;
  hsize_t written = 0;
  std::vector<double> buffer;  // chunk_rows x cols, row-major; `buffered` rows used
  hsize_t buffered = 0;
  std::vector<int> channel;    // the channel of each column (index into the value list)
};

Series create_series(hid_t file, const std::string& name, hsize_t cols) {
  Series s;
  s.cols = cols;
  // About 64 KiB per chunk (at least 16 rows): small enough to stay in the chunk cache.
  s.chunk_rows = std::max<hsize_t>(16, 8192 / std::max<hsize_t>(cols, 1));
  const int rank = cols == 0 ? 1 : 2;
  const hsize_t dims[2] = {0, cols}, maxdims[2] = {H5S_UNLIMITED, cols}, chunk[2] = {s.chunk_rows, cols};
  const Handle space(H5Screate_simple(rank, dims, maxdims), H5Sclose, "H5Screate_simple");
  const Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate");
  check(H5Pset_chunk(plist.get(), rank, chunk), "H5Pset_chunk");
  check(H5Pset_shuffle(plist.get()), "H5Pset_shuffle");
  check(H5Pset_deflate(plist.get(), 4), "H5Pset_deflate");
  s.dataset = Handle(H5Dcreate2(file, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
                     H5Dclose, ("H5Dcreate2 " + name).c_str());
  s.buffer.assign(s.chunk_rows * std::max<hsize_t>(cols, 1), 0.0);
  return s;
}

// Appends the buffered rows to the dataset.
void write_buffer(Series& s) {
  if (s.buffered == 0) return;
  const int rank = s.cols == 0 ? 1 : 2;
  const hsize_t cols = std::max<hsize_t>(s.cols, 1);
  const hsize_t new_dims[2] = {s.written + s.buffered, s.cols};
  check(H5Dset_extent(s.dataset.get(), new_dims), "H5Dset_extent");
  const Handle file_space(H5Dget_space(s.dataset.get()), H5Sclose, "H5Dget_space");
  const hsize_t start[2] = {s.written, 0}, count[2] = {s.buffered, s.cols};
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "H5Sselect_hyperslab");
  const hsize_t mem_dims[2] = {s.buffered, cols};
  const Handle mem_space(H5Screate_simple(rank, mem_dims, nullptr), H5Sclose, "H5Screate_simple");
  check(H5Dwrite(s.dataset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, s.buffer.data()),
        "H5Dwrite");
  s.written += s.buffered;
  s.buffered = 0;
}

}  // namespace

struct Hdf5Series::Impl {
  Handle file;
  Series time;
  std::vector<Series> groups;
};

Hdf5Series::Hdf5Series(const std::string& path, const std::vector<Channel>& channels, const std::string& case_name)
    : impl_(std::make_unique<Impl>()) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by the checks, not printed
  impl_->file = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                       ("H5Fcreate " + path).c_str());
  const hid_t f = impl_->file.get();
  write_string_attr(f, "case", case_name);
  write_string_attr(f, "quakerail_version", QUAKERAIL_VERSION_STRING);
  impl_->time = create_series(f, "t_s", 0);
  write_string_attr(impl_->time.dataset.get(), "units", "s");
  for (int g = 0; g < kChannelGroupCount; ++g) {
    std::vector<int> idx;
    std::vector<std::string> names, units;
    for (size_t i = 0; i < channels.size(); ++i)
      if (static_cast<int>(channels[i].group) == g) {
        idx.push_back(static_cast<int>(i));
        names.push_back(channels[i].name);
        units.push_back(channels[i].unit);
      }
    if (idx.empty()) continue;
    const auto group = static_cast<ChannelGroup>(g);
    Series s = create_series(f, group_name(group), idx.size());
    write_strings_attr(s.dataset.get(), "columns", names);
    write_strings_attr(s.dataset.get(), "units", units);
    write_string_attr(s.dataset.get(), "description", group_description(group));
    s.channel = std::move(idx);
    impl_->groups.push_back(std::move(s));
  }
}

Hdf5Series::~Hdf5Series() {
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; flush() by hand to see the error.
  }
}

void Hdf5Series::append(double t, const std::vector<double>& values) {
  Series& ts = impl_->time;
  ts.buffer[ts.buffered++] = t;
  for (Series& s : impl_->groups) {
    double* row = s.buffer.data() + s.buffered * s.cols;
    for (hsize_t c = 0; c < s.cols; ++c) row[c] = values[s.channel[c]];
    ++s.buffered;
  }
  // All series fill their chunks at their own pace.
  if (ts.buffered == ts.chunk_rows) write_buffer(ts);
  for (Series& s : impl_->groups)
    if (s.buffered == s.chunk_rows) write_buffer(s);
}

void Hdf5Series::flush() {
  if (!impl_ || impl_->file.get() < 0) return;
  write_buffer(impl_->time);
  for (Series& s : impl_->groups) write_buffer(s);
  check(H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL), "H5Fflush");
}

long Hdf5Series::rows() const { return static_cast<long>(impl_->time.written + impl_->time.buffered); }

std::vector<double> Hdf5Series::read(const std::string& path, const std::string& dataset, long* rows, long* cols,
                                     std::vector<std::string>* columns, std::vector<std::string>* units) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, ("H5Fopen " + path).c_str());
  const Handle ds(H5Dopen2(file.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose, ("H5Dopen2 " + dataset).c_str());
  const Handle space(H5Dget_space(ds.get()), H5Sclose, "H5Dget_space");
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) throw std::runtime_error("HDF5: " + dataset + " is not a table");
  check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), "H5Sget_simple_extent_dims");
  if (rank == 1) dims[1] = 1;
  std::vector<double> out(dims[0] * dims[1]);
  if (!out.empty()) check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "H5Dread");
  *rows = static_cast<long>(dims[0]);
  *cols = static_cast<long>(dims[1]);
  if (columns) *columns = read_strings_attr(ds.get(), "columns");
  if (units && rank == 2) *units = read_strings_attr(ds.get(), "units");
  return out;
}

}  // namespace quakerail::io
