#include "server/options.h"

#include <charconv>
#include <filesystem>
#include <functional>
#include <vector>

#include "renderer/cpus.h"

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

// An origin as browsers send it: scheme://host[:port], nothing after.
std::optional<std::string> check_origin(const std::string& origin) {
  std::size_t scheme_end = origin.find("://");
  bool scheme_ok = origin.rfind("http://", 0) == 0 || origin.rfind("https://", 0) == 0;
  bool rest_ok = scheme_end != std::string::npos && origin.size() > scheme_end + 3 &&
                 origin.find_first_of("/?#*, \t", scheme_end + 3) == std::string::npos;
  if (scheme_ok && rest_ok) return std::nullopt;
  return "expected an origin like https://example.com or http://localhost:3000, got \"" + origin + "\"";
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
      {"workers", "render worker processes (default: one per CPU this process may use)", integer(&ServeOptions::workers, 1, 256)},
      {"worker-pipeline", "GL renders a worker may hold: 2 renders one while it encodes the other, 1 one at a time (default 2)",
       integer(&ServeOptions::worker_pipeline, 1, 2)},
      {"queue", "render requests that may wait for a worker before 503 (default 64)",
       integer(&ServeOptions::queue, 0, 100000)},
      {"max-body", "largest request body in bytes (default 4194304)",
       integer(&ServeOptions::max_body, 1, std::int64_t{1} << 34)},
      {"max-pixels", "largest width*height (default 16777216)",
       integer(&ServeOptions::max_pixels, 1, std::int64_t{1} << 40)},
      {"max-triangles", "most triangles in one scene (default 4000000)",
       integer(&ServeOptions::max_triangles, 1, std::int64_t{1} << 40)},
      {"max-objects", "most objects in one scene (default 10000)",
       integer(&ServeOptions::max_objects, 1, std::int64_t{1} << 40)},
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
      {"max-reference-cost", "most work units (~100 ns of one core) a reference render may be estimated at (default 500000000)",
       integer(&ServeOptions::max_reference_cost, 1, std::int64_t{1} << 50)},
      {"max-framebuffer-bytes", "largest GL render target in bytes, colour and depth per sample (default 201326592)",
       integer(&ServeOptions::max_framebuffer_bytes, 1 << 20, std::int64_t{1} << 40)},
      {"http-threads", "requests handled at once; slow clients hold none (default 128)",
       integer(&ServeOptions::http_threads, 4, 10000)},
      {"max-connections", "client connections open at once; past it 503 (default 1024, below the fd limit)",
       integer(&ServeOptions::max_connections, 1, 1'000'000)},
      {"max-body-in-flight",
       "bytes of request bodies read or handled at once (chunked ones count as --max-body); past it 503 "
       "(default 4 x --max-body)",
       integer(&ServeOptions::max_body_in_flight, 1, std::int64_t{1} << 40)},
      {"max-head-bytes", "largest request line + headers in bytes; past it 431 (default 16384)",
       integer(&ServeOptions::max_head_bytes, 256, 1 << 20)},
      {"max-headers", "most header fields in a request; past it 431 (default 100)",
       integer(&ServeOptions::max_headers, 1, 10000)},
      {"head-timeout-ms", "most milliseconds for a whole request head; past it 408 (default 10000)",
       integer(&ServeOptions::head_timeout_ms, 1, 3'600'000)},
      {"body-timeout-ms", "most milliseconds for a whole request body; past it 408 (default 30000)",
       integer(&ServeOptions::body_timeout_ms, 1, 3'600'000)},
      {"write-timeout-ms", "most milliseconds to write one response; then the connection closes (default 60000)",
       integer(&ServeOptions::write_timeout_ms, 1, 3'600'000)},
      {"keep-alive-ms", "most milliseconds an idle keep-alive connection stays open (default 5000)",
       integer(&ServeOptions::keep_alive_ms, 1, 3'600'000)},
      {"allow-origin", "CORS: answer this origin (repeatable; GLINT_ALLOW_ORIGIN: comma-separated; default: none)",
       [](ServeOptions& o, const std::string& v) -> std::optional<std::string> {
         for (std::size_t start = 0; start <= v.size();) {
           std::size_t end = std::min(v.find(',', start), v.size());
           std::string origin = v.substr(start, end - start);
           if (auto error = check_origin(origin)) return error;
           o.allow_origins.push_back(origin);
           start = end + 1;
         }
         return std::nullopt;
       }},
      {"png-compression", "PNG level 0-9 for scenes without pngCompression (default 1)",
       integer(&ServeOptions::png_compression, 0, 9)},
      {"model-dir", "folder of the model store, shared by every worker and replica (default "
                    "$XDG_CACHE_HOME/glint/models, else ~/.cache/glint/models, else /tmp/glint-models)",
       [](ServeOptions& o, const std::string& v) -> std::optional<std::string> {
         if (v.empty()) return "expected a folder";
         o.model_dir = v;
         return std::nullopt;
       }},
      {"max-model-bytes", "largest model file POST /v1/models takes; past it 413 (default 67108864)",
       integer(&ServeOptions::max_model_bytes, 1, std::int64_t{1} << 31)},
      {"model-store-bytes", "bytes the model store keeps; least recently used out past it (default 1073741824)",
       integer(&ServeOptions::model_store_bytes, 1, std::int64_t{1} << 50)},
      {"max-import-memory", "bytes one model import may allocate (one import at a time); past it 422 "
                            "import_memory_exceeded (default 2147483648)",
       integer(&ServeOptions::max_import_memory, std::int64_t{16} << 20, std::int64_t{1} << 40)},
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
  bool origins_from_flags = false;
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
    if (name == "allow-origin" && !origins_from_flags) {  // flags replace the environment's list
      options.allow_origins.clear();
      origins_from_flags = true;
    }
    if (auto error = flag->set(options, value)) return "--" + name + ": " + *error;
  }
  if (options.workers == 0) options.workers = usable_cpus();
  if (options.max_body_in_flight == 0) options.max_body_in_flight = 4 * options.max_body;
  if (options.max_body_in_flight < options.max_body)
    return "--max-body-in-flight (" + std::to_string(options.max_body_in_flight) + ") must be at least --max-body (" +
           std::to_string(options.max_body) + "): one largest body must fit";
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
