#include "tptdg/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/input_file.hpp"
#include "tptdg/limits.hpp"

namespace tptdg {
namespace {

std::string location(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "empty";
    default: return "undefined";
  }
}

// Edit distance, to recognise a misspelt key.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// A mapping key as text; a key that is a list or mapping (`? [a, b]`) is refused.
std::string key_text(const YAML::Node& key, const std::string& source) {
  if (!key.IsScalar()) throw Error(location(source, key.Mark()) + ": a key must be a plain name, found " + type_name(key));
  return key.Scalar();
}

// Aliases share nodes, so the walk counts what it visits: `*a` lists of `*a` lists are bounded too.
void check_tree(const YAML::Node& n, const std::string& source, int depth, double& nodes) {
  const auto check = [&](const limits::Limit& limit, double value, const char* what, const char* fix) {
    if (!limits::within(limit, value)) throw Error(limits::message(limit, value, location(source, n.Mark()) + ": " + what, fix));
  };
  check(limits::yaml_nodes, ++nodes, "values in the file (aliases counted each time)", "make the file smaller");
  if (!n.IsMap() && !n.IsSequence()) return;
  check(limits::yaml_depth, depth, "nesting", "flatten the file");
  check(limits::yaml_list_length, static_cast<double>(n.size()), "length", "shorten the list");
  if (n.IsSequence()) {
    for (const auto& item : n) check_tree(item, source, depth + 1, nodes);
    return;
  }
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const std::string key = key_text(kv.first, source);
    if (!seen.insert(key).second) {
      throw Error(location(source, kv.first.Mark()) + ": duplicate key " + quote_input(key) + "; keep one of them");
    }
    check_tree(kv.second, source, depth + 1, nodes);
  }
}

// Where each document of a stream starts, without building it. yaml-cpp 0.7 (Debian 12) never ends
// LoadAll on a stray ',' at the top level: its parser reports an empty document without consuming
// the token, again and again, allocating as it goes (yaml-cpp #1040, fixed upstream by #1319). A
// document that starts where the one before it started is that stuck token, a syntax error.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Refuses a second document and the stuck parser above; reads at most two document starts.
void check_one_document(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
  }
  if (starts.marks.size() < 2) return;
  const YAML::Mark& second = starts.marks[1];
  if (second.pos == starts.marks[0].pos) {
    const std::size_t at = static_cast<std::size_t>(std::max(second.pos, 0));
    throw Error(location(source, second) + ": YAML syntax error: unexpected " + quote_input(text.substr(at, 1)) +
                "; remove it or quote the value it belongs to");
  }
  throw Error(location(source, second) + ": a second YAML document starts here; put everything in one document");
}

YAML::Node parse(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    check_one_document(text, source);
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(location(source, e.mark) + ": YAML syntax error: " + e.msg);
  }
  check_yaml_tree(root, source);
  return root;
}

}  // namespace

void check_yaml_tree(const YAML::Node& root, const std::string& source) {
  double nodes = 0;
  check_tree(root, source, 1, nodes);
}

YAML::Node load_yaml_file(const std::string& path) { return parse(read_input_file(path), escape_control(path)); }

YAML::Node load_yaml_text(const std::string& text, const std::string& source) {
  return parse(text, source);
}

YamlMap::YamlMap(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw Error(location(source_, node_.Mark()) + ": " + (path_.empty() ? "document" : path_) +
                " must be a mapping of keys to values, found " + type_name(node_));
  }
}

std::string YamlMap::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlMap::where() const { return location(source_, node_.Mark()); }
std::string YamlMap::where(const YAML::Node& n) const { return location(source_, n.Mark()); }

void YamlMap::fail(const std::string& key, const std::string& message) const {
  const YAML::Node n = node_[key];
  throw Error((n ? where(n) : where()) + ": " + key_path(key) + ": " + message);
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(key_text(kv.first, source_));
  return out;
}

YAML::Node YamlMap::required(const std::string& key) {
  if (!has(key)) {
    for (const auto& kv : node_) {
      const std::string other = key_text(kv.first, source_);
      if (edit_distance(other, key) <= 2) {
        throw Error(where(kv.first) + ": " + (path_.empty() ? "document" : path_) + ": unknown key " +
                    quote_input(other) + "; did you mean '" + key + "'?");
      }
    }
    throw Error(where() + ": " + (path_.empty() ? "document" : path_) + ": missing key '" + key + "'; add it");
  }
  return node(key);
}

