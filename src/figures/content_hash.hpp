#pragma once
// A 64-bit FNV-1a hash as 16 hex digits: enough to notice that an input changed (not a
// cryptographic hash).

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace tptdg::figures {

class ContentHash {
 public:
  ContentHash& add(std::string_view bytes) {
    for (const unsigned char c : bytes) state_ = (state_ ^ c) * 0x100000001b3ull;
    // A separator, so ("ab", "c") and ("a", "bc") differ.
    state_ = (state_ ^ 0xffu) * 0x100000001b3ull;
    return *this;
  }
  std::string hex() const {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(state_));
    return buffer;
  }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace tptdg::figures
