#include "report_template.hpp"

#include <algorithm>
#include <set>

#include "tptdg/error.hpp"

namespace tptdg::render::detail {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

int line_at(const std::string& text, std::size_t pos, std::size_t& counted_to, int& line) {
  for (; counted_to < pos && counted_to < text.size(); ++counted_to)
    line += text[counted_to] == '\n';
  return line;
}

std::string tag_text(const Tag& tag) {
  if (tag.triple) return "{{{" + tag.name + "}}}";
  if (tag.type == 0) return "{{" + tag.name + "}}";
  return std::string("{{") + tag.type + tag.name + "}}";
}

const char* kind_name(NameKind kind) {
  switch (kind) {
    case NameKind::text:
      return "text";
    case NameKind::markup:
      return "markup";
    case NameKind::flag:
      return "a flag";
    case NameKind::number:
      return "a number";
    case NameKind::map:
      return "an object";
    case NameKind::list:
      return "a list";
  }
  return "?";
}

// A context on the mustache stack: the fields of an object or list item, or a scalar pushed by a
// section over text, a number or a flag (which provides only {{.}}).
struct Frame {
  const Schema* schema = nullptr;  // null for a scalar frame
  NameKind scalar = NameKind::text;
  std::string section;  // the name that opened it, empty for the root
  std::string file;
  int line = 0;
};

class Checker {
 public:
  Checker(const std::map<std::string, std::string>& files, std::string source)
      : files_(files), source_(std::move(source)) {}

  void check_file(const std::string& file, std::vector<Frame>& stack) {
    const auto found = files_.find(file);
    if (found == files_.end()) throw Error("no template '" + file + "' in " + source_);
    include_chain_.push_back(file);
    const std::size_t base = stack.size();
    for (const Tag& tag : scan_tags(found->second, file)) {
      const std::string where = "template '" + file + "' line " + std::to_string(tag.line);
      switch (tag.type) {
        case 0:
        case '&':
          check_variable(tag, where, stack);
          break;
        case '#':
        case '^':
          open_section(tag, where, file, stack);
          break;
        case '/':
          close_section(tag, where, stack, base);
          break;
        case '>':
          include(tag, where, stack);
          break;
        default:
          break;
      }
    }
    if (stack.size() > base) {
      const Frame& open = stack.back();
      throw Error("template '" + file + "' line " + std::to_string(open.line) + " opens {{#" +
                  open.section + "}} but never closes it; add {{/" + open.section + "}}");
    }
    include_chain_.pop_back();
  }

