// MATLAB .mat grid files through matio. Written as v5, not v7.3: v5 is what MATLAB, Octave and
// scipy.io.loadmat all read (v7.3 is HDF5, which scipy cannot read: the .h5 output serves that),
// at the cost of v5's limit of 2^31 bytes per variable and of assembling the array in memory
// (matio writes a v5 variable whole). MATLAB stores arrays column-major, so the values are
// reordered: values(i, j, ...) in MATLAB is the node [i - 1, j - 1, ...]. The header text is
// fixed (matio's default has the date), so the bytes are reproducible. Read: v5 and v7.3.

#include <hdf5.h>
#include <matio.h>

#include <cstring>
#include <fstream>

#include "grid_files.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::grid::detail {
namespace {

constexpr std::uint64_t k_max_v5_bytes = std::uint64_t{1} << 31;

// matio reports through a log function (default: stderr); our errors say what failed.
void quiet_matio() {
  static const bool once = [] {
    Mat_LogInitFunc("tptdg", [](int, char*) {});
    return true;
  }();
  (void)once;
}

struct MatFile {
  mat_t* mat;
  explicit MatFile(mat_t* m) : mat(m) {}
  ~MatFile() {
    if (mat) Mat_Close(mat);
  }
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;
};

struct MatVar {
  matvar_t* var;
  explicit MatVar(matvar_t* v) : var(v) {}
  ~MatVar() {
    if (var) Mat_VarFree(var);
  }
  MatVar(const MatVar&) = delete;
  MatVar& operator=(const MatVar&) = delete;
};

// The position in column-major order of each C-order flat index of `shape`, in C order.
template <class F>
void for_each_c_to_f(const std::vector<std::uint64_t>& shape, const F& f) {
  const std::size_t rank = shape.size();
  std::vector<std::uint64_t> index(rank, 0), f_stride(rank, 1);
  for (std::size_t a = 1; a < rank; ++a) f_stride[a] = f_stride[a - 1] * shape[a - 1];
  std::uint64_t n = 1;
  for (const auto s : shape) n *= s;
  std::uint64_t fpos = 0;
  for (std::uint64_t c = 0; c < n; ++c) {
    f(c, fpos);
    for (std::size_t a = rank; a-- > 0;) {  // C order: the last index runs fastest
      fpos += f_stride[a];
      if (++index[a] < shape[a]) break;
      fpos -= f_stride[a] * shape[a];
      index[a] = 0;
    }
  }
}

void add_variable(mat_t* mat, const char* name, matio_classes c, matio_types t, std::vector<std::size_t> dims, void* data) {
  MatVar v(Mat_VarCreate(name, c, t, static_cast<int>(dims.size()), dims.data(), data, MAT_F_DONT_COPY_DATA));
  if (v.var == nullptr || Mat_VarWrite(mat, v.var, MAT_COMPRESSION_NONE) != 0) {
    throw std::runtime_error(std::string("matio: writing variable ") + name + " failed (is the disk full?)");
  }
}

class MatWriter final : public GridWriter {
 public:
  MatWriter(const std::string& path, const GridMetadata& m) : path_(path), metadata_(m), shape_(array_shape(m)) {
    std::uint64_t n = 1;
    for (const auto s : shape_) n *= s;
    if (n > k_max_v5_bytes / sizeof(double)) {
      throw Error(quote_input(path) + ": " + std::to_string(n) + " nodes do not fit in a .mat (v5) file, at most 2^28 (2^31 bytes); write .h5 (MATLAB reads it with h5read) or .npy");
    }
    values_.reserve(n);
  }

  void write(std::span<const double> values) override { values_.insert(values_.end(), values.begin(), values.end()); }

