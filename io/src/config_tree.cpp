#include "hstsim/io/config_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "hstsim/core/error.hpp"

namespace hstsim::io {

namespace fs = std::filesystem;

std::string Mark::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string formatError(const Mark& mark, const std::string& key_path, const std::string& message) {
  return mark.str() + ": " + (key_path.empty() ? "" : key_path + ": ") + message;
}

std::string joinKey(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Appends one piece at a time: "[" + std::to_string(i) trips a GCC 12 -Wrestrict false
// positive at -O3.
std::string joinIndex(const std::string& path, std::size_t index) {
  std::string out = path;
  out += '[';
  out += std::to_string(index);
  out += ']';
  return out;
}

const ConfigNode* ConfigNode::find(std::string_view k) const {
  if (kind != Kind::kMap) return nullptr;
  for (const ConfigNode& c : children) {
    if (c.key == k) return &c;
  }
  return nullptr;
}

ConfigNode* ConfigNode::find(std::string_view k) {
  return const_cast<ConfigNode*>(std::as_const(*this).find(k));
}

namespace {

[[noreturn]] void fail(const Mark& mark, const std::string& path, const std::string& message) {
  throw InputError(formatError(mark, path, message));
}

// Anchors and aliases are expanded into copies; these bounds keep a "billion laughs"
// document from exhausting memory, and the stack depth of our recursive walks bounded.
constexpr std::size_t kMaxDepth = 64;
constexpr std::size_t kMaxNodes = 1000000;

std::size_t countNodes(const ConfigNode& n) {
  std::size_t count = 1;
  for (const ConfigNode& c : n.children) count += countNodes(c);
  return count;
}

// Builds ConfigNodes straight from parser events rather than through YAML::Node: that way
// every key keeps its own mark, an alias of an enclosing node (`&a [*a]`, a cyclic graph
// for YAML::Node) is an error instead of a stack overflow, and we drive the document loop
// ourselves (yaml-cpp 0.7's LoadAll never ends on a stray ',': jbeder/yaml-cpp#1319).
// For --set values all marks sit on one line (the override's ordinal), shifted by the
// value's position in the override string.
class Builder : public YAML::EventHandler {
 public:
  Builder(std::string file, int fixed_line, int column_offset, std::string base_path)
      : file_(std::move(file)), fixed_line_(fixed_line), column_offset_(column_offset), base_(std::move(base_path)) {}

  std::vector<ConfigNode> docs;
  std::vector<std::size_t> doc_pos;  // byte offset of each document's first node
  // Our own objections wait until yaml-cpp has seen the whole text: on a syntax error it
  // may first report odd events (an unclosed '[' opens a mapping with a complex key), and
  // its own message is the one that helps.
  std::optional<std::string> deferred;

  Mark mark(const YAML::Mark& m) const {
    if (m.is_null()) return {file_, fixed_line_ ? fixed_line_ : 1, 1 + column_offset_};
    return {file_, fixed_line_ ? fixed_line_ : m.line + 1, m.column + 1 + column_offset_};
  }
  std::string path() const {
    std::string p = base_;
    for (const Frame& f : stack_) {
      if (f.node.isSequence()) p = joinIndex(p, f.node.children.size());
      if (f.node.isMap() && f.key) p = joinKey(p, f.key->text);
    }
    return p;
  }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override { add(leaf(m, ConfigNode::Kind::kNull), anchor, m); }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor, const std::string& value) override {
    ConfigNode n = leaf(m, ConfigNode::Kind::kScalar);
    n.text = value;
    n.quoted = tag == "!" || tag == "tag:yaml.org,2002:str";  // "!" = quoted, no explicit tag
    add(std::move(n), anchor, m);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {
      defer(mark(m), path(), "alias refers to a node that contains it");
      return add(leaf(m, ConfigNode::Kind::kNull), YAML::NullAnchor, m);
    }
    nodes_ += countNodes(it->second);
    if (nodes_ > kMaxNodes) fail(mark(m), path(), "more than 1000000 values (alias expansion?)");
    ConfigNode copy = it->second;
    copy.mark = mark(m);
    add(std::move(copy), YAML::NullAnchor, m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(m, ConfigNode::Kind::kSequence, anchor);
  }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(m, ConfigNode::Kind::kMap, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    ConfigNode node;
    YAML::anchor_t anchor;
    YAML::Mark raw;
    std::optional<ConfigNode> key;  // mapping: key read, value pending
  };

  ConfigNode leaf(const YAML::Mark& m, ConfigNode::Kind kind) {
    if (++nodes_ > kMaxNodes) fail(mark(m), path(), "more than 1000000 values (alias expansion?)");
    ConfigNode n;
    n.kind = kind;
    n.mark = mark(m);
    return n;
  }
  void defer(const Mark& m, const std::string& path, const std::string& message) {
    if (!deferred) deferred = formatError(m, path, message);
  }
  void open(const YAML::Mark& m, ConfigNode::Kind kind, YAML::anchor_t anchor) {
    if (stack_.size() >= kMaxDepth) defer(mark(m), path(), "nested deeper than 64 levels");
    stack_.push_back({leaf(m, kind), anchor, m, std::nullopt});
  }
  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    add(std::move(f.node), f.anchor, f.raw);
  }
  void add(ConfigNode n, YAML::anchor_t anchor, const YAML::Mark& raw) {
    if (anchor != YAML::NullAnchor) anchors_[anchor] = n;
    if (stack_.empty()) {
      docs.push_back(std::move(n));
      doc_pos.push_back(raw.is_null() ? 0 : static_cast<std::size_t>(raw.pos));
      return;
    }
    Frame& top = stack_.back();
    if (top.node.isSequence()) {
      top.node.children.push_back(std::move(n));
    } else if (!top.key) {
      if (!n.isScalar()) {
        defer(n.mark, path(), "mapping keys must be plain names");
        n = leaf(raw, ConfigNode::Kind::kScalar);
      } else if (const ConfigNode* first = top.node.find(n.text)) {
        defer(n.mark, joinKey(path(), n.text),
              "duplicate key (first at line " + std::to_string(first->key_mark.line) + ")");
      }
      top.key = std::move(n);
    } else {
      n.key = top.key->text;
      n.key_mark = top.key->mark;
      if (n.isNull()) n.mark = n.key_mark;  // yaml-cpp marks an empty value at the next token
      top.key.reset();
      top.node.children.push_back(std::move(n));
    }
  }

  std::string file_;
  int fixed_line_;
  int column_offset_;
  std::string base_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, ConfigNode> anchors_;
  std::size_t nodes_ = 0;
};

// One YAML document (none = null). Syntax errors carry yaml-cpp's mark.
ConfigNode parseDocument(const std::string& text, Builder& b, const std::string& path) {
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    // A third call tells a second document from the parser repeating itself.
    for (int i = 0; i < 3 && parser.HandleNextDocument(b); ++i) {
    }
  } catch (const YAML::Exception& e) {
    fail(b.mark(e.mark), path, e.msg);
  }
  if (b.deferred) throw InputError(*b.deferred);
  const std::size_t n = b.docs.size();
  if (n >= 2 && b.doc_pos[n - 1] == b.doc_pos[n - 2]) {
    // yaml-cpp 0.7 reads a stray character (e.g. ',') as endless empty documents.
    const std::size_t pos = b.doc_pos[n - 1];
    fail(b.docs[n - 1].mark, path, "unexpected '" + (pos < text.size() ? text.substr(pos, 1) : "") + "'");
  }
  if (n > 1) fail(b.docs[1].mark, path, "more than one YAML document");
  if (n == 0) {
    ConfigNode empty;
    empty.mark = b.mark(YAML::Mark::null_mark());
    return empty;
  }
  return std::move(b.docs[0]);
}

ConfigNode parseFileText(const std::string& text, const std::string& file, const std::string& path) {
  Builder b(file, 0, 0, path);
  ConfigNode root = parseDocument(text, b, path);
  if (root.isNull()) root.kind = ConfigNode::Kind::kMap;  // an empty file is an empty mapping
  if (!root.isMap()) fail(root.mark, path, "expected a mapping at the top of the file");
  return root;
}

// Empty string on success, else strerror.
std::string readFile(const fs::path& p, std::string& out) {
  std::FILE* f = std::fopen(p.c_str(), "rb");
  if (!f) return std::strerror(errno);
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  const int err = std::ferror(f) ? errno : 0;  // e.g. EISDIR: fopen succeeds on a directory
  std::fclose(f);
  return err ? std::strerror(err) : "";
}

// Included keys first, own keys win: maps merge recursively, anything else replaces.
void mergeInto(ConfigNode& base, ConfigNode&& over) {
  for (ConfigNode& entry : over.children) {
    ConfigNode* old = base.find(entry.key);
    if (!old) {
      base.children.push_back(std::move(entry));
    } else if (old->isMap() && entry.isMap()) {
      mergeInto(*old, std::move(entry));
      old->mark = entry.mark;  // a missing key is then reported where the user wrote the map
      old->key_mark = entry.key_mark;
    } else {
      *old = std::move(entry);
    }
  }
}

struct Includer {
  std::vector<fs::path> chain;       // canonical, for cycle detection
  std::vector<std::string> shown;    // the same as the user names them

