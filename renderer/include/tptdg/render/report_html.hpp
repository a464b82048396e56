#pragma once
/// \file
/// Building blocks of the self-contained report page: escaping, base64 data URIs, inline SVG with
/// page-unique ids, and sniffing of embedded PNG and MP4 bytes.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tptdg::render {

/// `text` with & < > " ' replaced by character references, safe in element text and attributes.
std::string html_escape(std::string_view text);

/// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string base64_encode(std::string_view bytes);

/// The bytes encoded in base64 `text` (padding optional); throws tptdg::Error on a character
/// outside the alphabet.
std::string base64_decode(std::string_view text);

/// A data: URI of `bytes` with the media type `mime`, e.g. "data:image/png;base64,iVBO...".
std::string data_uri(std::string_view mime, std::string_view bytes);

/// The SVG document `svg` as markup to inline in HTML: the XML declaration, doctype and comments
/// before the root are dropped; every id gets `id_prefix` in front, and so does every reference to
/// one (href="#id", xlink:href="#id", url(#id) in attributes and <style>, aria-labelledby), so two
/// Cairo SVGs that both define "glyph0-1" no longer clash. Throws tptdg::Error, naming `what`, if
/// there is no <svg> root element, a tag is unterminated, or a reference leaves the document
/// (anything but "#id" or a data: URI), since the page must load nothing from outside.
std::string inline_svg(std::string_view svg, std::string_view id_prefix, std::string_view what);

/// Width and height in pixels of a PNG.
struct PixelSize {
  int width = 0;
  int height = 0;
};

/// The size in the IHDR chunk of the PNG file contents `png`; throws tptdg::Error naming `what`
/// if the bytes are not a PNG.
PixelSize png_size(std::string_view png, std::string_view what);

/// Throws tptdg::Error naming `what` unless `mp4` starts with an ISO base media "ftyp" box.
void check_mp4(std::string_view mp4, std::string_view what);

/// The bytes of `data` viewed as characters, for the functions above.
inline std::string_view as_chars(const std::vector<std::uint8_t>& data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

}  // namespace tptdg::render
