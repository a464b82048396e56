#include "tptdg/render/report_html.hpp"

#include <cctype>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

bool starts_with(std::string_view text, std::size_t at, std::string_view prefix) {
  return text.size() >= at + prefix.size() && text.compare(at, prefix.size(), prefix) == 0;
}

bool starts_with_nocase(std::string_view text, std::size_t at, std::string_view prefix) {
  if (text.size() < at + prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(text[at + i])) !=
        std::tolower(static_cast<unsigned char>(prefix[i]))) {
      return false;
    }
  }
  return true;
}

// Rewrites one SVG document. Not a full XML parser: it knows tags, attributes, comments, CDATA
// and processing instructions, which is all that reference rewriting needs.
class SvgRewriter {
 public:
  SvgRewriter(std::string_view svg, std::string_view prefix, std::string_view what)
      : in_(svg), prefix_(prefix), what_(what) {}

  std::string run() {
    skip_prolog();
    if (!starts_with(in_, pos_, "<svg") || pos_ + 4 >= in_.size() ||
        !(is_space(in_[pos_ + 4]) || in_[pos_ + 4] == '>' || in_[pos_ + 4] == '/')) {
      fail("is not an SVG document (no <svg> root element after the prolog)");
    }
    out_.reserve(in_.size() + in_.size() / 16);
    while (pos_ < in_.size()) {
      const std::size_t lt = in_.find('<', pos_);
      const std::size_t end = lt == std::string_view::npos ? in_.size() : lt;
      text(in_.substr(pos_, end - pos_));
      pos_ = end;
      if (pos_ < in_.size()) markup();
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(std::string(what_) + " " + problem + "; give a complete SVG document without " +
                "external references");
  }

  void skip_to(std::string_view terminator, const char* construct) {
    const std::size_t end = in_.find(terminator, pos_);
    if (end == std::string_view::npos) fail(std::string("has an unterminated ") + construct);
    pos_ = end + terminator.size();
  }

  void skip_prolog() {
    for (;;) {
      while (pos_ < in_.size() && is_space(in_[pos_])) ++pos_;
      if (starts_with(in_, pos_, "\xEF\xBB\xBF")) {
        pos_ += 3;
      } else if (starts_with(in_, pos_, "<?")) {
        skip_to("?>", "processing instruction");
      } else if (starts_with(in_, pos_, "<!--")) {
        skip_to("-->", "comment");
      } else if (starts_with_nocase(in_, pos_, "<!DOCTYPE")) {
        // The doctype may carry an internal subset in [...], which may itself contain '>'.
        int depth = 0;
        for (; pos_ < in_.size(); ++pos_) {
          if (in_[pos_] == '[') ++depth;
          if (in_[pos_] == ']') --depth;
          if (in_[pos_] == '>' && depth <= 0) break;
        }
        if (pos_ >= in_.size()) fail("has an unterminated doctype");
        ++pos_;
      } else {
        return;
      }
    }
  }

  // Character data: inside <style>, url(#id) references are rewritten too.
  void text(std::string_view chunk) {
    if (in_style_) {
      out_ += rewrite_urls(chunk);
    } else {
      out_ += chunk;
    }
  }

  void markup() {
    const std::size_t start = pos_;
    if (starts_with(in_, pos_, "<!--")) {
      skip_to("-->", "comment");
      out_ += in_.substr(start, pos_ - start);
      return;
    }
    if (starts_with(in_, pos_, "<![CDATA[")) {
      skip_to("]]>", "CDATA section");
      const std::string_view body = in_.substr(start + 9, pos_ - 3 - start - 9);
      out_ += "<![CDATA[";
      out_ += in_style_ ? rewrite_urls(body) : std::string(body);
      out_ += "]]>";
      return;
    }
    if (starts_with(in_, pos_, "<?") || starts_with(in_, pos_, "<!")) {
      skip_to(">", "declaration");
      out_ += in_.substr(start, pos_ - start);
      return;
    }
    if (starts_with(in_, pos_, "</")) {
      skip_to(">", "end tag");
      const std::string_view tag = in_.substr(start + 2, pos_ - 1 - start - 2);
      if (local_name(trim(tag)) == "style") in_style_ = false;
      out_ += in_.substr(start, pos_ - start);
      return;
    }
    start_tag();
  }

  static std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
  }

