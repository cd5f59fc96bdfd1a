// The launch-file loader: walks <launch> in document order, declaring args, collecting env, resolving
// nodes and recursing into includes (launch/README.md describes the format).
#include "launch_file.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "helix/common/units.hpp"
#include "substitution.hpp"
#include "xml_document.hpp"

namespace helix::launch {
namespace {

namespace fs = std::filesystem;
using EnvList = std::vector<std::pair<std::string, std::string>>;

// One launch file being read: its path, its scope and the args given to it (by command line or include).
struct FileState {
  std::string path;
  const LaunchDocument* source = nullptr;  // the file as read (lines for error locations)
  Scope scope;
  std::map<std::string, std::string> given;
  std::set<std::string> used;          // given args that matched a declaration
  std::vector<std::string> declared;   // in declaration order
  EnvList env;                         // global <env> so far (applies to the nodes that follow)
};

class Loader {
 public:
  Loader(const LoadContext& context, LaunchPlan& plan, Errors& errors)
      : context_(context), plan_(plan), errors_(errors) {}

  // Reads one file; `stack` holds the canonical paths of the including files (cycle detection);
  // `origin` says where the given args come from ("file:line: include" or the command line).
  void load(const std::string& path, std::map<std::string, std::string> given, EnvList env,
            std::vector<std::string> stack, const std::string& origin);

 private:
  void on_arg(FileState& file, const xmlNode* element);
  void on_env(FileState& file, EnvList& env, const xmlNode* element);
  void on_node(FileState& file, const xmlNode* element);
  void on_include(FileState& file, const xmlNode* element, const std::vector<std::string>& stack);
  bool condition_holds(FileState& file, const xmlNode* element);
  bool node_options(FileState& file, const xmlNode* element, NodeSpec& node);
  bool node_arguments(FileState& file, const xmlNode* element, NodeSpec& node);
  bool expand_attr(FileState& file, const xmlNode* element, const char* name, std::string& out);
  void error(FileState& file, const xmlNode* element, const std::string& message) {
    errors_.push_back(located(*file.source, element, message));
  }

  const LoadContext& context_;
  LaunchPlan& plan_;
  Errors& errors_;
  std::map<std::string, std::string> node_origins_;  // name -> file:line of its first definition
};

// What a condition or a boolean attribute may say.
constexpr const char* kConditionForms = "expected true, false, 1, 0, 'A == B' or 'A != B'";

// Comma-separated list for messages.
std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out.empty() ? "none" : out;
}

// Each element child of `parent`, in document order.
std::vector<const xmlNode*> children(const xmlNode* parent) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = parent->children; c != nullptr; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  return out;
}

void Loader::load(const std::string& path, std::map<std::string, std::string> given, EnvList env,
                  std::vector<std::string> stack, const std::string& origin) {
  const LaunchDocument doc = read_launch_document(path, errors_);
  if (!doc.doc) return;
  FileState file;
  file.path = path;
  file.source = &doc;
  file.scope.dirname = fs::absolute(path).lexically_normal().parent_path().string();
  file.scope.repo_dir = context_.repo_dir;
  file.scope.bin_dir = context_.bin_dir;
  file.given = std::move(given);
  stack.push_back(fs::weakly_canonical(path).string());
  // Document order: an arg is visible to the elements after it, an env to the nodes after it.
  for (const xmlNode* element : children(xmlDocGetRootElement(doc.doc.get()))) {
    std::string name = element_name(element);
    if (name == "arg") on_arg(file, element);
    else if (name == "env") on_env(file, env, element);
    else if (name == "node") { file.env = env; on_node(file, element); }
    else if (name == "include") { file.env = env; on_include(file, element, stack); }
  }
  // Args given to this file that it never declares.
  for (const auto& [name, value] : file.given)
    if (!file.used.count(name))
      errors_.push_back(origin + ": unknown argument " + name + ":=" + value + " (" + path +
                        " declares: " + join(file.declared) + ")");
}

bool Loader::expand_attr(FileState& file, const xmlNode* element, const char* name, std::string& out) {
  std::optional<std::string> raw = attribute(element, name);
  if (!raw) return true;
  Expanded value = expand(*raw, file.scope);
  if (!value.ok()) {
    error(file, element, std::string(name) + "=\"" + *raw + "\": " + value.error);
    return false;
  }
  out = value.text;
  return true;
}

