#pragma once
// Private: a mustache tag scanner and a checker that walks templates against the names a report
// provides. mstch renders an unknown {{name}} as nothing; this turns that into an error.

#include <map>
#include <string>
#include <vector>

namespace tptdg::render::detail {

/// What a name holds, which decides how a template may use it.
enum class NameKind {
  text,    ///< plain text: {{name}} (escaped) only
  markup,  ///< HTML, SVG, CSS or a data: URI: {{{name}}} or {{&name}} only
  flag,    ///< a boolean: sections, or printed either way
  number,  ///< an integer: printed either way, or as a section
  map,     ///< an object: a section opens it; `fields` lists its names
  list,    ///< a list of objects: a section repeats over it; `fields` lists the items' names
};

/// The names a context provides and what each holds.
struct Schema {
  NameKind kind = NameKind::map;
  std::map<std::string, Schema> fields;
};

/// One mustache tag.
struct Tag {
  char type = 0;  ///< 0 escaped variable, '&' unescaped ({{{ }}} or {{& }}), '#', '^', '/', '>'
  std::string name;
  int line = 0;
  bool triple = false;  ///< written {{{name}}}
};

/// The tags of `text` in order, comments and delimiter changes consumed; throws tptdg::Error
/// naming `file` and the line of an unterminated tag.
std::vector<Tag> scan_tags(const std::string& text, const std::string& file);

/// Throws tptdg::Error unless every tag of `root_file` and of the partials it includes uses a name
/// `root` provides, the way its kind allows, and sections balance.
void check_template_names(const std::map<std::string, std::string>& files,
                          const std::string& root_file, const Schema& root,
                          const std::string& source);

}  // namespace tptdg::render::detail