 private:
  // Resolves a possibly dotted name the way mustache does: the first part up the stack, the rest
  // inside it. Returns null if unknown.
  const Schema* resolve(const std::string& name, const std::vector<Frame>& stack) const {
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const std::size_t dot = name.find('.', start);
      parts.push_back(
          name.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    const Schema* node = nullptr;
    for (auto it = stack.rbegin(); it != stack.rend() && node == nullptr; ++it) {
      if (it->schema == nullptr) continue;
      const auto f = it->schema->fields.find(parts[0]);
      if (f != it->schema->fields.end()) node = &f->second;
    }
    for (std::size_t k = 1; k < parts.size() && node != nullptr; ++k) {
      if (node->kind != NameKind::map) return nullptr;
      const auto f = node->fields.find(parts[k]);
      node = f == node->fields.end() ? nullptr : &f->second;
    }
    return node;
  }

  [[noreturn]] void unknown(const Tag& tag, const std::string& where,
                            const std::vector<Frame>& stack) const {
    std::set<std::string> names;
    for (const Frame& frame : stack) {
      if (frame.schema == nullptr) continue;
      for (const auto& [key, value] : frame.schema->fields) names.insert(key);
    }
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw Error(where + " uses " + tag_text(tag) +
                ", which the report does not provide; the available names are " + list);
  }

  void check_variable(const Tag& tag, const std::string& where, const std::vector<Frame>& stack) {
    NameKind kind;
    if (tag.name == ".") {
      if (stack.empty() || stack.back().schema != nullptr) {
        throw Error(where + " uses " + tag_text(tag) +
                    " outside a section over a value; name the field instead");
      }
      kind = stack.back().scalar;
    } else {
      const Schema* node = resolve(tag.name, stack);
      if (node == nullptr) unknown(tag, where, stack);
      kind = node->kind;
    }
    const bool escaped = tag.type == 0;
    if (kind == NameKind::map || kind == NameKind::list) {
      throw Error(where + " prints " + tag_text(tag) + ", but it is " + kind_name(kind) +
                  "; open it as a section, {{#" + tag.name + "}}...{{/" + tag.name + "}}");
    }
    if (kind == NameKind::markup && escaped) {
      throw Error(where + " escapes " + tag_text(tag) + ", but it is markup; write {{{" + tag.name +
                  "}}} so it is inserted as is");
    }
    if (kind == NameKind::text && !escaped) {
      throw Error(where + " inserts " + tag_text(tag) +
                  " unescaped, but it is text and may contain '<' or '&'; write {{" + tag.name +
                  "}}");
    }
  }

  void open_section(const Tag& tag, const std::string& where, const std::string& file,
                    std::vector<Frame>& stack) {
    const Schema* node = resolve(tag.name, stack);
    if (node == nullptr) unknown(tag, where, stack);
    Frame frame;
    frame.section = tag.name;
    frame.file = file;
    frame.line = tag.line;
    if (tag.type == '#' && (node->kind == NameKind::map || node->kind == NameKind::list)) {
      frame.schema = node;
    } else {
      frame.scalar = node->kind;  // inverted sections and scalar sections push no new names
    }
    stack.push_back(frame);
  }

  void close_section(const Tag& tag, const std::string& where, std::vector<Frame>& stack,
                     std::size_t base) {
    if (stack.size() <= base) {
      throw Error(where + " closes {{/" + tag.name + "}}, which is not open; remove it");
    }
    if (stack.back().section != tag.name) {
      throw Error(where + " closes {{/" + tag.name + "}}, but the open section is {{#" +
                  stack.back().section + "}} from line " + std::to_string(stack.back().line) +
                  "; close that first");
    }
    stack.pop_back();
  }

  void include(const Tag& tag, const std::string& where, std::vector<Frame>& stack) {
    const std::string file = tag.name + ".mustache";
    if (files_.count(file) == 0) {
      throw Error(where + " includes {{>" + tag.name + "}}, but " + source_ + " has no '" + file +
                  "'; add the file or remove the include");
    }
    // A partial that includes itself (directly or not) recurses at render time over data; its
    // names were checked on the first visit.
    if (std::count(include_chain_.begin(), include_chain_.end(), file) > 0) return;
    check_file(file, stack);
  }

  const std::map<std::string, std::string>& files_;
  std::string source_;
  std::vector<std::string> include_chain_;
};

}  // namespace

std::vector<Tag> scan_tags(const std::string& text, const std::string& file) {
  std::vector<Tag> tags;
  std::string open = "{{", close = "}}";
  std::size_t pos = 0, counted = 0;
  int line = 1;
  for (;;) {
    const std::size_t start = text.find(open, pos);
    if (start == std::string::npos) break;
    const int tag_line = line_at(text, start, counted, line);
    std::size_t body = start + open.size();
    const bool triple = open == "{{" && body < text.size() && text[body] == '{';
    const std::string this_close = triple ? "}" + close : close;
    if (triple) ++body;
    std::size_t end = text.find(this_close, body);
    // "{{=<% %>=}}": the body ends with '=' before the closing delimiter.
    if (!triple && body < text.size() && text[body] == '=') end = text.find("=" + close, body + 1);
    if (end == std::string::npos) {
      throw Error("template '" + file + "' line " + std::to_string(tag_line) +
                  " opens a tag with '" + open + "' that is never closed with '" + close +
                  "'; close it or remove it");
    }
    std::string inner = text.substr(body, end - body);
    pos = end + this_close.size();
    if (!triple && !inner.empty() && inner[0] == '=') {
      pos = end + 1 + close.size();
      const std::string spec = trim(inner.substr(1));
      const std::size_t space = spec.find_first_of(" \t");
      if (space == std::string::npos) {
        throw Error("template '" + file + "' line " + std::to_string(tag_line) +
                    " sets delimiters with '" + spec + "'; write {{=<% %>=}}");
      }
      open = trim(spec.substr(0, space));
      close = trim(spec.substr(space));
      continue;
    }
    Tag tag;
    tag.line = tag_line;
    tag.triple = triple;
    if (triple) {
      tag.type = '&';
    } else if (!inner.empty() && std::string("&#^/>!").find(inner[0]) != std::string::npos) {
      tag.type = inner[0];
      inner.erase(0, 1);
    }
    if (tag.type == '!') continue;
    tag.name = trim(inner);
    if (tag.name.empty()) {
      throw Error("template '" + file + "' line " + std::to_string(tag_line) +
                  " has an empty tag; name a field or remove it");
    }
    tags.push_back(std::move(tag));
  }
  return tags;
}

void check_template_names(const std::map<std::string, std::string>& files,
                          const std::string& root_file, const Schema& root,
                          const std::string& source) {
  Checker checker(files, source);
  std::vector<Frame> stack{Frame{&root, NameKind::map, "", root_file, 0}};
  checker.check_file(root_file, stack);
}

}  // namespace tptdg::render::detail