  void finish() override {
    quiet_matio();
    std::vector<double> column_major(values_.size());
    for_each_c_to_f(shape_, [&](std::uint64_t c, std::uint64_t f) { column_major[f] = values_[c]; });
    const std::string header = "MATLAB 5.0 MAT-file, written by tptdg-figure grid (matio)";
    MatFile file(Mat_CreateVer(path_.c_str(), header.c_str(), MAT_FT_MAT5));
    if (file.mat == nullptr) throw std::runtime_error("matio: cannot create " + path_);
    // A shard's 1-D array is a column: MATLAB has no 1-D arrays.
    const std::vector<std::size_t> dims = shape_.size() == 1 ? std::vector<std::size_t>{shape_[0], 1}
                                                             : std::vector<std::size_t>(shape_.begin(), shape_.end());
    add_variable(file.mat, "values", MAT_C_DOUBLE, MAT_T_DOUBLE, dims, column_major.data());
    const Lattice& l = metadata_.lattice;
    const auto names = l.axis_names();
    for (std::size_t a = 0; a < names.size(); ++a) {
      std::vector<double> nodes = l.axis_nodes(a);
      add_variable(file.mat, names[a].c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, {nodes.size(), 1}, nodes.data());
    }
    std::string json = to_json(metadata_);
    add_variable(file.mat, "metadata", MAT_C_CHAR, MAT_T_UINT8, {1, json.size()}, json.data());
  }

 private:
  std::string path_;
  GridMetadata metadata_;
  std::vector<std::uint64_t> shape_;
  std::vector<double> values_;
};

// A v5 file is a 128-byte header and a sequence of elements, each a tag (type, byte count) and
// its bytes: they must end at the end of the file, or it was truncated (matio would read the
// variables before the cut and say nothing). v7.3 files are HDF5, which checks its own size.
void check_v5_elements(const std::string& path, std::uint64_t size) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[128];
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) unreadable(path, "not a MATLAB .mat file (too short)");
  const bool little = header[126] == 'I' && header[127] == 'M';
  const auto u32 = [little](const unsigned char* b) {
    return little ? std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24
                  : std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 | std::uint32_t{b[1]} << 16 | std::uint32_t{b[0]} << 24;
  };
  const std::uint32_t version = little ? header[124] | header[125] << 8 : header[125] | header[124] << 8;
  if (version == 0x0200) {
    // v7.3: an HDF5 file. matio leaves HDF5 state behind when it fails to open a broken one, so
    // HDF5 itself checks it first.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    if (H5Fis_hdf5(path.c_str()) <= 0) unreadable(path, "the .mat (v7.3) file is not valid HDF5: it is corrupt or truncated");
    return;
  }
  if (version != 0x0100) unreadable(path, "not a MATLAB .mat file (unknown version); save it with save(..., '-v7') or scipy.io.savemat");
  constexpr std::uint32_t k_compressed = 15;
  for (std::uint64_t at = 128; at < size;) {
    unsigned char tag[8];
    in.seekg(static_cast<std::streamoff>(at));
    if (at + 8 > size || !in.read(reinterpret_cast<char*>(tag), 8)) unreadable(path, "the .mat file is truncated");
    const std::uint64_t n = u32(tag + 4);
    at += 8 + (u32(tag) == k_compressed ? n : (n + 7) / 8 * 8);
    if (at > size) unreadable(path, "the .mat file is truncated");
  }
}

// The value of element `i` of a numeric variable's data, as a double.
double element(const matvar_t* v, std::size_t i) {
  const auto* p = static_cast<const unsigned char*>(v->data) + i * v->data_size;
  const auto get = [p](auto sample) {
    decltype(sample) x;
    std::memcpy(&x, p, sizeof x);
    return static_cast<double>(x);
  };
  switch (v->class_type) {
    case MAT_C_DOUBLE: return get(double{});
    case MAT_C_SINGLE: return get(float{});
    case MAT_C_INT8: return get(std::int8_t{});
    case MAT_C_UINT8: return get(std::uint8_t{});
    case MAT_C_INT16: return get(std::int16_t{});
    case MAT_C_UINT16: return get(std::uint16_t{});
    case MAT_C_INT32: return get(std::int32_t{});
    case MAT_C_UINT32: return get(std::uint32_t{});
    case MAT_C_INT64: return get(std::int64_t{});
    case MAT_C_UINT64: return get(std::uint64_t{});
    default: return 0.0;
  }
}

bool numeric(const matvar_t* v) {
  return v->class_type >= MAT_C_DOUBLE && v->class_type <= MAT_C_UINT64 && !v->isComplex && !v->isLogical;
}

