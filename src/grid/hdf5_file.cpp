// HDF5 grid files (libhdf5's C API): the array as the dataset "values", each axis's nodes as a
// 1-D dataset of its name, and attributes on the root group: "metadata" (to_json), "quantity",
// "over", "box", "shape". Written without modification times, so the bytes are reproducible.

#include <hdf5.h>

#include <array>
#include <cstring>
#include <functional>

#include "grid_files.hpp"
#include "tptdg/error.hpp"

namespace tptdg::grid::detail {
namespace {

// An HDF5 identifier closed by its own close function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack to stderr unless told not to; our messages say what failed.
void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// The flat C-order range [first, end) of an array of `shape` as boxes (start, count): at most
// 2 * rank - 1 of them, each a hyperslab.
void for_each_box(const std::vector<hsize_t>& shape, hsize_t first, hsize_t end,
                  const std::function<void(const std::vector<hsize_t>&, const std::vector<hsize_t>&)>& f) {
  const std::size_t rank = shape.size();
  std::vector<hsize_t> stride(rank, 1);
  for (std::size_t k = rank - 1; k-- > 0;) stride[k] = stride[k + 1] * shape[k + 1];
  while (first < end) {
    // The outermost axis k along which whole sub-blocks of size stride[k] fit from `first`.
    std::size_t k = 0;
    while (first % stride[k] != 0 || first + stride[k] > end) ++k;
    const hsize_t along = (first / stride[k]) % shape[k];
    const hsize_t n = std::min((end - first) / stride[k], shape[k] - along);
    std::vector<hsize_t> start(rank), count(rank);
    for (std::size_t a = 0; a < rank; ++a) {
      start[a] = (first / stride[a]) % shape[a];
      count[a] = a < k ? 1 : a == k ? n : shape[a];
    }
    f(start, count);
    first += n * stride[k];
  }
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed (is the disk full?)");
}

void write_string_attribute(hid_t at, const char* name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1)), "a string type");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(at, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(attr.valid() ? H5Awrite(attr.get(), type.get(), value.c_str()) : -1, std::string("attribute ") + name);
}

