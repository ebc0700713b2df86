#include "server/options.h"

#include <charconv>
#include <filesystem>
#include <functional>
#include <thread>
#include <vector>

extern char** environ;

namespace glint {
namespace {

struct Flag {
  const char* name;  // without "--"
  const char* help;
  std::function<std::optional<std::string>(ServeOptions&, const std::string&)> set;
};

std::optional<std::string> to_int64(const std::string& text, std::int64_t low, std::int64_t high,
                                    std::int64_t& out) {
  std::int64_t value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < low || value > high)
    return "expected an integer in " + std::to_string(low) + ".." + std::to_string(high) + ", got \"" +
           text + "\"";
  out = value;
  return std::nullopt;
}

template <class T>
auto integer(T ServeOptions::*field, std::int64_t low, std::int64_t high) {
  return [=](ServeOptions& options, const std::string& text) -> std::optional<std::string> {
    std::int64_t value = 0;
    if (auto error = to_int64(text, low, high, value)) return error;
    options.*field = static_cast<T>(value);
    return std::nullopt;
  };
}

const std::vector<Flag>& flags() {
  static const std::vector<Flag> kFlags = {
      {"host", "address to listen on (default 127.0.0.1)",
       [](ServeOptions& o, const std::string& v) -> std::optional<std::string> {
         if (v.empty()) return "expected an address";
         o.host = v;
         return std::nullopt;
       }},
      {"port", "TCP port (default 8080; 0 picks a free one)", integer(&ServeOptions::port, 0, 65535)},
      {"workers", "render worker processes (default: one per core)", integer(&ServeOptions::workers, 1, 256)},
      {"queue", "render requests that may wait for a worker before 503 (default 64)",
       integer(&ServeOptions::queue, 0, 100000)},
      {"max-body", "largest request body in bytes (default 4194304)",
       integer(&ServeOptions::max_body, 1, std::int64_t{1} << 34)},
      {"max-pixels", "largest width*height (default 16777216)",
       integer(&ServeOptions::max_pixels, 1, std::int64_t{1} << 40)},
      {"max-triangles", "most triangles in one scene (default 4000000)",
       integer(&ServeOptions::max_triangles, 1, std::int64_t{1} << 40)},
      {"cache-bytes", "bytes of encoded images kept for repeats (default 268435456; 0: off)",
       integer(&ServeOptions::cache_bytes, 0, std::int64_t{1} << 40)},
      {"web-root", "folder served at / (default: the source tree's web/, else ./web)",
       [](ServeOptions& o, const std::string& v) -> std::optional<std::string> {
         o.web_root = v;
         return std::nullopt;
       }},
      {"log-format", "access log on stderr: text or json (default text)",
       [](ServeOptions& o, const std::string& v) -> std::optional<std::string> {
         if (v == "text") o.log_format = LogFormat::text;
         else if (v == "json") o.log_format = LogFormat::json;
         else return "expected text or json, got \"" + v + "\"";
         return std::nullopt;
       }},
      {"deadline-ms", "most milliseconds a render request may take, queue included (default 30000)",
       integer(&ServeOptions::deadline_ms, 1, 3'600'000)},
      {"http-threads", "HTTP connections served at once (default 128)",
       integer(&ServeOptions::http_threads, 4, 10000)},
      {"png-compression", "PNG level 0-9 for scenes without pngCompression (default 1)",
       integer(&ServeOptions::png_compression, 0, 9)},
  };
  return kFlags;
}

std::string env_name(const char* flag) {
  std::string name = "GLINT_";
  for (const char* c = flag; *c; ++c) name += *c == '-' ? '_' : static_cast<char>(std::toupper(*c));
  return name;
}

const Flag* find_flag(const std::string& name) {
  for (const Flag& flag : flags())
    if (name == flag.name) return &flag;
  return nullptr;
}

}  // namespace

std::variant<ServeOptions, OptionsHelp, std::string> parse_serve_options(
    int argc, char** argv, const std::map<std::string, std::string>& environment) {
  ServeOptions options;
  for (const Flag& flag : flags()) {
    auto it = environment.find(env_name(flag.name));
    if (it == environment.end()) continue;
    if (auto error = flag.set(options, it->second)) return env_name(flag.name) + ": " + *error;
  }
  for (int i = 2; i < argc; ++i) {
    std::string argument = argv[i];
    if (argument == "--help" || argument == "-h") return OptionsHelp{};
    if (argument.rfind("--", 0) != 0) return "unexpected argument \"" + argument + "\"";
    std::string name = argument.substr(2), value;
    if (auto equals = name.find('='); equals != std::string::npos) {
      value = name.substr(equals + 1);
      name.resize(equals);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      return "--" + name + " needs a value";
    }
    const Flag* flag = find_flag(name);
    if (!flag) return "unknown option --" + name + " (see glint serve --help)";
    if (auto error = flag->set(options, value)) return "--" + name + ": " + *error;
  }
  if (options.workers == 0) options.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return options;
}

std::map<std::string, std::string> current_environment() {
  std::map<std::string, std::string> result;
  for (char** entry = environ; *entry; ++entry) {
    std::string text = *entry;
    if (auto equals = text.find('='); equals != std::string::npos) result[text.substr(0, equals)] = text.substr(equals + 1);
  }
  return result;
}

std::string serve_usage() {
  std::string text =
      "usage: glint serve [options]\n\n"
      "The HTTP/JSON rendering service. Every option may also be set in the\n"
      "environment (--max-body is GLINT_MAX_BODY); a flag wins.\n\n";
  for (const Flag& flag : flags()) {
    std::string left = std::string("  --") + flag.name + " <value>";
    left.resize(std::max<std::size_t>(left.size() + 1, 28), ' ');
    text += left + flag.help + "  [" + env_name(flag.name) + "]\n";
  }
  return text;
}

std::string resolve_web_root(const std::string& option) {
  if (!option.empty()) return option;
  // This file's path at build time is <source>/server/options.cpp.
  std::filesystem::path source_web = std::filesystem::path(__FILE__).parent_path().parent_path() / "web";
  std::error_code error;
  if (std::filesystem::is_directory(source_web, error)) return source_web.string();
  return "web";
}

}  // namespace glint