  static fs::path canonical(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(p, ec);
    return ec ? fs::absolute(p, ec).lexically_normal() : c;
  }

  void resolve(ConfigNode& node, const fs::path& file, const std::string& path) {
    if (node.isSequence()) {
      for (std::size_t i = 0; i < node.children.size(); ++i) {
        resolve(node.children[i], file, joinIndex(path, i));
      }
      return;
    }
    if (!node.isMap()) return;
    for (ConfigNode& child : node.children) resolve(child, file, joinKey(path, child.key));
    const ConfigNode* inc = node.find("include");
    if (!inc) return;

    const std::string inc_path = joinKey(path, "include");
    std::vector<const ConfigNode*> names;
    if (inc->isScalar()) names.push_back(inc);
    if (inc->isSequence()) {
      for (const ConfigNode& c : inc->children) names.push_back(&c);
    }
    if (names.empty() && !inc->isSequence()) {
      fail(inc->mark, inc_path, "expected a file name or a list of file names");
    }
    ConfigNode merged;
    merged.kind = ConfigNode::Kind::kMap;
    for (const ConfigNode* name : names) {
      if (!name->isScalar()) fail(name->mark, inc_path, "expected a file name");
      const fs::path target = (file.parent_path() / name->text).lexically_normal();
      const std::string target_shown = target.generic_string();
      const fs::path id = canonical(target);
      for (std::size_t i = 0; i < chain.size(); ++i) {
        if (chain[i] != id) continue;
        std::string cycle;
        for (std::size_t j = i; j < shown.size(); ++j) cycle += shown[j] + " -> ";
        fail(name->mark, inc_path, "include cycle: " + cycle + target_shown);
      }
      std::string text;
      if (std::string err = readFile(target, text); !err.empty()) {
        fail(name->mark, inc_path, target_shown + ": cannot read: " + err);
      }
      // Included keys land in this mapping, so their key paths continue from here.
      ConfigNode sub = parseFileText(text, target_shown, path);
      chain.push_back(id);
      shown.push_back(target_shown);
      resolve(sub, target, path);
      chain.pop_back();
      shown.pop_back();
      mergeInto(merged, std::move(sub));
    }
    std::erase_if(node.children, [](const ConfigNode& c) { return c.key == "include"; });
    mergeInto(merged, std::move(node));
    node.children = std::move(merged.children);
  }
};

// Every mapping in an override value, at any depth: an include there would have no
// file to be relative to, and the reader would silently skip it.
void rejectIncludes(const ConfigNode& n, const std::string& path) {
  for (std::size_t i = 0; i < n.children.size(); ++i) {
    const ConfigNode& c = n.children[i];
    if (n.isMap() && c.key == "include") fail(c.key_mark, joinKey(path, "include"), "not allowed in --set");
    rejectIncludes(c, n.isMap() ? joinKey(path, c.key) : joinIndex(path, i));
  }
}

// "a.b[2].c=value": walks (creating missing mapping keys) and replaces the target.
void applyOverride(ConfigNode& root, const std::string& text, int ordinal) {
  const auto at = [&](std::size_t pos) { return Mark{"--set", ordinal, static_cast<int>(pos) + 1}; };
  const std::size_t eq = text.find('=');
  const auto malformed = [&](std::size_t pos) {
    fail(at(pos), "", "malformed override '" + text + "' (expected key.path=value, e.g. bridge.spans[0].length=30)");
  };
  if (eq == std::string::npos || eq == 0) malformed(0);

  struct Step {
    std::string key;
    std::size_t pos;
    std::vector<std::size_t> indices;
  };
  std::vector<Step> steps;
  for (std::size_t i = 0;;) {
    Step s{"", i, {}};
    while (i < eq && text[i] != '.' && text[i] != '[') s.key += text[i++];
    if (s.key.empty()) malformed(i);
    while (i < eq && text[i] == '[') {
      const std::size_t close = text.find(']', i);
      std::size_t idx = 0;
      const auto r = std::from_chars(text.data() + i + 1, text.data() + std::min(close, eq), idx);
      if (close >= eq || close == i + 1 || r.ec != std::errc() || r.ptr != text.data() + close) malformed(i);
      s.indices.push_back(idx);
      i = close + 1;
    }
    steps.push_back(std::move(s));
    if (i == eq) break;
    if (text[i] != '.') malformed(i);
    ++i;
  }

  ConfigNode* cur = &root;
  std::string path;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    if (cur->isNull()) cur->kind = ConfigNode::Kind::kMap;  // `key:` left empty in the file
    if (!cur->isMap()) fail(at(s.pos), path, "not a mapping, cannot set '" + s.key + "' in it");
    path = joinKey(path, s.key);
    if (s.key == "include") fail(at(s.pos), path, "not allowed in --set");
    ConfigNode* child = cur->find(s.key);
    if (!child) {
      if (!s.indices.empty()) {
        fail(at(s.pos), joinIndex(path, s.indices[0]), "index out of range (0 " + s.key + ")");
      }
      ConfigNode fresh;
      fresh.kind = k + 1 < steps.size() ? ConfigNode::Kind::kMap : ConfigNode::Kind::kNull;
      fresh.mark = fresh.key_mark = at(s.pos);
      fresh.key = s.key;
      cur->children.push_back(std::move(fresh));
      child = &cur->children.back();
    }
    for (std::size_t idx : s.indices) {
      if (!child->isSequence()) fail(at(s.pos), path, "not a list, cannot index it");
      const std::string indexed = joinIndex(path, idx);
      if (idx >= child->children.size()) {
        fail(at(s.pos), indexed,
             "index out of range (" + std::to_string(child->children.size()) + " " + s.key + ")");
      }
      path = indexed;
      child = &child->children[idx];
    }
    cur = child;
  }