template <class T>
void write_array_attribute(hid_t at, const char* name, hid_t type, const std::vector<T>& values) {
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle attr(H5Acreate2(at, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(attr.valid() ? H5Awrite(attr.get(), type, values.data()) : -1, std::string("attribute ") + name);
}

class Hdf5Writer final : public GridWriter {
 public:
  Hdf5Writer(const std::string& path, const GridMetadata& m)
      : file_(H5Fcreate((quiet_hdf5(), path.c_str()), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose),
        dcpl_(H5Pcreate(H5P_DATASET_CREATE), H5Pclose) {
    if (!file_.valid()) throw std::runtime_error("HDF5: cannot create " + path);
    check(H5Pset_obj_track_times(dcpl_.get(), false), "creation properties");
    for (const auto s : array_shape(m)) shape_.push_back(s);
    values_ = std::make_unique<Handle>(dataset("values", shape_), H5Dclose);
    const Lattice& l = m.lattice;
    const auto names = l.axis_names();
    for (std::size_t a = 0; a < names.size(); ++a) {
      const std::vector<double> nodes = l.axis_nodes(a);
      Handle axis(dataset(names[a].c_str(), {nodes.size()}), H5Dclose);
      check(H5Dwrite(axis.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, nodes.data()), "axis " + names[a]);
    }
    write_string_attribute(file_.get(), "metadata", to_json(m));
    write_string_attribute(file_.get(), "quantity", to_string(m.quantity));
    write_string_attribute(file_.get(), "over", to_string(l.over));
    write_array_attribute(file_.get(), "box", H5T_NATIVE_DOUBLE, std::vector<double>(l.box.begin(), l.box.end()));
    write_array_attribute(file_.get(), "shape", H5T_NATIVE_UINT64, l.shape);
  }

  void write(std::span<const double> values) override {
    const hsize_t end = next_ + values.size();
    for_each_box(shape_, next_, end, [&](const std::vector<hsize_t>& start, const std::vector<hsize_t>& count) {
      hsize_t n = 1;
      for (const auto c : count) n *= c;
      Handle file_space(H5Dget_space(values_->get()), H5Sclose);
      check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), "a selection");
      Handle memory(H5Screate_simple(1, &n, nullptr), H5Sclose);
      const double* from = values.data() + (flat(start) - next_);
      check(H5Dwrite(values_->get(), H5T_NATIVE_DOUBLE, memory.get(), file_space.get(), H5P_DEFAULT, from), "writing values");
    });
    next_ = end;
  }

  void finish() override {
    values_.reset();
    check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flushing the file");
  }

 private:
  hid_t dataset(const char* name, const std::vector<hsize_t>& dims) {
    Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    const hid_t d = H5Dcreate2(file_.get(), name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl_.get(), H5P_DEFAULT);
    if (d < 0) throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
    return d;
  }
  hsize_t flat(const std::vector<hsize_t>& index) const {
    hsize_t f = 0;
    for (std::size_t a = 0; a < shape_.size(); ++a) f = f * shape_[a] + index[a];
    return f;
  }

  Handle file_;
  Handle dcpl_;
  std::vector<hsize_t> shape_;
  std::unique_ptr<Handle> values_;
  hsize_t next_ = 0;
};

class Hdf5Reader final : public GridReader {
 public:
  explicit Hdf5Reader(const std::string& path)
      : path_(path), file_(open(path), H5Fclose), name_(dataset_name()),
        dataset_(H5Dopen2(file_.get(), name_.c_str(), H5P_DEFAULT), H5Dclose) {
    const std::string& name = name_;
    if (!dataset_.valid()) unreadable(path, "cannot open dataset '" + name + "'; the file is corrupt");
    Handle type(H5Dget_type(dataset_.get()), H5Tclose);
    const H5T_class_t c = H5Tget_class(type.get());
    if (c != H5T_FLOAT && c != H5T_INTEGER) unreadable(path, "dataset '" + name + "' is not of real numbers");
    Handle space(H5Dget_space(dataset_.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 8) unreadable(path, "dataset '" + name + "' has " + std::to_string(rank) + " axes; a grid has 1 to 8");
    std::array<hsize_t, 8> dims{};
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    shape_.assign(dims.begin(), dims.begin() + rank);
    const std::uint64_t n = checked_size(path, shape_);
    const std::uint64_t bytes = file_size(path);
    if (n > bytes * k_max_compression / std::max<std::size_t>(H5Tget_size(type.get()), 1)) {
      unreadable(path, "dataset '" + name + "' declares more values than the file can hold; the file is corrupt");
    }
    if (H5Aexists(file_.get(), "metadata") > 0) metadata_ = checked_metadata(path, shape_, string_attribute("metadata"));
  }

  void read(std::uint64_t first, std::span<double> out) override {
    if (first > size() || out.size() > size() - first) throw Error(path_ + ": read past the end of the array");
    std::vector<hsize_t> shape(shape_.begin(), shape_.end());
    const hsize_t end = first + out.size();
    for_each_box(shape, first, end, [&](const std::vector<hsize_t>& start, const std::vector<hsize_t>& count) {
      hsize_t n = 1, at = 0;
      for (const auto c : count) n *= c;
      for (std::size_t a = 0; a < shape.size(); ++a) at = at * shape[a] + start[a];
      Handle file_space(H5Dget_space(dataset_.get()), H5Sclose);
      Handle memory(H5Screate_simple(1, &n, nullptr), H5Sclose);
      if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
          H5Dread(dataset_.get(), H5T_NATIVE_DOUBLE, memory.get(), file_space.get(), H5P_DEFAULT, out.data() + (at - first)) < 0) {
        unreadable(path_, "cannot read the values; the file is corrupt or truncated");
      }
    });
  }

 private:
  static hid_t open(const std::string& path) {
    quiet_hdf5();
    file_size(path);
    if (H5Fis_hdf5(path.c_str()) <= 0) unreadable(path, "not an HDF5 file (or truncated); write it with h5py or HDF5");
    // Strong close: closing the file closes whatever a failed read left open in it.
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
    if (f < 0) unreadable(path, "cannot open the HDF5 file; it is corrupt or truncated");
    return f;
  }

  // "values", or the only dataset at the root.
  std::string dataset_name() {
    if (H5Lexists(file_.get(), "values", H5P_DEFAULT) > 0) return "values";
    H5G_info_t info;
    if (H5Gget_info(file_.get(), &info) < 0) unreadable(path_, "cannot list the HDF5 file's root; it is corrupt");
    std::string found;
    for (hsize_t i = 0; i < info.nlinks && i < 1000; ++i) {
      char name[256] = {};
      if (H5Lget_name_by_idx(file_.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT) < 0) continue;
      H5O_info_t o;
      if (H5Oget_info_by_name2(file_.get(), name, &o, H5O_INFO_BASIC, H5P_DEFAULT) < 0 || o.type != H5O_TYPE_DATASET) continue;
      if (!found.empty()) unreadable(path_, "no dataset 'values' and several others; name the grid's dataset 'values'");
      found = name;
    }
    if (found.empty()) unreadable(path_, "no dataset 'values' (nor any other) at the HDF5 file's root");
    return found;
  }

  std::string string_attribute(const char* name) {
    Handle attr(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
    Handle type(attr.valid() ? H5Aget_type(attr.get()) : -1, H5Tclose);
    if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0) {
      unreadable(path_, std::string("attribute '") + name + "' is not a fixed-length string");
    }
    const std::size_t n = H5Tget_size(type.get());
    if (n > (1u << 20)) unreadable(path_, std::string("attribute '") + name + "' is too long");
    std::string s(n, '\0');
    if (H5Aread(attr.get(), type.get(), s.data()) < 0) unreadable(path_, std::string("cannot read attribute '") + name + "'");
    s.resize(std::strlen(s.c_str()));
    return s;
  }

  std::string path_;
  Handle file_;
  std::string name_;
  Handle dataset_;
};

}  // namespace

std::unique_ptr<GridReader> open_hdf5_reader(const std::string& path) { return std::make_unique<Hdf5Reader>(path); }

std::unique_ptr<GridWriter> open_hdf5_writer(const std::string& path, const GridMetadata& metadata) {
  return std::make_unique<Hdf5Writer>(path, metadata);
}

}  // namespace tptdg::grid::detail
