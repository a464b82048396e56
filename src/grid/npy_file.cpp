// NumPy's .npy format (numpy.lib.format): the magic "\x93NUMPY", a version, the header's length,
// the header (a Python dict literal: descr, fortran_order, shape) padded with spaces to a
// multiple of 64 bytes and ending in '\n', then the data.

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "grid_files.hpp"
#include "tptdg/error.hpp"

namespace tptdg::grid::detail {
namespace {

static_assert(std::endian::native == std::endian::little, "the .npy writer writes the host's doubles as '<f8'");

constexpr char k_magic[] = "\x93NUMPY";
constexpr std::size_t k_magic_size = 6;
constexpr std::uint32_t k_max_header = 1 << 20;  // NumPy's own limit is 10^4 bytes by default

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

class NpyWriter final : public GridWriter {
 public:
  NpyWriter(const std::string& path, const GridMetadata& m) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot create " + path);
    std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': " + shape_text(array_shape(m)) + ", }";
    // Version 1.0 (a 2-byte length) when it fits; the data start at a multiple of 64 bytes.
    const std::size_t prefix = k_magic_size + 2 + 2;
    const std::size_t total = (prefix + header.size() + 1 + 63) / 64 * 64;
    header.append(total - prefix - header.size() - 1, ' ');
    header += '\n';
    const auto length = static_cast<std::uint16_t>(header.size());
    const char version[2] = {1, 0};
    const char length_le[2] = {static_cast<char>(length & 0xff), static_cast<char>(length >> 8)};
    out_.write(k_magic, k_magic_size);
    out_.write(version, 2);
    out_.write(length_le, 2);
    out_ << header;
  }
  void write(std::span<const double> values) override {
    out_.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size_bytes()));
  }
  void finish() override { close_written(out_, path_); }

 private:
  std::string path_;
  std::ofstream out_;
};

// The element types read, and how each becomes a double.
struct Descr {
  const char* text;
  std::size_t size;
  double (*convert)(const unsigned char*);
};

template <class T, bool swap>
double as_double(const unsigned char* p) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if constexpr (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  T v;
  std::memcpy(&v, b, sizeof(T));
  return static_cast<double>(v);
}

constexpr Descr k_descrs[] = {
    {"<f8", 8, as_double<double, false>},        {">f8", 8, as_double<double, true>},
    {"<f4", 4, as_double<float, false>},         {">f4", 4, as_double<float, true>},
    {"|i1", 1, as_double<std::int8_t, false>},   {"|u1", 1, as_double<std::uint8_t, false>},
    {"<i2", 2, as_double<std::int16_t, false>},  {"<i4", 4, as_double<std::int32_t, false>},
    {"<i8", 8, as_double<std::int64_t, false>},
};

// The value of `key` in the header dict: the text after "'key':" up to the next top-level comma.
std::string dict_value(const std::string& path, const std::string& header, const std::string& key) {
  const std::string k = "'" + key + "':";
  const auto at = header.find(k);
  if (at == std::string::npos) unreadable(path, "the .npy header has no '" + key + "'; the file is corrupt");
  std::size_t i = at + k.size();
  while (i < header.size() && header[i] == ' ') ++i;
  int depth = 0;
  std::size_t j = i;
  for (; j < header.size(); ++j) {
    if (header[j] == '(') ++depth;
    if (header[j] == ')') --depth;
    if ((header[j] == ',' && depth == 0) || header[j] == '}') break;
  }
  return header.substr(i, j - i);
}

std::vector<std::uint64_t> parse_shape_tuple(const std::string& path, const std::string& text) {
  if (text.size() < 2 || text.front() != '(' || text.back() != ')') unreadable(path, "the .npy shape is not a tuple");
  std::vector<std::uint64_t> shape;
  std::string number;
  for (std::size_t i = 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      if (number.size() > 18) unreadable(path, "a .npy axis length is too large; the file is corrupt");
      number += c;
    } else if (c == ',' || c == ')') {
      if (!number.empty()) shape.push_back(std::stoull(number));
      number.clear();
    } else if (c != ' ' && c != 'L') {
      unreadable(path, "the .npy shape is not a tuple of whole numbers");
    }
  }
  return shape;
}