  Builder b("--set", ordinal, static_cast<int>(eq) + 1, path);
  ConfigNode value = parseDocument(text.substr(eq + 1), b, path);
  if (value.isNull()) value.mark = at(eq + 1);
  rejectIncludes(value, path);
  value.key = std::move(cur->key);
  value.key_mark = std::move(cur->key_mark);
  *cur = std::move(value);
}

ConfigNode resolveAll(ConfigNode root, const fs::path& file, const std::vector<std::string>& overrides) {
  Includer inc;
  inc.chain.push_back(Includer::canonical(file));
  inc.shown.push_back(file.generic_string());
  inc.resolve(root, file, "");
  for (std::size_t i = 0; i < overrides.size(); ++i) applyOverride(root, overrides[i], static_cast<int>(i) + 1);
  return root;
}

void emit(YAML::Emitter& out, const ConfigNode& n) {
  switch (n.kind) {
    case ConfigNode::Kind::kNull:
      out << YAML::Null;
      break;
    case ConfigNode::Kind::kScalar:
      if (n.quoted) out << YAML::DoubleQuoted;
      out << n.text;
      break;
    case ConfigNode::Kind::kSequence: {
      bool flat = true;
      for (const ConfigNode& c : n.children) flat = flat && (c.isScalar() || c.isNull());
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const ConfigNode& c : n.children) emit(out, c);
      out << YAML::EndSeq;
      break;
    }
    case ConfigNode::Kind::kMap:
      out << YAML::BeginMap;
      for (const ConfigNode& c : n.children) {
        out << YAML::Key << c.key << YAML::Value;
        emit(out, c);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

ConfigTree ConfigTree::load(const fs::path& case_file, const std::vector<std::string>& overrides) {
  const std::string shown = case_file.generic_string();
  std::string text;
  if (std::string err = readFile(case_file, text); !err.empty()) {
    throw InputError(shown + ": cannot read: " + err);
  }
  ConfigTree tree;
  tree.root_ = resolveAll(parseFileText(text, shown, ""), case_file, overrides);
  return tree;
}

ConfigTree ConfigTree::parse(const std::string& yaml_text, const std::string& source_name,
                             const std::vector<std::string>& overrides) {
  ConfigTree tree;
  tree.root_ = resolveAll(parseFileText(yaml_text, source_name, ""), source_name, overrides);
  return tree;
}

std::string toYaml(const ConfigNode& node) {
  YAML::Emitter out;
  emit(out, node);
  return std::string(out.c_str()) + "\n";
}

}  // namespace hstsim::io
