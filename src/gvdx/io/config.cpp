#include "gvdx/io/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "gvdx/common/error.h"
#include "gvdx/io/cli_parse.h"

namespace gvdx {
namespace {

std::string joinPath(const std::vector<std::string>& path, std::string_view key) {
  std::string out;
  for (const auto& p : path) out += p + ".";
  return out + std::string(key);
}

// Walks the options tree alongside a YAML node, assigning the values it finds.
class YamlApplier final : public OptionVisitor {
 public:
  YamlApplier(const YAML::Node& root, std::string_view source) : source_(source) {
    frames_.push_back({root, {}});
  }

  void field(std::string_view key, double& value, std::string_view, Bounds b) override {
    if (auto node = take(key)) {
      double v = parse<double>(*node, key, "a number");
      if (!std::isfinite(v)) fail(key, "must be a finite number");
      checkBounds(key, v, b);
      value = v;
    }
  }
  void field(std::string_view key, int& value, std::string_view, Bounds b) override {
    if (auto node = take(key)) {
      int v = parse<int>(*node, key, "an integer");
      checkBounds(key, v, b);
      value = v;
    }
  }
  void field(std::string_view key, bool& value, std::string_view) override {
    if (auto node = take(key)) value = parse<bool>(*node, key, "true or false");
  }
  void field(std::string_view key, std::string& value, std::string_view,
             const std::vector<std::string>& choices) override {
    if (auto node = take(key)) {
      auto v = parse<std::string>(*node, key, "a string");
      if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
        std::string list;
        for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
        fail(key, "is '" + v + "', must be one of: " + list);
      }
      value = v;
    }
  }
  void beginSection(std::string_view key, std::string_view) override {
    path_.emplace_back(key);
    auto node = take(key);
    if (node && !node->IsMap() && !node->IsNull()) fail({}, "must be a mapping (a section)");
    frames_.push_back({node && node->IsMap() ? *node : YAML::Node(), {}});
  }
  void endSection() override {
    finishFrame();
    frames_.pop_back();
    path_.pop_back();
  }
  void finish() { finishFrame(); }

 private:
  struct Frame {
    YAML::Node node;
    std::set<std::string> known;
  };

  // Every field of the whole tree passes through here on each load and each --set, so a key
  // the document lacks must stay cheap: known keys are only recorded where finishFrame checks
  // them (a mapping), and the lookup is yaml-cpp's own (the first pair whose key is the scalar
  // `key`) written out, because its non-const operator[] adds a node to the document for every
  // missing key and its const one formats the key through a stringstream.
  std::optional<YAML::Node> take(std::string_view key) {
    Frame& f = frames_.back();
    if (!f.node.IsMap()) return std::nullopt;
    f.known.emplace(key);
    for (const auto& kv : f.node)
      if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
    return std::nullopt;
  }

  void finishFrame() {
    Frame& f = frames_.back();
    if (!f.node.IsMap()) return;
    for (const auto& kv : f.node) {
      auto key = kv.first.as<std::string>("");
      if (!f.known.count(key)) {
        std::string hint;
        for (const auto& k : f.known) hint += (hint.empty() ? "" : ", ") + k;
        throw InputError(std::string(source_) + ": unknown config key '" + joinPath(path_, key) +
                         "' (known here: " + hint + ")");
      }
    }
  }

  template <class T>
  T parse(const YAML::Node& node, std::string_view key, const char* what) {
    if (!node.IsScalar()) fail(key, std::string("must be ") + what);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "is '" + node.Scalar() + "', must be " + what);
    }
  }

  void checkBounds(std::string_view key, double v, Bounds b) {
    if (v < b.lo || v > b.hi) {
      std::ostringstream m;
      m << "is " << v << ", must be in [" << b.lo << ", " << b.hi << "]";
      fail(key, m.str());
    }
  }

  [[noreturn]] void fail(std::string_view key, const std::string& problem) {
    std::string name = key.empty() ? joinPath({path_.begin(), path_.end() - 1}, path_.back())
                                   : joinPath(path_, key);
    throw InputError(std::string(source_) + ": config key '" + name + "' " + problem);
  }

  std::string_view source_;
  std::vector<Frame> frames_;
  std::vector<std::string> path_;
};

