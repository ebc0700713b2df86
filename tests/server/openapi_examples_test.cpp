// The OpenAPI document's examples cannot rot: every operation of the
// /openapi.json a real `glint serve` answers gives an example of each input it
// needs (body, path and query parameters), every example is sent to that
// server and must succeed (2xx) with a documented content type, and where a
// 200 JSON answer has an example, the real answer has each of its keys.
#include <set>
#include <string>
#include <vector>

#include "http_expect.h"
#include "server_process.h"

namespace glint::test {
namespace {

using Json = nlohmann::json;

struct ExampleRequest {
  std::string label;  // "POST /v1/compare heatmap"
  std::string method, target, body;
};

// The examples of a parameter or body: "examples" (their values) or "example",
// of the object itself or of its one media type.
std::vector<Json> examples_of(const Json& holder) {
  std::vector<Json> values;
  if (holder.contains("examples"))
    for (const auto& item : holder["examples"].items()) values.push_back(item.value().value("value", Json()));
  if (holder.contains("example")) values.push_back(holder["example"]);
  if (values.empty() && holder.contains("content"))
    for (const auto& media : holder["content"].items()) {
      std::vector<Json> inner = examples_of(media.value());
      values.insert(values.end(), inner.begin(), inner.end());
    }
  return values;
}

std::string as_text(const Json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

// One request per example of the operation (required inputs, and optional
// ones that give an example); a required input without one goes to missing.
std::vector<ExampleRequest> example_requests(const std::string& path, const std::string& method, const Json& operation,
                                             std::vector<std::string>& missing) {
  const std::string name = method + " " + path;
  std::string target = path;
  std::vector<std::pair<std::string, std::string>> variants = {{"", ""}};  // {query, body}
  for (const Json& parameter : operation.value("parameters", Json::array())) {
    const std::string in = parameter["in"], parameter_name = parameter["name"];
    const std::vector<Json> values = examples_of(parameter);
    if (!parameter.value("required", false) && values.empty()) continue;  // optional, and no example to send
    if (values.empty()) {
      missing.push_back(name + " parameter " + parameter_name);
      continue;
    }
    if (in == "path") {
      target.replace(target.find("{" + parameter_name + "}"), parameter_name.size() + 2, as_text(values.front()));
    } else if (in == "query") {
      std::vector<std::pair<std::string, std::string>> expanded;
      for (const auto& [query, body] : variants)
        for (const Json& value : values)
          expanded.push_back({query + (query.empty() ? "?" : "&") + parameter_name + "=" + url_encode(as_text(value)),
                              body});
      variants = expanded;
    } else {
      missing.push_back(name + " parameter " + parameter_name + " in " + in + " (not sent by this test)");
    }
  }
  if (operation.contains("requestBody")) {
    const std::vector<Json> values = examples_of(operation["requestBody"]);
    if (values.empty()) missing.push_back(name + " request body");
    std::vector<std::pair<std::string, std::string>> expanded;
    for (const auto& [query, body] : variants)
      for (const Json& value : values) expanded.push_back({query, value.dump()});
    variants = expanded;
  }
  std::vector<ExampleRequest> requests;
  for (const auto& [query, body] : variants)
    requests.push_back({name + " #" + std::to_string(requests.size() + 1), method, target + query, body});
  return requests;
}

std::string media_type(const std::string& content_type) { return content_type.substr(0, content_type.find(';')); }

class OpenApiExamples : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // POST /v1/models's example is stored: in a folder of this test's own.
    server_ = new ServerProcess({"--workers", "1", "--model-dir", ::testing::TempDir() + "glint-openapi-models"});
    ASSERT_TRUE(server_->wait_ready()) << server_->stderr_text();
    auto client = server_->client();
    auto res = client.Get("/openapi.json");
    ASSERT_TRUE(res && res->status == 200);
    document_ = new Json(Json::parse(res->body));
  }
  static void TearDownTestSuite() {
    delete document_;
    delete server_;
  }
  static inline ServerProcess* server_ = nullptr;
  static inline Json* document_ = nullptr;
};

TEST_F(OpenApiExamples, EveryOperationGivesAnExampleOfEachInputItNeeds) {
  std::vector<std::string> missing;
  int operations = 0;
  for (const auto& path : (*document_)["paths"].items())
    for (const auto& operation : path.value().items()) {
      ++operations;
      example_requests(path.key(), operation.key(), operation.value(), missing);
    }
  EXPECT_GE(operations, 10);
  EXPECT_TRUE(missing.empty()) << "no example: " << Json(missing).dump();
  // The operations with a body carry more than one example.
  for (const char* path : {"/v1/render", "/v1/compare"})
    EXPECT_GE(examples_of((*document_)["paths"][path]["post"]["requestBody"]).size(), 2u) << path;
}

TEST_F(OpenApiExamples, EveryExampleSucceedsAgainstARealServer) {
  std::vector<std::string> missing;
  int sent = 0;
  auto client = server_->client();
  client.set_read_timeout(60);
  for (const auto& path : (*document_)["paths"].items())
    for (const bool delete_pass : {false, true})  // a path's DELETE after its GET (keys sort "delete" first)
    for (const auto& entry : path.value().items()) {
      const std::string& method = entry.key();
      const Json& operation = entry.value();
      // A DELETE (DELETE /v1/models/{id}) answers 204 with no content to check.
      const bool deletes = method == "delete";
      if (deletes != delete_pass) continue;
      const Json ok = operation["responses"].value("200", Json::object());
      for (const ExampleRequest& request : example_requests(path.key(), method, operation, missing)) {
        SCOPED_TRACE(request.label + ": " + request.target);
        httplib::Result res = method == "post" ? client.Post(request.target, request.body, "application/json")
                              : deletes        ? client.Delete(request.target)
                                               : client.Get(request.target);
        ++sent;
        if (deletes && res && res->status == 204) continue;
        ASSERT_TRUE(res) << httplib::to_string(res.error());
        EXPECT_GE(res->status, 200);
        EXPECT_LT(res->status, 300) << res->body.substr(0, 2000);
        const std::string type = media_type(res->get_header_value("Content-Type"));
        EXPECT_TRUE(ok["content"].contains(type)) << type << " is not documented: " << ok["content"].dump();
        if (type != "application/json" || !ok["content"][type].contains("example")) continue;
        const Json answer = Json::parse(res->body, nullptr, false);
        for (const auto& item : ok["content"][type]["example"].items())
          EXPECT_TRUE(answer.contains(item.key())) << "the example's \"" << item.key() << "\" is not in "
                                                   << res->body.substr(0, 500);
      }
    }
  EXPECT_GE(sent, 13);  // two each for POST and GET /v1/render and for compare, one for every other operation
}

}  // namespace
}  // namespace glint::test
