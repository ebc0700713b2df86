#include "server/options.h"

#include <gtest/gtest.h>

#include "renderer/cpus.h"

namespace glint {
namespace {

std::variant<ServeOptions, OptionsHelp, std::string> parse(std::vector<std::string> arguments,
                                                           std::map<std::string, std::string> environment = {}) {
  arguments.insert(arguments.begin(), {"glint", "serve"});
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  return parse_serve_options(static_cast<int>(argv.size()), argv.data(), environment);
}

TEST(ServeOptions, DefaultsAreTheIssues) {
  ServeOptions options = std::get<ServeOptions>(parse({}));
  EXPECT_EQ(options.host, "127.0.0.1");
  EXPECT_EQ(options.port, 8080);
  EXPECT_GE(options.workers, 1);  // one per core
  EXPECT_EQ(options.log_format, LogFormat::text);
  EXPECT_GT(options.http_threads, 32);
  EXPECT_EQ(options.png_compression, EncodeOptions::kDefaultPngCompression);
}

TEST(ServeOptions, PngCompressionFromFlagOrEnvironmentWithinZeroToNine) {
  EXPECT_EQ(std::get<ServeOptions>(parse({"--png-compression", "9"})).png_compression, 9);
  EXPECT_EQ(std::get<ServeOptions>(parse({}, {{"GLINT_PNG_COMPRESSION", "0"}})).png_compression, 0);
  EXPECT_EQ(std::get<ServeOptions>(parse({"--png-compression=4"}, {{"GLINT_PNG_COMPRESSION", "0"}})).png_compression, 4);
  EXPECT_TRUE(std::holds_alternative<std::string>(parse({"--png-compression", "10"})));
  EXPECT_TRUE(std::holds_alternative<std::string>(parse({"--png-compression", "-1"})));
}

TEST(ServeOptions, MaxReferenceCostFromFlagOrEnvironment) {
  EXPECT_EQ(std::get<ServeOptions>(parse({})).max_reference_cost, 500'000'000);
  EXPECT_EQ(std::get<ServeOptions>(parse({"--max-reference-cost", "1000"})).max_reference_cost, 1000);
  EXPECT_EQ(std::get<ServeOptions>(parse({}, {{"GLINT_MAX_REFERENCE_COST", "7"}})).max_reference_cost, 7);
  EXPECT_TRUE(std::holds_alternative<std::string>(parse({"--max-reference-cost", "0"})));
}

TEST(ServeOptions, WorkerPipelineIsOneOrTwoFromFlagOrEnvironment) {
  EXPECT_EQ(std::get<ServeOptions>(parse({})).worker_pipeline, 2);
  EXPECT_EQ(std::get<ServeOptions>(parse({"--worker-pipeline", "1"})).worker_pipeline, 1);
  EXPECT_EQ(std::get<ServeOptions>(parse({}, {{"GLINT_WORKER_PIPELINE", "1"}})).worker_pipeline, 1);
  for (const char* bad : {"0", "3"}) {
    auto result = parse({"--worker-pipeline", bad});
    ASSERT_TRUE(std::holds_alternative<std::string>(result)) << bad;
    EXPECT_NE(std::get<std::string>(result).find("--worker-pipeline"), std::string::npos) << bad;
  }
}

TEST(ServeOptions, MaxFramebufferBytesFromFlag) {
  EXPECT_EQ(std::get<ServeOptions>(parse({})).max_framebuffer_bytes, std::int64_t{192} << 20);
  EXPECT_EQ(std::get<ServeOptions>(parse({"--max-framebuffer-bytes", "2097152"})).max_framebuffer_bytes, 2097152);
  EXPECT_TRUE(std::holds_alternative<std::string>(parse({"--max-framebuffer-bytes", "1000"})));
}

TEST(ServeOptions, FlagsBeatEnvironmentBeatsDefaults) {
  ServeOptions options = std::get<ServeOptions>(
      parse({"--port", "9000", "--max-body=1024", "--log-format", "json"},
            {{"GLINT_PORT", "7000"}, {"GLINT_WORKERS", "3"}, {"GLINT_CACHE_BYTES", "0"}, {"GLINT_WEB_ROOT", "/srv/web"}}));
  EXPECT_EQ(options.port, 9000);
  EXPECT_EQ(options.workers, 3);
  EXPECT_EQ(options.cache_bytes, 0);
  EXPECT_EQ(options.max_body, 1024);
  EXPECT_EQ(options.web_root, "/srv/web");
  EXPECT_EQ(options.log_format, LogFormat::json);
}

TEST(ServeOptions, MistakesAreMessagesNamingTheFlag) {
  auto message = [](std::variant<ServeOptions, OptionsHelp, std::string> result) {
    return std::holds_alternative<std::string>(result) ? std::get<std::string>(result) : "";
  };
  EXPECT_NE(message(parse({"--port", "70000"})).find("--port"), std::string::npos);
  EXPECT_NE(message(parse({"--workers", "two"})).find("--workers"), std::string::npos);
  EXPECT_NE(message(parse({"--log-format", "xml"})).find("text or json"), std::string::npos);
  EXPECT_NE(message(parse({"--bogus", "1"})).find("unknown option --bogus"), std::string::npos);
  EXPECT_NE(message(parse({"--queue"})).find("needs a value"), std::string::npos);
  EXPECT_NE(message(parse({}, {{"GLINT_DEADLINE_MS", "-5"}})).find("GLINT_DEADLINE_MS"), std::string::npos);
  EXPECT_TRUE(std::holds_alternative<OptionsHelp>(parse({"--help"})));
}

TEST(ServeOptions, ConnectionBoundsFromFlagOrEnvironment) {
  ServeOptions defaults = std::get<ServeOptions>(parse({}));
  EXPECT_EQ(defaults.max_connections, 1024);
  EXPECT_EQ(defaults.max_head_bytes, 16384);
  EXPECT_EQ(defaults.max_headers, 100);
  EXPECT_EQ(defaults.head_timeout_ms, 10000);
  EXPECT_EQ(defaults.body_timeout_ms, 30000);
  EXPECT_EQ(defaults.write_timeout_ms, 60000);
  EXPECT_EQ(defaults.keep_alive_ms, 5000);
  EXPECT_TRUE(defaults.allow_origins.empty()) << "CORS is off unless origins are named";

  ServeOptions set = std::get<ServeOptions>(
      parse({"--max-connections", "10", "--max-head-bytes=4096", "--max-headers", "20", "--head-timeout-ms", "500"},
            {{"GLINT_BODY_TIMEOUT_MS", "700"}, {"GLINT_WRITE_TIMEOUT_MS", "800"}, {"GLINT_KEEP_ALIVE_MS", "900"},
             {"GLINT_MAX_CONNECTIONS", "99"}}));
  EXPECT_EQ(set.max_connections, 10);
  EXPECT_EQ(set.max_head_bytes, 4096);
  EXPECT_EQ(set.max_headers, 20);
  EXPECT_EQ(set.head_timeout_ms, 500);
  EXPECT_EQ(set.body_timeout_ms, 700);
  EXPECT_EQ(set.write_timeout_ms, 800);
  EXPECT_EQ(set.keep_alive_ms, 900);
  EXPECT_TRUE(std::holds_alternative<std::string>(parse({"--max-connections", "0"})));
  EXPECT_TRUE(std::holds_alternative<std::string>(parse({"--max-head-bytes", "100"})));  // below 256
  EXPECT_TRUE(std::holds_alternative<std::string>(parse({"--head-timeout-ms", "0"})));
}

TEST(ServeOptions, BodiesInFlightDefaultToFourLargestAndHoldAtLeastOne) {
  EXPECT_EQ(std::get<ServeOptions>(parse({})).max_body_in_flight, 16 << 20);
  EXPECT_EQ(std::get<ServeOptions>(parse({"--max-body", "1000"})).max_body_in_flight, 4000);
  EXPECT_EQ(std::get<ServeOptions>(parse({"--max-body-in-flight", "5000000"})).max_body_in_flight, 5000000);
  auto result = parse({"--max-body", "1000", "--max-body-in-flight", "999"});
  ASSERT_TRUE(std::holds_alternative<std::string>(result));
  EXPECT_NE(std::get<std::string>(result).find("must be at least --max-body (1000)"), std::string::npos)
      << std::get<std::string>(result);
}

TEST(ServeOptions, WorkersDefaultToTheCpusThisProcessMayUse) {
  EXPECT_EQ(std::get<ServeOptions>(parse({})).workers, usable_cpus());
}

TEST(ServeOptions, AllowOriginRepeatsAndFlagsReplaceTheEnvironment) {
  using Origins = std::vector<std::string>;
  EXPECT_EQ(std::get<ServeOptions>(parse({"--allow-origin", "http://a.example", "--allow-origin=https://b.example:8443"}))
                .allow_origins,
            (Origins{"http://a.example", "https://b.example:8443"}));
  EXPECT_EQ(std::get<ServeOptions>(parse({}, {{"GLINT_ALLOW_ORIGIN", "http://a.example,http://c.example"}})).allow_origins,
            (Origins{"http://a.example", "http://c.example"}));
  EXPECT_EQ(std::get<ServeOptions>(parse({"--allow-origin", "http://b.example"}, {{"GLINT_ALLOW_ORIGIN", "http://a.example"}}))
                .allow_origins,
            (Origins{"http://b.example"}));
  for (const char* bad : {"*", "a.example", "http://a.example/", "http://a.example/path", "ftp://a.example", "http://"}) {
    auto result = parse({"--allow-origin", bad});
    ASSERT_TRUE(std::holds_alternative<std::string>(result)) << bad;
    EXPECT_NE(std::get<std::string>(result).find("--allow-origin"), std::string::npos) << bad;
  }
}

TEST(ServeOptions, UsageNamesEveryFlagAndItsVariable) {
  std::string usage = serve_usage();
  for (const char* name : {"--host", "--port", "--workers", "--queue", "--max-body", "--max-pixels", "--max-triangles",
                           "--cache-bytes", "--web-root", "--log-format", "--deadline-ms", "--png-compression",
                           "--max-connections", "--max-head-bytes", "--max-headers", "--head-timeout-ms",
                           "--body-timeout-ms", "--write-timeout-ms", "--keep-alive-ms", "--allow-origin"})
    EXPECT_NE(usage.find(name), std::string::npos) << name;
  EXPECT_NE(usage.find("GLINT_MAX_TRIANGLES"), std::string::npos);
  EXPECT_NE(usage.find("GLINT_HEAD_TIMEOUT_MS"), std::string::npos);
  EXPECT_NE(usage.find("GLINT_ALLOW_ORIGIN"), std::string::npos);
}

}  // namespace
}  // namespace glint