class YamlWriter final : public OptionVisitor {
 public:
  void field(std::string_view key, double& v, std::string_view doc, Bounds) override {
    line(key, formatDouble(v), doc);
  }
  void field(std::string_view key, int& v, std::string_view doc, Bounds) override {
    line(key, std::to_string(v), doc);
  }
  void field(std::string_view key, bool& v, std::string_view doc) override {
    line(key, v ? "true" : "false", doc);
  }
  void field(std::string_view key, std::string& v, std::string_view doc,
             const std::vector<std::string>& choices) override {
    std::string d(doc);
    if (!choices.empty()) {
      d += d.empty() ? "" : " ";
      d += "(";
      for (std::size_t i = 0; i < choices.size(); ++i) d += (i ? " | " : "") + choices[i];
      d += ")";
    }
    YAML::Emitter e;
    e << YAML::DoubleQuoted << v;
    line(key, e.c_str(), d);
  }
  void beginSection(std::string_view key, std::string_view doc) override {
    if (!doc.empty()) out_ << indent() << "# " << doc << "\n";
    out_ << indent() << key << ":\n";
    ++depth_;
  }
  void endSection() override { --depth_; }
  std::string str() const { return out_.str(); }

 private:
  std::string indent() const { return std::string(2 * depth_, ' '); }
  void line(std::string_view key, const std::string& value, std::string_view doc) {
    out_ << indent() << key << ": " << value;
    if (!doc.empty()) out_ << "  # " << doc;
    out_ << "\n";
  }
  std::ostringstream out_;
  int depth_ = 0;
};

class JsonWriter final : public OptionVisitor {
 public:
  JsonWriter() { stack_.push_back(&root_); }
  void field(std::string_view key, double& v, std::string_view, Bounds) override { set(key, v); }
  void field(std::string_view key, int& v, std::string_view, Bounds) override { set(key, v); }
  void field(std::string_view key, bool& v, std::string_view) override { set(key, v); }
  void field(std::string_view key, std::string& v, std::string_view,
             const std::vector<std::string>&) override {
    set(key, v);
  }
  void beginSection(std::string_view key, std::string_view) override {
    auto& child = (*stack_.back())[std::string(key)];
    child = nlohmann::json::object();
    stack_.push_back(&child);
  }
  void endSection() override { stack_.pop_back(); }
  nlohmann::json take() { return std::move(root_); }

 private:
  template <class T>
  void set(std::string_view key, const T& v) {
    (*stack_.back())[std::string(key)] = v;
  }
  nlohmann::json root_ = nlohmann::json::object();
  std::vector<nlohmann::json*> stack_;
};

}  // namespace

void applyConfigYaml(Configurable& root, const std::string& yaml_text, std::string_view source) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(std::string(source) + ": not valid YAML: " + e.what());
  }
  if (doc.IsNull()) return;  // an empty file changes nothing
  if (!doc.IsMap()) throw InputError(std::string(source) + ": the top level must be a mapping");
  YamlApplier applier(doc, source);
  root.visit(applier);
  applier.finish();
}

void applyConfigFile(Configurable& root, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the config file");
  std::ostringstream text;
  text << in.rdbuf();
  applyConfigYaml(root, text.str(), path);
}

void applyConfigSetting(Configurable& root, std::string_view setting) {
  const std::string source = "--set " + std::string(setting);
  auto eq = setting.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError(source + ": expected KEY=VALUE, for example robot.radius_m=0.2");
  std::string key(setting.substr(0, eq));
  std::string value(setting.substr(eq + 1));
  if (value.empty()) throw InputError(source + ": the value is empty");
  YAML::Node scalar;
  try {
    scalar = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": the value is not a YAML scalar");
  }
  if (!scalar.IsScalar()) throw InputError(source + ": the value must be a single scalar");
  // Build {a: {b: {c: value}}} from a.b.c and apply it like a config file.
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (parts.back().empty()) throw InputError(source + ": empty key segment in '" + key + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node doc(YAML::NodeType::Map);
  YAML::Node cursor = doc;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    cursor[parts[i]] = YAML::Node(YAML::NodeType::Map);
    cursor.reset(cursor[parts[i]]);
  }
  cursor[parts.back()] = scalar;
  YamlApplier applier(doc, source);
  root.visit(applier);
  applier.finish();
}

std::string configToYaml(Configurable& root) {
  YamlWriter w;
  root.visit(w);
  return w.str();
}

nlohmann::json configToJson(Configurable& root) {
  JsonWriter w;
  root.visit(w);
  return w.take();
}

}  // namespace gvdx
