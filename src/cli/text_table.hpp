#pragma once
// Aligned "label   value" lines for the people-facing --format text.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace tptdg::cli {

class TextTable {
 public:
  void row(std::string label, std::string value) { rows_.emplace_back(std::move(label), std::move(value)); }
  void print(std::ostream& out) const {
    std::size_t width = 0;
    for (const auto& r : rows_) width = std::max(width, columns(r.first));
    for (const auto& [label, value] : rows_) out << label << std::string(width + 2 - columns(label), ' ') << value << "\n";
  }

 private:
  // Terminal columns of UTF-8 text ("x†" is two): continuation bytes take none.
  static std::size_t columns(const std::string& s) {
    std::size_t n = 0;
    for (const unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  }

  std::vector<std::pair<std::string, std::string>> rows_;
};

}  // namespace tptdg::cli