class NpyReader final : public GridReader {
 public:
  explicit NpyReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    const std::uint64_t size = file_size(path);
    char start[12] = {};
    if (!in_ || size < 10 || !in_.read(start, 10) || std::memcmp(start, k_magic, k_magic_size) != 0) {
      unreadable(path, "not a NumPy .npy file (no \\x93NUMPY magic); save it with numpy.save");
    }
    std::uint32_t length = 0;
    std::size_t prefix = 10;
    const auto byte = [&](int i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(start[i])); };
    if (start[6] == 1) {
      length = byte(8) | byte(9) << 8;
    } else if (start[6] == 2 || start[6] == 3) {
      if (size < 12 || !in_.read(start + 10, 2)) unreadable(path, "the .npy file is truncated in its header");
      length = byte(8) | byte(9) << 8 | byte(10) << 16 | byte(11) << 24;
      prefix = 12;
    } else {
      unreadable(path, "unsupported .npy version " + std::to_string(start[6]) + "; save it with numpy.save");
    }
    if (length > k_max_header || prefix + length > size) unreadable(path, "the .npy file is truncated in its header");
    std::string header(length, '\0');
    in_.read(header.data(), length);
    data_offset_ = prefix + length;
    const std::string descr = dict_value(path, header, "descr");
    for (const auto& d : k_descrs) {
      if (descr == std::string("'") + d.text + "'") descr_ = &d;
    }
    if (descr_ == nullptr) {
      unreadable(path, "unsupported .npy dtype " + descr.substr(0, 20) + "; save the array as float64 (astype(numpy.float64))");
    }
    const std::string order = dict_value(path, header, "fortran_order");
    if (order != "False" && order != "True") unreadable(path, "the .npy fortran_order is neither True nor False");
    shape_ = parse_shape_tuple(path, dict_value(path, header, "shape"));
    const std::uint64_t n = checked_size(path, shape_);
    if (n > (size - data_offset_) / descr_->size || n * descr_->size != size - data_offset_) {
      unreadable(path, "the .npy file holds " + std::to_string(size - data_offset_) + " bytes of data, its header says " +
                           std::to_string(n) + " x " + std::to_string(descr_->size) + "; the file is truncated or corrupt");
    }
    if (order == "True") fortran_ = read_fortran(n);
    const std::string sidecar = npy_sidecar_path(path);
    std::error_code ec;
    if (std::filesystem::is_regular_file(sidecar, ec)) {
      if (file_size(sidecar) > k_max_header) unreadable(sidecar, "too large for a grid's metadata");
      std::ifstream s(sidecar, std::ios::binary);
      std::string json((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
      metadata_ = checked_metadata(path, shape_, json);
    }
  }

  void read(std::uint64_t first, std::span<double> out) override {
    if (first > size() || out.size() > size() - first) throw Error(path_ + ": read past the end of the array");
    if (!fortran_.empty()) {
      std::copy_n(fortran_.begin() + static_cast<std::ptrdiff_t>(first), out.size(), out.begin());
      return;
    }
    std::vector<unsigned char> bytes(std::min<std::size_t>(out.size(), 1 << 16) * descr_->size);
    for (std::size_t done = 0; done < out.size();) {
      const std::size_t count = std::min(out.size() - done, bytes.size() / descr_->size);
      read_raw(first + done, count, bytes.data());
      for (std::size_t i = 0; i < count; ++i) out[done + i] = descr_->convert(bytes.data() + i * descr_->size);
      done += count;
    }
  }

 private:
  void read_raw(std::uint64_t first, std::size_t count, unsigned char* to) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(data_offset_ + first * descr_->size));
    if (!in_.read(reinterpret_cast<char*>(to), static_cast<std::streamsize>(count * descr_->size))) {
      unreadable(path_, "the .npy data cannot be read (truncated?)");
    }
  }

  // A Fortran-order array, read whole and put in C order.
  std::vector<double> read_fortran(std::uint64_t n) {
    std::vector<unsigned char> bytes(n * descr_->size);
    read_raw(0, n, bytes.data());
    std::vector<double> c(n);
    std::vector<std::uint64_t> index(shape_.size(), 0);
    for (std::uint64_t f = 0; f < n; ++f) {  // f: Fortran-order position (first index fastest)
      std::uint64_t flat = 0;
      for (std::size_t a = 0; a < shape_.size(); ++a) flat = flat * shape_[a] + index[a];
      c[flat] = descr_->convert(bytes.data() + f * descr_->size);
      for (std::size_t a = 0; a < shape_.size() && ++index[a] == shape_[a]; ++a) index[a] = 0;
    }
    return c;
  }

  std::string path_;
  std::ifstream in_;
  std::uint64_t data_offset_ = 0;
  const Descr* descr_ = nullptr;
  std::vector<double> fortran_;
};

}  // namespace

std::unique_ptr<GridReader> open_npy_reader(const std::string& path) { return std::make_unique<NpyReader>(path); }

std::unique_ptr<GridWriter> open_npy_writer(const std::string& path, const GridMetadata& metadata) {
  return std::make_unique<NpyWriter>(path, metadata);
}

}  // namespace tptdg::grid::detail