class MatReader final : public GridReader {
 public:
  explicit MatReader(const std::string& path) : path_(path) {
    quiet_matio();
    const std::uint64_t bytes = file_size(path);
    check_v5_elements(path, bytes);
    MatFile file(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
    if (file.mat == nullptr) unreadable(path, "not a MATLAB .mat file (or truncated); save it with save(..., '-v7') or scipy.io.savemat");
    const std::string name = variable_name(file.mat);
    MatVar info(Mat_VarReadInfo(file.mat, name.c_str()));
    if (info.var == nullptr) unreadable(path, "cannot read variable '" + name + "'; the file is corrupt");
    if (!numeric(info.var)) unreadable(path, "variable '" + name + "' is not a real numeric array");
    if (info.var->rank < 1 || info.var->rank > 8) unreadable(path, "variable '" + name + "' has a bad number of axes");
    std::vector<std::uint64_t> shape(info.var->dims, info.var->dims + info.var->rank);
    const std::uint64_t n = checked_size(path, shape);
    if (n > bytes * k_max_compression) unreadable(path, "variable '" + name + "' declares more values than the file can hold; the file is corrupt");
    MatVar var(Mat_VarRead(file.mat, name.c_str()));
    if (var.var == nullptr || var.var->data == nullptr || !numeric(var.var) || var.var->data_size == 0 ||
        var.var->nbytes / var.var->data_size < n) {
      unreadable(path, "cannot read variable '" + name + "'; the file is corrupt or truncated");
    }
    // A vector (1 x n or n x 1 in MATLAB) is read as 1-D.
    if (shape.size() == 2 && (shape[0] == 1 || shape[1] == 1)) shape = {n};
    shape_ = shape;
    values_.resize(n);
    for_each_c_to_f(shape_, [&](std::uint64_t c, std::uint64_t f) { values_[c] = element(var.var, f); });
    MatVar meta(Mat_VarRead(file.mat, "metadata"));
    if (meta.var != nullptr && name == "values") metadata_ = checked_metadata(path, shape_, char_text(meta.var));
  }

  void read(std::uint64_t first, std::span<double> out) override {
    if (first > size() || out.size() > size() - first) throw Error(path_ + ": read past the end of the array");
    std::copy_n(values_.begin() + static_cast<std::ptrdiff_t>(first), out.size(), out.begin());
  }

 private:
  std::string variable_name(mat_t* mat) {
    if (MatVar v(Mat_VarReadInfo(mat, "values")); v.var != nullptr) return "values";
    Mat_Rewind(mat);
    std::string found;
    for (int i = 0; i < 1000; ++i) {
      MatVar v(Mat_VarReadNextInfo(mat));
      if (v.var == nullptr) break;
      if (v.var->name == nullptr || !numeric(v.var)) continue;
      if (!found.empty()) unreadable(path_, "no variable 'values' and several numeric ones; name the grid's variable 'values'");
      found = v.var->name;
    }
    if (found.empty()) unreadable(path_, "no variable 'values' (nor any other numeric one)");
    return found;
  }

  std::string char_text(const matvar_t* v) {
    if (v->class_type != MAT_C_CHAR || v->data == nullptr || v->nbytes > (1u << 20)) {
      unreadable(path_, "variable 'metadata' is not a text");
    }
    const auto* p = static_cast<const unsigned char*>(v->data);
    std::string s;
    if (v->data_size == 1) {
      s.assign(reinterpret_cast<const char*>(p), v->nbytes);
    } else if (v->data_size == 2) {  // UTF-16 code units: the metadata is ASCII
      for (std::size_t i = 0; i + 1 < v->nbytes; i += 2) s += static_cast<char>(p[i]);
    } else {
      unreadable(path_, "variable 'metadata' is not a text");
    }
    return s;
  }

  std::string path_;
  std::vector<double> values_;
};

}  // namespace

std::unique_ptr<GridReader> open_mat_reader(const std::string& path) { return std::make_unique<MatReader>(path); }

std::unique_ptr<GridWriter> open_mat_writer(const std::string& path, const GridMetadata& metadata) {
  return std::make_unique<MatWriter>(path, metadata);
}

}  // namespace tptdg::grid::detail
