#include "tptdg/render/latex_text.hpp"

#include <cstdint>
#include <cstdio>
#include <map>
#include <vector>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

// One character of the markup with the styles of the tags open round it.
struct Glyph {
  char32_t c = 0;
  bool italic = false;
  bool bold = false;
  int script = 0;  // 0 baseline, -1 subscript, +1 superscript
};

std::string utf8(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

// Decodes one UTF-8 character at `i` (advancing it); malformed bytes read as U+FFFD.
char32_t decode(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = byte(i);
  int extra = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
  if (extra < 0 || i + extra >= s.size()) {
    ++i;
    return 0xFFFD;
  }
  char32_t c = extra == 0 ? b : (b & (0x3F >> extra));
  for (int k = 1; k <= extra; ++k) c = (c << 6) | (byte(i + k) & 0x3F);
  i += extra + 1;
  return c;
}

std::vector<Glyph> parse_markup(std::string_view m) {
  std::vector<Glyph> out;
  int italic = 0, bold = 0, script = 0;
  std::size_t i = 0;
  while (i < m.size()) {
    if (m[i] == '<') {
      const std::size_t end = m.find('>', i);
      if (end == std::string_view::npos) throw Error("bad markup '" + std::string(m) + "': a '<' without '>'");
      std::string_view tag = m.substr(i + 1, end - i - 1);
      const bool closing = !tag.empty() && tag.front() == '/';
      if (closing) tag.remove_prefix(1);
      tag = tag.substr(0, tag.find(' '));
      const int step = closing ? -1 : 1;
      if (tag == "i") italic += step;
      else if (tag == "b") bold += step;
      else if (tag == "sub") script -= step;
      else if (tag == "sup") script += step;
      // Other tags (span) carry no meaning a LaTeX label keeps.
      i = end + 1;
      continue;
    }
    char32_t c = 0;
    if (m[i] == '&') {
      const std::size_t end = m.find(';', i);
      const std::string_view entity = m.substr(i + 1, end == std::string_view::npos ? 0 : end - i - 1);
      static const std::map<std::string_view, char32_t> k_entities{
          {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
      if (const auto it = k_entities.find(entity); it != k_entities.end()) {
        c = it->second;
      } else if (entity.size() > 1 && entity[0] == '#') {
        const bool hex = entity[1] == 'x';
        const std::string digits(entity.substr(hex ? 2 : 1));
        std::size_t used = 0;
        unsigned long code = 0;
        try {
          code = std::stoul(digits, &used, hex ? 16 : 10);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != digits.size() || code > 0x10FFFF) {
          throw Error("bad markup '" + std::string(m) + "': bad character reference '&" + std::string(entity) + ";'");
        }
        c = static_cast<char32_t>(code);
      } else {
        throw Error("bad markup '" + std::string(m) + "': unknown entity '&" + std::string(entity) + ";'");
      }
      i = end + 1;
    } else {
      c = decode(m, i);
    }
    out.push_back({c, italic > 0, bold > 0, script < 0 ? -1 : (script > 0 ? 1 : 0)});
  }
  return out;
}

// Characters that are mathematics wherever they appear.
const std::map<char32_t, std::string>& math_symbols() {
  static const std::map<char32_t, std::string> k{
      {U'−', "-"}, {U'∈', "\\in "}, {U'∉', "\\notin "}, {U'ℛ', "\\mathcal{R}"}, {U'†', "\\dagger "},
      {U'‡', "\\ddagger "}, {U'×', "\\times "}, {U'±', "\\pm "}, {U'∇', "\\nabla "}, {U'·', "\\cdot "},
      {U'≤', "\\leq "}, {U'≥', "\\geq "}, {U'≠', "\\neq "}, {U'≈', "\\approx "}, {U'∞', "\\infty "},
      {U'∂', "\\partial "}, {U'′', "'"}, {U'°', "^{\\circ}"}, {U'→', "\\to "}, {U'∅', "\\emptyset "},
      {U'α', "\\alpha "}, {U'β', "\\beta "}, {U'γ', "\\gamma "}, {U'δ', "\\delta "},
      {U'ε', "\\varepsilon "}, {U'ζ', "\\zeta "}, {U'η', "\\eta "}, {U'θ', "\\theta "},
      {U'κ', "\\kappa "}, {U'λ', "\\lambda "}, {U'μ', "\\mu "}, {U'ν', "\\nu "}, {U'ξ', "\\xi "},
      {U'π', "\\pi "}, {U'ρ', "\\rho "}, {U'σ', "\\sigma "}, {U'τ', "\\tau "}, {U'φ', "\\varphi "},
      {U'χ', "\\chi "}, {U'ψ', "\\psi "}, {U'ω', "\\omega "}, {U'Γ', "\\Gamma "}, {U'Δ', "\\Delta "},
      {U'Θ', "\\Theta "}, {U'Λ', "\\Lambda "}, {U'Π', "\\Pi "}, {U'Σ', "\\Sigma "}, {U'Φ', "\\Phi "},
      {U'Ψ', "\\Psi "}, {U'Ω', "\\Omega "}, {U'…', "\\ldots "}};
  return k;
}

// Text-mode forms of the non-ASCII characters that are not mathematics.
const std::map<char32_t, std::string>& text_symbols() {
  static const std::map<char32_t, std::string> k{
      {U'–', "--"}, {U'—', "---"}, {U'‘', "`"}, {U'’', "'"}, {U'“', "``"}, {U'”', "''"},
      {0x00A0, "~"}, {0x2009, "\\,"}, {0x202F, "\\,"}, {U'é', "\\'e"}, {U'è', "\\`e"}};
  return k;
}

bool letter(char32_t c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool digit(char32_t c) { return c >= '0' && c <= '9'; }

// ASCII characters that join the mathematics next to them: "x<sub>P</sub>(0)" is one formula.
bool joins_math(char32_t c) {
  return digit(c) || c == '(' || c == ')' || c == '[' || c == ']' || c == '*' || c == '\'' || c == '.' ||
         c == '+' || c == '/' || c == '=' || c == '-';
}

bool is_math(const Glyph& g) { return g.italic || g.script != 0 || math_symbols().count(g.c) > 0; }

std::string no_latex(char32_t c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(c));
  return std::string("no LaTeX for the character '") + utf8(c) + "' (" + buf + ")";
}

std::string text_char(char32_t c) {
  switch (c) {
    case '\\': return "\\textbackslash{}";
    case '{': return "\\{";
    case '}': return "\\}";
    case '$': return "\\$";
    case '&': return "\\&";
    case '#': return "\\#";
    case '%': return "\\%";
    case '_': return "\\_";
    case '^': return "\\^{}";
    case '~': return "\\~{}";
    case '<': return "$<$";
    case '>': return "$>$";
    case '|': return "$|$";
    default: break;
  }
  if (c < 0x80) return std::string(1, static_cast<char>(c));
  if (const auto it = text_symbols().find(c); it != text_symbols().end()) return it->second;
  throw Error(no_latex(c));
}

// One character inside math; upright letters are grouped by the caller.
std::string math_char(const Glyph& g) {
  if (const auto it = math_symbols().find(g.c); it != math_symbols().end()) return it->second;
  if (letter(g.c) && g.italic && g.bold) return std::string("\\mbox{\\boldmath$") + static_cast<char>(g.c) + "$}";
  if (g.c == '*' && g.script == 0) return "^{*}";
  switch (g.c) {
    case '{': return "\\{";
    case '}': return "\\}";
    case '%': return "\\%";
    case '&': return "\\&";
    case '#': return "\\#";
    case '_': return "\\_";
    case '$': return "\\$";
    case '\\': return "\\backslash ";
    case '~': return "\\sim ";
    case ' ': return "\\ ";
    default: break;
  }
  if (g.c < 0x80) return std::string(1, static_cast<char>(g.c));
  throw Error(no_latex(g.c));
}

// Math for glyphs [b, e) at one script level: runs of upright letters in \mathrm (\mathbf).
std::string math_run(const std::vector<Glyph>& gs, std::size_t b, std::size_t e) {
  std::string out;
  std::size_t i = b;
  while (i < e) {
    if (letter(gs[i].c) && !gs[i].italic) {
      const bool bold = gs[i].bold;
      std::size_t j = i;
      std::string word;
      while (j < e && letter(gs[j].c) && !gs[j].italic && gs[j].bold == bold) word += static_cast<char>(gs[j++].c);
      out += (bold ? "\\mathbf{" : "\\mathrm{") + word + "}";
      i = j;
    } else {
      out += math_char(gs[i++]);
    }
  }
  // A command's separating space before a closing brace or '$' is noise.
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// A whole formula: baseline glyphs, with each run of sub- or superscript glyphs in _{} or ^{}.
std::string formula(const std::vector<Glyph>& gs, std::size_t b, std::size_t e) {
  std::string out;
  std::size_t i = b;
  while (i < e) {
    std::size_t j = i;
    while (j < e && gs[j].script == gs[i].script) ++j;
    const std::string run = math_run(gs, i, j);
    if (gs[i].script == 0) out += run;
    else out += (gs[i].script < 0 ? "_{" : "^{") + run + "}";
    i = j;
  }
  return out;
}

}  // namespace

std::string markup_to_latex(std::string_view markup) {
  const std::vector<Glyph> gs = parse_markup(markup);
  std::vector<bool> math(gs.size());
  for (std::size_t i = 0; i < gs.size(); ++i) math[i] = is_math(gs[i]);
  // Joining characters next to a formula (no space between) belong to it, both ways.
  for (std::size_t i = 1; i < gs.size(); ++i) {
    if (!math[i] && math[i - 1] && joins_math(gs[i].c)) math[i] = true;
  }
  for (std::size_t i = gs.size(); i-- > 1;) {
    if (!math[i - 1] && math[i] && joins_math(gs[i - 1].c) && gs[i - 1].c != '(') math[i - 1] = true;
  }
  std::string out;
  std::size_t i = 0;
  try {
    while (i < gs.size()) {
      std::size_t j = i;
      while (j < gs.size() && math[j] == math[i] && (math[i] || gs[j].bold == gs[i].bold)) ++j;
      if (math[i]) {
        out += "$" + formula(gs, i, j) + "$";
      } else {
        std::string text;
        for (std::size_t k = i; k < j; ++k) text += text_char(gs[k].c);
        out += gs[i].bold ? "\\textbf{" + text + "}" : text;
      }
      i = j;
    }
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + " in the label '" + std::string(markup) +
                "'; give the label its LaTeX under latex: labels: in the style");
  }
  return out;
}

void check_latex_text(std::string_view latex, const std::string& what) {
  int depth = 0;
  int dollars = 0;
  for (std::size_t i = 0; i < latex.size(); ++i) {
    const char c = latex[i];
    if (c == '\\') {
      ++i;  // an escaped character (\{, \}, \$) is text
      continue;
    }
    if (c == '{') ++depth;
    if (c == '}' && --depth < 0) {
      throw Error(what + ": the LaTeX '" + std::string(latex) + "' closes a '}' at character " +
                  std::to_string(i + 1) + " that no '{' opened; balance its braces");
    }
    if (c == '$') ++dollars;
  }
  if (depth > 0) {
    throw Error(what + ": the LaTeX '" + std::string(latex) + "' leaves " + std::to_string(depth) +
                " '{' unclosed; balance its braces");
  }
  if (dollars % 2 != 0) {
    throw Error(what + ": the LaTeX '" + std::string(latex) + "' has an odd number of '$'; close its math");
  }
}

}  // namespace tptdg::render