  static std::string_view local_name(std::string_view name) {
    const std::size_t colon = name.rfind(':');
    return colon == std::string_view::npos ? name : name.substr(colon + 1);
  }

  void start_tag() {
    ++pos_;  // '<'
    const std::size_t name_start = pos_;
    while (pos_ < in_.size() && !is_space(in_[pos_]) && in_[pos_] != '>' && in_[pos_] != '/') {
      ++pos_;
    }
    const std::string_view name = in_.substr(name_start, pos_ - name_start);
    if (name.empty()) fail("has a '<' that starts no tag");
    out_ += '<';
    out_ += name;
    for (;;) {
      const std::size_t space_start = pos_;
      while (pos_ < in_.size() && is_space(in_[pos_])) ++pos_;
      out_ += in_.substr(space_start, pos_ - space_start);
      if (pos_ >= in_.size()) fail("has an unterminated <" + std::string(name) + "> tag");
      if (in_[pos_] == '>') {
        out_ += '>';
        ++pos_;
        if (local_name(name) == "style") in_style_ = true;
        return;
      }
      if (starts_with(in_, pos_, "/>")) {
        out_ += "/>";
        pos_ += 2;
        return;
      }
      attribute(name);
    }
  }

  void attribute(std::string_view element) {
    const std::size_t name_start = pos_;
    while (pos_ < in_.size() && !is_space(in_[pos_]) && in_[pos_] != '=' && in_[pos_] != '>' &&
           !starts_with(in_, pos_, "/>")) {
      ++pos_;
    }
    const std::string_view name = in_.substr(name_start, pos_ - name_start);
    if (name.empty()) fail("has a malformed attribute in <" + std::string(element) + ">");
    out_ += name;
    const std::size_t before_eq = pos_;
    while (pos_ < in_.size() && is_space(in_[pos_])) ++pos_;
    if (pos_ >= in_.size() || in_[pos_] != '=') {  // an attribute without a value
      pos_ = before_eq;
      return;
    }
    ++pos_;
    while (pos_ < in_.size() && is_space(in_[pos_])) ++pos_;
    if (pos_ >= in_.size() || (in_[pos_] != '"' && in_[pos_] != '\'')) {
      fail("has an unquoted value for attribute '" + std::string(name) + "'");
    }
    const char quote = in_[pos_];
    const std::size_t value_start = pos_ + 1;
    const std::size_t value_end = in_.find(quote, value_start);
    if (value_end == std::string_view::npos) {
      fail("has an unterminated value for attribute '" + std::string(name) + "'");
    }
    pos_ = value_end + 1;
    out_ += '=';
    out_ += quote;
    out_ += rewrite_value(name, in_.substr(value_start, value_end - value_start));
    out_ += quote;
  }

  std::string rewrite_value(std::string_view name, std::string_view value) {
    if (name == "id") return value.empty() ? std::string() : prefix_ + std::string(value);
    if (name == "href" || local_name(name) == "href") {
      if (!value.empty() && value.front() == '#')
        return "#" + prefix_ + std::string(value.substr(1));
      if (starts_with_nocase(value, 0, "data:")) return std::string(value);
      fail("refers to '" + std::string(value.substr(0, 80)) + "' in " + std::string(name));
    }
    if (name == "aria-labelledby" || name == "aria-describedby") {
      std::string result;
      std::size_t i = 0;
      while (i < value.size()) {
        const std::size_t token_end = std::min(value.find(' ', i), value.size());
        if (token_end > i) {
          if (!result.empty()) result += ' ';
          result += prefix_ + std::string(value.substr(i, token_end - i));
        }
        i = token_end + 1;
      }
      return result;
    }
    return rewrite_urls(value);
  }