YAML::Node YamlMap::node(const std::string& key) {
  read_.push_back(key);
  return node_[key];
}

double YamlMap::number(const std::string& key) {
  const YAML::Node n = required(key);
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    fail(key, std::string("expected a number, found ") +
                  (n.IsScalar() ? quote_input(n.Scalar()) : type_name(n)));
  }
  if (!std::isfinite(v)) fail(key, "expected a finite number, found " + quote_input(n.Scalar()));
  return v;
}

std::optional<double> YamlMap::optional_number(const std::string& key) {
  read_.push_back(key);  // an optional key is still an expected one
  if (!has(key)) return std::nullopt;
  return number(key);
}

std::vector<double> YamlMap::numbers(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, std::string("expected a list of numbers, found ") + type_name(n));
  std::vector<double> out;
  for (const auto& item : n) {
    double v = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
      throw Error(where(item) + ": " + key_path(key) + ": expected a finite number, found " +
                  (item.IsScalar() ? quote_input(item.Scalar()) : type_name(item)));
    }
    out.push_back(v);
  }
  return out;
}

Vec2 YamlMap::point(const std::string& key) {
  const std::vector<double> v = numbers(key);
  if (v.size() != 2) {
    fail(key, "expected a point [x, y], found a list of " + std::to_string(v.size()) + " numbers");
  }
  return {v[0], v[1]};
}

std::vector<Vec2> YamlMap::points(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, std::string("expected a list of points [[x, y], ...], found ") + type_name(n));
  std::vector<Vec2> out;
  for (const auto& item : n) {
    double x = 0.0, y = 0.0;
    const bool pair = item.IsSequence() && item.size() == 2 && item[0].IsScalar() && item[1].IsScalar() &&
                      YAML::convert<double>::decode(item[0], x) && YAML::convert<double>::decode(item[1], y);
    if (!pair || !std::isfinite(x) || !std::isfinite(y)) {
      throw Error(where(item) + ": " + key_path(key) + ": expected a point [x, y] of finite numbers, found " +
                  (item.IsScalar() ? quote_input(item.Scalar()) : type_name(item)));
    }
    out.emplace_back(x, y);
  }
  return out;
}

std::optional<Vec2> YamlMap::optional_point(const std::string& key) {
  read_.push_back(key);  // an optional key is still an expected one
  if (!has(key)) return std::nullopt;
  return point(key);
}

std::string YamlMap::string(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, std::string("expected a string, found ") + type_name(n));
  return n.Scalar();
}

std::optional<std::string> YamlMap::optional_string(const std::string& key) {
  read_.push_back(key);  // an optional key is still an expected one
  if (!has(key)) return std::nullopt;
  return string(key);
}

bool YamlMap::boolean(const std::string& key) {
  const YAML::Node n = required(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    fail(key, std::string("expected true or false, found ") +
                  (n.IsScalar() ? quote_input(n.Scalar()) : type_name(n)));
  }
  return v;
}

std::optional<bool> YamlMap::optional_boolean(const std::string& key) {
  read_.push_back(key);  // an optional key is still an expected one
  if (!has(key)) return std::nullopt;
  return boolean(key);
}

YamlMap YamlMap::map(const std::string& key) { return YamlMap(required(key), source_, key_path(key)); }

std::optional<YamlMap> YamlMap::optional_map(const std::string& key) {
  read_.push_back(key);  // an optional key is still an expected one
  if (!has(key)) return std::nullopt;
  return map(key);
}

void YamlMap::finish() const {
  std::vector<std::string> expected = read_;
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first, source_);
    if (std::find(read_.begin(), read_.end(), key) != read_.end()) continue;
    std::string list;
    for (const auto& e : expected) list += (list.empty() ? "" : ", ") + e;
    throw Error(where(kv.first) + ": unknown key " + quote_input(key) + " in " +
                (path_.empty() ? "the document" : "'" + path_ + "'") +
                (list.empty() ? "; remove it" : " (expected one of: " + list + ")"));
  }
}

}  // namespace tptdg
