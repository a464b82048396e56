#pragma once
// Aligned "label   value" lines for the people-facing --format text.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace tptdg::cli {

// Terminal columns of UTF-8 text ("x†" is two): continuation bytes take none.
inline std::size_t text_columns(const std::string& s) {
  std::size_t n = 0;
  for (const unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

class TextTable {
 public:
  void row(std::string label, std::string value) { rows_.emplace_back(std::move(label), std::move(value)); }
  void print(std::ostream& out) const {
    std::size_t width = 0;
    for (const auto& r : rows_) width = std::max(width, text_columns(r.first));
    for (const auto& [label, value] : rows_) out << label << std::string(width + 2 - text_columns(label), ' ') << value << "\n";
  }

 private:
  std::vector<std::pair<std::string, std::string>> rows_;
};

}  // namespace tptdg::cli

namespace tptdg::cli {

/// A grid of cells (a header row, then rows), each column as wide as its widest cell, two spaces
/// apart; the first column left-aligned, the others right-aligned (numbers).
class GridTable {
 public:
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void print(std::ostream& out) const {
    std::vector<std::size_t> width;
    for (const auto& r : rows_) {
      width.resize(std::max(width.size(), r.size()), 0);
      for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], text_columns(r[c]));
    }
    for (const auto& r : rows_) {
      std::string line;
      for (std::size_t c = 0; c < r.size(); ++c) {
        const std::string pad(width[c] - text_columns(r[c]), ' ');
        line += c == 0 ? r[c] + pad : "  " + pad + r[c];
      }
      out << line.substr(0, line.find_last_not_of(' ') + 1) << "\n";
    }
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace tptdg::cli