// if="..." / unless="...": true/false/1/0 after substitution.
bool Loader::condition_holds(FileState& file, const xmlNode* element) {
  for (const char* which : {"if", "unless"}) {
    std::string text;
    if (!attribute(element, which)) continue;
    if (!expand_attr(file, element, which, text)) return false;
    bool ok = false;
    bool value = evaluate_condition(text, ok);
    if (!ok) {
      error(file, element, std::string(which) + "=\"" + text + "\": " + kConditionForms);
      return false;
    }
    if (value != (std::string(which) == "if")) return false;
  }
  return true;
}

void Loader::on_arg(FileState& file, const xmlNode* element) {
  std::string name = attribute(element, "name").value_or("");
  if (file.scope.args.count(name)) {
    error(file, element, "arg '" + name + "' is declared twice");
    return;
  }
  file.declared.push_back(name);
  // The given value wins over the default; an arg with neither is an error.
  auto given = file.given.find(name);
  std::string value;
  if (given != file.given.end()) {
    file.used.insert(name);
    value = given->second;
  } else if (attribute(element, "default")) {
    if (!expand_attr(file, element, "default", value)) return;
  } else {
    error(file, element, "arg '" + name + "' has no default and was not given (" + name + ":=VALUE)");
    return;
  }
  file.scope.args[name] = value;
}

void Loader::on_env(FileState& file, EnvList& env, const xmlNode* element) {
  if (!condition_holds(file, element)) return;
  std::string name = attribute(element, "name").value_or("");
  std::string value;
  if (name.empty() || name.find('=') != std::string::npos) {
    error(file, element, "env name '" + name + "' is not a variable name");
    return;
  }
  if (expand_attr(file, element, "value", value)) env.emplace_back(name, value);
}

void Loader::on_include(FileState& file, const xmlNode* element, const std::vector<std::string>& stack) {
  if (!condition_holds(file, element)) return;
  std::string target;
  if (!expand_attr(file, element, "file", target)) return;
  fs::path included(target);
  if (included.is_relative()) included = fs::path(file.scope.dirname) / included;
  // A file that is already being read up the chain is a cycle.
  std::string canonical = fs::weakly_canonical(included).string();
  for (const auto& open : stack)
    if (open == canonical) {
      error(file, element, "include cycle: " + join(stack) + " -> " + canonical);
      return;
    }
  if (!fs::is_regular_file(included)) {
    error(file, element, "file '" + included.string() + "' does not exist");
    return;
  }
  // The include's <arg name value> children are the included file's given args.
  std::map<std::string, std::string> given;
  for (const xmlNode* arg : children(element)) {
    std::string name = attribute(arg, "name").value_or(""), value;
    if (!expand_attr(file, arg, "value", value)) continue;
    given[name] = value;
  }
  size_t errors_before = errors_.size();
  load(included.string(), given, file.env, stack, file.path + ":" + std::to_string(start_line(*file.source, element)) + ": include");
  if (errors_.size() > errors_before)
    errors_.push_back(located(*file.source, element, "in the file included here: " + included.string()));
}

// Delays of start and respawn: 0 s to 1 h (a longer wait is not a session a supervisor should hold).
constexpr double kMaxDelay_s = 3600.0;
// Respawns of one node: 0 to 10000.
constexpr long kMaxRespawns = 10000;

// A time attribute such as start_delay="500ms" in seconds, 0 s to kMaxDelay_s; false (with an error)
// when malformed or outside.
bool time_attr(const std::string& text, double& seconds, std::string& message) {
  units::Parsed parsed = units::parse_quantity(text, {units::Kind::Time});
  if (!parsed.ok() || !(parsed.si >= 0.0 && parsed.si <= kMaxDelay_s)) {
    message = parsed.ok() ? "must be 0 s to " + std::to_string(static_cast<int>(kMaxDelay_s)) + " s" : parsed.error;
    return false;
  }
  seconds = parsed.si;
  return true;
}

// required, respawn, respawn_delay, respawn_max, start_delay, console, cwd.
bool Loader::node_options(FileState& file, const xmlNode* element, NodeSpec& node) {
  bool ok = true;
  for (auto [name, flag] : {std::pair{"required", &node.required}, std::pair{"respawn", &node.respawn},
                            std::pair{"console", &node.console}}) {
    std::string text;
    if (!attribute(element, name) || !expand_attr(file, element, name, text)) continue;
    bool valid = false;
    *flag = evaluate_condition(text, valid);
    if (!valid) error(file, element, std::string(name) + "=\"" + text + "\": " + kConditionForms);
    ok = ok && valid;
  }
  for (auto [name, seconds] : {std::pair{"respawn_delay", &node.respawn_delay_s},
                               std::pair{"start_delay", &node.start_delay_s}}) {
    std::string text, message;
    if (!attribute(element, name) || !expand_attr(file, element, name, text)) continue;
    if (!time_attr(text, *seconds, message)) {
      error(file, element, std::string(name) + "=\"" + text + "\": " + message);
      ok = false;
    }
  }
  std::string max_text;
  if (attribute(element, "respawn_max") && expand_attr(file, element, "respawn_max", max_text)) {
    char* end = nullptr;
    long value = std::strtol(max_text.c_str(), &end, 10);
    if (max_text.empty() || *end != '\0' || value < 0 || value > kMaxRespawns) {
      error(file, element, "respawn_max=\"" + max_text + "\": expected an integer from 0 to " + std::to_string(kMaxRespawns));
      ok = false;
    }
    node.respawn_max = static_cast<int>(value);
  }
  return expand_attr(file, element, "cwd", node.cwd) && ok;
}