  // url(#id), url('#id') and url("#id") become references to the prefixed id; a url() to
  // anything but a local id or a data: URI would load from outside the page.
  std::string rewrite_urls(std::string_view value) {
    std::string result;
    std::size_t i = 0;
    for (;;) {
      std::size_t at = value.find("url(", i);
      if (at == std::string_view::npos) break;
      at += 4;
      result += value.substr(i, at - i);
      std::size_t p = at;
      while (p < value.size() && is_space(value[p])) ++p;
      if (p < value.size() && (value[p] == '\'' || value[p] == '"')) ++p;
      if (p < value.size() && value[p] == '#') {
        result += value.substr(at, p + 1 - at);
        result += prefix_;
        i = p + 1;
      } else if (starts_with_nocase(value, p, "data:")) {
        i = at;
      } else {
        const std::size_t close = value.find(')', p);
        fail("refers to 'url(" + std::string(value.substr(at, std::min(close, at + 80) - at)) +
             ")'");
      }
    }
    result += value.substr(i);
    return result;
  }

  std::string_view in_;
  std::string prefix_;
  std::string_view what_;
  std::size_t pos_ = 0;
  bool in_style_ = false;
  std::string out_;
};

}  // namespace

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64_encode(std::string_view bytes) {
  static constexpr char k_alphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto byte = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k]));
  };
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += k_alphabet[v >> 18];
    out += k_alphabet[(v >> 12) & 63];
    out += k_alphabet[(v >> 6) & 63];
    out += k_alphabet[v & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = byte(i) << 16 | (rest == 2 ? byte(i + 1) << 8 : 0);
    out += k_alphabet[v >> 18];
    out += k_alphabet[(v >> 12) & 63];
    out += rest == 2 ? k_alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string base64_decode(std::string_view text) {
  std::string out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else if (c == '=')
      break;
    else
      throw Error("base64 text has the character '" + std::string(1, c) + "'; pass valid base64");
    bits = bits << 6 | static_cast<std::uint32_t>(v);
    if (++count == 4) {
      out += static_cast<char>(bits >> 16);
      out += static_cast<char>((bits >> 8) & 0xFF);
      out += static_cast<char>(bits & 0xFF);
      bits = 0;
      count = 0;
    }
  }
  if (count == 2) out += static_cast<char>(bits >> 4);
  if (count == 3) {
    out += static_cast<char>(bits >> 10);
    out += static_cast<char>((bits >> 2) & 0xFF);
  }
  return out;
}

std::string data_uri(std::string_view mime, std::string_view bytes) {
  std::string uri = "data:";
  uri += mime;
  uri += ";base64,";
  uri += base64_encode(bytes);
  return uri;
}

std::string inline_svg(std::string_view svg, std::string_view id_prefix, std::string_view what) {
  return SvgRewriter(svg, id_prefix, what).run();
}

PixelSize png_size(std::string_view png, std::string_view what) {
  static constexpr std::string_view k_signature = "\x89PNG\r\n\x1a\n";
  if (png.size() < 24 || png.substr(0, 8) != k_signature || png.substr(12, 4) != "IHDR") {
    throw Error(std::string(what) + " is not a PNG file (" + std::to_string(png.size()) +
                " bytes, no PNG signature and IHDR chunk); pass the bytes of a .png file");
  }
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  const std::uint32_t w = be32(16), h = be32(20);
  if (w == 0 || h == 0 || w > 1u << 30 || h > 1u << 30) {
    throw Error(std::string(what) + " is a PNG of invalid size " + std::to_string(w) + "x" +
                std::to_string(h) + "; pass the bytes of a valid .png file");
  }
  return {static_cast<int>(w), static_cast<int>(h)};
}

void check_mp4(std::string_view mp4, std::string_view what) {
  if (mp4.size() < 12 || mp4.substr(4, 4) != "ftyp") {
    throw Error(std::string(what) + " is not an MP4 file (" + std::to_string(mp4.size()) +
                " bytes, no 'ftyp' box); pass the bytes of an .mp4 file");
  }
}

}  // namespace tptdg::render
