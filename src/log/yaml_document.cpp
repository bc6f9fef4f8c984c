#include "navtune/log/yaml_document.hpp"

#include "navtune/core/limits.hpp"

#include <yaml-cpp/depthguard.h>

#include <map>

namespace navtune::log {
namespace {

std::string where(const YAML::Mark& mark) {
  return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1);
}

[[noreturn]] void refuse(const YAML::Node& at, const std::string& key, const std::string& problem) {
  const YAML::Mark mark = at.Mark();
  if (mark.is_null()) throw YamlError(0, 0, key, problem);
  throw YamlError(mark.line + 1, mark.column + 1, key, problem);
}

class Walker {
 public:
  void walk(const YAML::Node& node, const std::string& path, int depth) {
    if (++visited_ > limits::kMaxYamlNodes)
      refuse(node, path,
             "the document has more than " + std::to_string(limits::kMaxYamlNodes) +
                 " nodes (aliases expanding?); navtune's files are far smaller");
    if (depth > limits::kMaxYamlDepth)
      refuse(node, path,
             "nested more than " + std::to_string(limits::kMaxYamlDepth) +
                 " levels deep; navtune's files nest a few levels");
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) walk(node[i], path + "[" + std::to_string(i) + "]", depth + 1);
      return;
    }
    if (!node.IsMap()) return;
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node) {
      const YAML::Node& key = kv.first;
      if (!key.IsScalar())
        refuse(key, path.empty() ? "(document)" : path, "a key must be a plain name, not a list, mapping or null");
      const std::string name = key.Scalar();
      const std::string key_path = yaml_key_path(path, name);
      const auto [first, inserted] = seen.emplace(name, key.Mark());
      if (!inserted)
        refuse(key, key_path, "duplicate key '" + name + "' (first given at " + where(first->second) + ")");
      walk(kv.second, key_path, depth + 1);
    }
  }

 private:
  std::uint64_t visited_ = 0;
};

}  // namespace

YamlError::YamlError(int line, int column, std::string key, std::string problem)
    : Error((line > 0 ? std::to_string(line) + ":" + std::to_string(column) + ": " : std::string()) +
            (key.empty() ? std::string() : "'" + key + "': ") + problem),
      line_(line),
      column_(column),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

std::string yaml_key_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

YAML::Node load_yaml_document(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw YamlError(e.mark.line + 1, e.mark.column + 1, "",
                    "invalid YAML: nested too deeply (yaml-cpp stops at " + std::to_string(e.depth()) +
                        " levels; navtune's files nest a few)");
  } catch (const YAML::Exception& e) {
    if (e.mark.is_null()) throw YamlError(0, 0, "", "invalid YAML: " + e.msg);
    throw YamlError(e.mark.line + 1, e.mark.column + 1, "", "invalid YAML: " + e.msg);
  }
  Walker().walk(root, "", 0);
  return root;
}

}  // namespace navtune::log