// argv: the args attribute (substituted, then split into words), then in document order each <param> as
// --name [value] (one word) and each <arg value> (split into words);
// the node's own <env> children are appended to the global env.
bool Loader::node_arguments(FileState& file, const xmlNode* element, NodeSpec& node) {
  std::string args, split_error;
  if (!expand_attr(file, element, "args", args)) return false;
  if (!split_words(args, node.argv, split_error)) {
    error(file, element, "args: " + split_error);
    return false;
  }
  bool ok = true;
  for (const xmlNode* child : children(element)) {
    if (!condition_holds(file, child)) continue;
    std::string name = attribute(child, "name").value_or(""), value;
    if (!expand_attr(file, child, "value", value)) {
      ok = false;
      continue;
    }
    if (element_name(child) == "env") {
      node.env.emplace_back(name, value);
      continue;
    }
    // <arg value="..."/>: words, split like the args attribute.
    if (element_name(child) == "arg") {
      if (!split_words(value, node.argv, split_error)) {
        error(file, child, "value: " + split_error);
        ok = false;
      }
      continue;
    }
    node.argv.push_back("--" + name);
    if (attribute(child, "value")) node.argv.push_back(value);
  }
  return ok;
}

void Loader::on_node(FileState& file, const xmlNode* element) {
  if (!condition_holds(file, element)) return;
  NodeSpec node;
  node.origin = file.path + ":" + std::to_string(start_line(*file.source, element));
  node.env = file.env;
  std::string written;
  if (!expand_attr(file, element, "name", node.name) || !expand_attr(file, element, "executable", written)) return;
  // Names are prefixes and shutdown handles: unique and printable.
  if (node.name.empty() || node.name.find_first_of(" \t\n[]") != std::string::npos) {
    error(file, element, "name '" + node.name + "' must be non-empty without spaces or brackets");
    return;
  }
  auto [previous, fresh] = node_origins_.emplace(node.name, node.origin);
  if (!fresh) {
    error(file, element, "node name '" + node.name + "' is already used at " + previous->second);
    return;
  }
  node.executable = resolve_executable(written, context_.bin_dir);
  if (node.executable.empty()) {
    error(file, element, "executable '" + written + "' not found in " + context_.bin_dir +
                             " or PATH (not built yet? ninja -C <build> " + written + ")");
    return;
  }
  node.argv.push_back(written);
  bool ok = node_options(file, element, node);
  if (node_arguments(file, element, node) && ok) plan_.nodes.push_back(std::move(node));
}

// An executable regular file.
bool is_executable_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::string resolve_executable(const std::string& executable, const std::string& bin_dir) {
  if (executable.empty()) return "";
  if (executable.find('/') != std::string::npos)
    return is_executable_file(executable) ? fs::absolute(executable).string() : "";
  if (!bin_dir.empty() && is_executable_file(fs::path(bin_dir) / executable))
    return (fs::path(bin_dir) / executable).string();
  // PATH, in order; an empty entry is the working directory.
  const char* path_env = std::getenv("PATH");
  std::string path = path_env ? path_env : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    fs::path dir = path.substr(start, end - start);
    if (dir.empty()) dir = ".";
    if (is_executable_file(dir / executable)) return fs::absolute(dir / executable).string();
    start = end + 1;
  }
  return "";
}

bool load_launch_file(const std::string& path, const LoadContext& context, LaunchPlan& plan, Errors& errors) {
  size_t errors_before = errors.size();
  if (!fs::is_regular_file(path)) {
    errors.push_back(path + ": no such launch file");
    return false;
  }
  Loader loader(context, plan, errors);
  loader.load(path, context.overrides, {}, {}, path + ": command line");
  return errors.size() == errors_before;
}

}  // namespace helix::launch
