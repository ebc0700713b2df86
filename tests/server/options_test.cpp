#include "server/options.h"

#include <gtest/gtest.h>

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

TEST(ServeOptions, UsageNamesEveryFlagAndItsVariable) {
  std::string usage = serve_usage();
  for (const char* name : {"--host", "--port", "--workers", "--queue", "--max-body", "--max-pixels", "--max-triangles",
                           "--cache-bytes", "--web-root", "--log-format", "--deadline-ms", "--png-compression"})
    EXPECT_NE(usage.find(name), std::string::npos) << name;
  EXPECT_NE(usage.find("GLINT_MAX_TRIANGLES"), std::string::npos);
}

}  // namespace
}  // namespace glint
