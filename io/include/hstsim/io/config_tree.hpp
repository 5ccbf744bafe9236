#pragma once
// The parsed case file as a tree that remembers where every value came from.
//
// yaml-cpp nodes are not used beyond parsing: after includes are merged and --set
// overrides applied, a value's origin can be any of several files or the command line,
// and every input error must point there (file:line:col). ConfigNode keeps that origin
// per node; the schema visitors in config_visitors.hpp read from it.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hstsim::io {

// Origin of a node: the file as the user named it (included files relative to the
// including file, as the user would type them), or the pseudo-file "--set" where the
// line is the ordinal of the override (1 = first --set) and the column the position in
// that override string. line == 0 means "the whole file" (e.g. it cannot be read).
struct Mark {
  std::string file;
  int line = 0;    // 1-based
  int column = 0;  // 1-based

  std::string str() const;  // "file:line:col", or "file" when line == 0
};

// "<mark>: <key.path>: <message>" (the key path part is left out when empty): the one
// format of every configuration error.
std::string formatError(const Mark& mark, const std::string& key_path, const std::string& message);

// Key paths: joinKey("bridge", "spans") == "bridge.spans", joinKey("", "bridge") == "bridge",
// joinIndex("bridge.spans", 2) == "bridge.spans[2]".
std::string joinKey(const std::string& path, const std::string& key);
std::string joinIndex(const std::string& path, std::size_t index);

struct ConfigNode {
  enum class Kind { kNull, kScalar, kMap, kSequence };

  Kind kind = Kind::kNull;
  Mark mark;                 // where the value starts
  std::string text;          // scalar text, verbatim (kScalar only)
  bool quoted = false;       // scalar was quoted in the source: kept so toYaml keeps "123" a string
  std::string key;           // this node's key in its parent mapping ("" otherwise)
  Mark key_mark;             // where that key is written
  std::vector<ConfigNode> children;  // mapping entries in source order, or sequence items

  bool isNull() const { return kind == Kind::kNull; }
  bool isScalar() const { return kind == Kind::kScalar; }
  bool isMap() const { return kind == Kind::kMap; }
  bool isSequence() const { return kind == Kind::kSequence; }

  // Mapping entry by key, nullptr if absent (or if this is not a mapping).
  const ConfigNode* find(std::string_view k) const;
  ConfigNode* find(std::string_view k);
};

// Block-style YAML of a node (flow style for sequences of scalars).
std::string toYaml(const ConfigNode& node);

class ConfigTree {
 public:
  // Reads case_file, merges its includes, then applies the overrides in order
  // ("key.path=value", value as YAML flow text). Throws InputError.
  static ConfigTree load(const std::filesystem::path& case_file,
                         const std::vector<std::string>& overrides = {});

  // The same from text; source_name names it in marks, and includes are relative to it.
  static ConfigTree parse(const std::string& yaml_text, const std::string& source_name,
                          const std::vector<std::string>& overrides = {});

  // Always a mapping (an empty document is an empty mapping).
  const ConfigNode& root() const { return root_; }

  // The merged tree: includes resolved, overrides applied. Parsing it again gives the
  // same values (marks then point into the new text).
  std::string toYaml() const { return io::toYaml(root_); }

 private:
  ConfigNode root_;
};

}  // namespace hstsim::io
