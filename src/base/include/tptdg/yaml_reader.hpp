#pragma once
/// \file
/// Strict reading of YAML mappings: every key is read once, a missing key, a wrong type or an
/// unknown key throws tptdg::Error with "FILE:LINE:COLUMN: ..." and the fix.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "tptdg/vec2.hpp"

namespace tptdg {

/// Loads a YAML document from a file; a missing file or a syntax error throws tptdg::Error.
YAML::Node load_yaml_file(const std::string& path);

/// Loads a YAML document from text; `source` names it in messages.
YAML::Node load_yaml_text(const std::string& text, const std::string& source);

/// The checks yaml-cpp does not make, which both loaders run on the whole tree before anything
/// reads it: limits::yaml_depth, yaml_list_length and yaml_nodes, keys that are not plain names,
/// and duplicate keys (yaml-cpp would keep the first). Throws tptdg::Error with FILE:LINE:COLUMN.
void check_yaml_tree(const YAML::Node& root, const std::string& source);

/// A YAML mapping being read. Reads mark keys as used; finish() rejects the keys never read, so a
/// misspelt key is an error instead of silently ignored.
class YamlMap {
 public:
  /// `path` is the dotted location used in messages ("pursuer", "figure.legend").
  YamlMap(YAML::Node node, std::string source, std::string path);

  bool has(const std::string& key) const;
  /// A required number; integers are accepted. Non-finite values are rejected.
  double number(const std::string& key);
  std::optional<double> optional_number(const std::string& key);
  /// A required `[x, y]` pair of finite numbers.
  Vec2 point(const std::string& key);
  std::optional<Vec2> optional_point(const std::string& key);
  std::string string(const std::string& key);
  std::optional<std::string> optional_string(const std::string& key);
  bool boolean(const std::string& key);
  std::optional<bool> optional_boolean(const std::string& key);
  /// A required list of finite numbers.
  std::vector<double> numbers(const std::string& key);
  /// A required list of `[x, y]` pairs of finite numbers.
  std::vector<Vec2> points(const std::string& key);
  /// A nested mapping, read with the same rules.
  YamlMap map(const std::string& key);
  std::optional<YamlMap> optional_map(const std::string& key);
  /// The raw node of a key (marks it as used); for values that are one of several shapes.
  YAML::Node node(const std::string& key);
  /// Keys present in the mapping, in file order.
  std::vector<std::string> keys() const;

  /// Throws for the first key never read, naming the keys that were expected.
  void finish() const;

  /// "FILE:LINE:COLUMN" of this mapping, for messages about it.
  std::string where() const;
  /// "FILE:LINE:COLUMN" of a node inside this file.
  std::string where(const YAML::Node& n) const;
  const std::string& path() const { return path_; }

  /// Throws tptdg::Error "FILE:LINE:COLUMN: <path>.<key>: <message>".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node required(const std::string& key);
  std::string key_path(const std::string& key) const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
  mutable std::vector<std::string> read_;
};

}  // namespace tptdg
