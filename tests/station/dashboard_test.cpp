#include "microrov/station/dashboard.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace microrov::station {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const index_text =
    "<!doctype html><html><head><link rel=\"stylesheet\" href=\"/assets/dashboard.css\">"
    "<script src=\"/assets/dashboard.js\"></script></head><body>depth</body></html>\n";
const char* const csp = "default-src 'self'; style-src 'self' 'unsafe-inline'";

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << p;
}

// A temporary assets directory with small stand-ins for the page, and a file beside it that
// must never be served.
class AssetsDir {
 public:
  AssetsDir() {
    std::string tmpl = (fs::temp_directory_path() / "dashboard_test_XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    root_ = tmpl;
    fs::create_directory(dir());
    write(dir() / "index.html", index_text);
    write(dir() / "dashboard.js", "console.log('dashboard');\n");
    write(dir() / "dashboard.css", "body { color: black; }\n");
    write(dir() / "uPlot.iife.min.js", "var uPlot = 1;\n");
    write(dir() / "uPlot.min.css", ".uplot {}\n");
    write(dir() / "secret.txt", "inside-secret\n");
    write(root_ / "secret.txt", "outside-secret\n");
  }
  ~AssetsDir() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  fs::path dir() const { return root_ / "web"; }

 private:
  fs::path root_;
};

json fake_snapshot() {
  return {{"t", 12.5},
          {"connected", true},
          {"armed", false},
          {"mode", "depth_hold"},
          {"vehicle", {{"depth_m", 1.25}, {"servo", {1650, 1490, 1510}}}},
          {"series", {{"t", {12.4, 12.5}}, {"depth_m", {1.2, 1.25}}}},
          {"events", {"link up"}}};
}

// The station's side: records what reached it and answers like the station would.
struct FakeStation {
  std::mutex m;
  std::vector<json> commands;
  json reply = {{"ok", true}, {"message", "depth setpoint 1.2 m"}};

  Dashboard::Snapshot snapshot() {
    return [] { return fake_snapshot(); };
  }
  Dashboard::Command command() {
    return [this](const json& request) {
      std::lock_guard<std::mutex> lock(m);
      commands.push_back(request);
      return reply;
    };
  }
};

DashboardOptions options(const AssetsDir& a, const std::string& token = "") {
  DashboardOptions o;
  o.port = 0;
  o.assets_dir = a.dir().string();
  o.token = token;
  return o;
}

class DashboardTest : public ::testing::Test {
 protected:
  void start(const std::string& token = "") {
    dash_ = std::make_unique<Dashboard>(options(assets_, token), station_.snapshot(), station_.command());
    client_ = std::make_unique<httplib::Client>("127.0.0.1", dash_->port());
    client_->set_connection_timeout(2);
    client_->set_read_timeout(5);
  }
  httplib::Result post(const std::string& body, const std::string& type = "application/json") {
    return client_->Post("/api/command", body, type.c_str());
  }

  AssetsDir assets_;
  FakeStation station_;
  std::unique_ptr<Dashboard> dash_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(DashboardTest, ServesThePage) {
  start();
  EXPECT_GT(dash_->port(), 0);
  EXPECT_EQ(dash_->url(), "http://127.0.0.1:" + std::to_string(dash_->port()) + "/");
  auto r = client_->Get("/");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, index_text);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(r->get_header_value("Content-Security-Policy"), csp);
}

TEST_F(DashboardTest, ServesEachAsset) {
  start();
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"dashboard.js", "console.log('dashboard');\n"},
      {"dashboard.css", "body { color: black; }\n"},
      {"uPlot.iife.min.js", "var uPlot = 1;\n"},
      {"uPlot.min.css", ".uplot {}\n"},
      {"index.html", index_text}};
  for (const auto& [name, text] : expected) {
    auto r = client_->Get(("/assets/" + name).c_str());
    ASSERT_TRUE(r) << name;
    EXPECT_EQ(r->status, 200) << name;
    EXPECT_EQ(r->body, text) << name;
  }
  auto js = client_->Get("/assets/dashboard.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  auto css = client_->Get("/assets/uPlot.min.css");
  ASSERT_TRUE(css);
  EXPECT_EQ(css->get_header_value("Content-Type"), "text/css; charset=utf-8");
}

TEST_F(DashboardTest, StateIsTheSnapshot) {
  start();
  auto r = client_->Get("/api/state");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(r->get_header_value("Cache-Control"), "no-store");
  EXPECT_EQ(r->get_header_value("Content-Security-Policy"), csp);
  EXPECT_EQ(json::parse(r->body), fake_snapshot());
}

TEST_F(DashboardTest, CommandReachesTheStationAndItsReplyComesBack) {
  start();
  const json request = {{"action", "setpoint"}, {"depth", 1.2}};
  auto r = post(request.dump());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Cache-Control"), "no-store");
  EXPECT_EQ(json::parse(r->body), station_.reply);
  ASSERT_EQ(station_.commands.size(), 1u);
  EXPECT_EQ(station_.commands[0], request);

  // A refusal is still a reply: 200 with ok=false.
  station_.reply = {{"ok", false}, {"message", "not armed"}};
  r = post(R"({"action":"mode","mode":"manual"})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(json::parse(r->body), station_.reply);
  ASSERT_EQ(station_.commands.size(), 2u);
  EXPECT_EQ(station_.commands[1], json({{"action", "mode"}, {"mode", "manual"}}));
}

TEST_F(DashboardTest, BadCommandBodiesGet400) {
  start();
  for (const std::string body : {"", "not json", "[1, 2]", "42", R"({"depth": 1.0})", R"({"action": 3})"}) {
    auto r = post(body);
    ASSERT_TRUE(r) << body;
    EXPECT_EQ(r->status, 400) << body;
    const json reply = json::parse(r->body, nullptr, false);
    ASSERT_TRUE(reply.is_object()) << body << " -> " << r->body;
    EXPECT_EQ(reply["ok"], false) << body;
    EXPECT_FALSE(reply["message"].get<std::string>().empty()) << body;
  }
  EXPECT_TRUE(station_.commands.empty());
}

TEST_F(DashboardTest, CommandsMustBeJsonFromThisOrigin) {
  start();
  // What a cross-site form could send without a preflight.
  for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "application/jsonp"}) {
    auto r = post(R"({"action":"arm"})", type);
    ASSERT_TRUE(r) << type;
    EXPECT_EQ(r->status, 415) << type;
  }
  EXPECT_TRUE(station_.commands.empty());
  auto r = post(R"({"action":"arm"})", "application/json; charset=utf-8");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  ASSERT_EQ(station_.commands.size(), 1u);
  r = client_->Post("/api/command", {{"Origin", "http://evil.example"}}, R"({"action":"arm"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_EQ(station_.commands.size(), 1u);
  // The page's own origin, as a browser sends it.
  const std::string self = "http://127.0.0.1:" + std::to_string(dash_->port());
  r = client_->Post("/api/command", {{"Origin", self}}, R"({"action":"arm"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(station_.commands.size(), 2u);
  // DNS rebinding: a foreign name resolving to 127.0.0.1.
  auto s = client_->Get("/api/state", {{"Host", "evil.example:" + std::to_string(dash_->port())}});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, 403);
}

TEST_F(DashboardTest, HandlerFailuresAre500WithAMessage) {
  station_.reply = json::array();  // not {"ok": ...}
  start();
  auto r = post(R"({"action":"arm"})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 500);
  EXPECT_EQ(json::parse(r->body)["ok"], false);

  Dashboard failing(options(assets_), [] () -> json { throw std::runtime_error("no vehicle yet"); },
                    [](const json&) -> json { throw std::runtime_error("link down"); });
  httplib::Client c("127.0.0.1", failing.port());
  auto s = c.Get("/api/state");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, 500);
  EXPECT_NE(s->body.find("no vehicle yet"), std::string::npos) << s->body;
  auto p = c.Post("/api/command", R"({"action":"arm"})", "application/json");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, 500);
  EXPECT_NE(p->body.find("link down"), std::string::npos) << p->body;
}

TEST_F(DashboardTest, OnlyTheFiveAssetsAreServed) {
  start();
  for (const char* path : {"/assets/secret.txt", "/assets/", "/assets/../secret.txt", "/assets/..%2Fsecret.txt",
                           "/assets/%2e%2e/secret.txt", "/assets/../../secret.txt", "/assets/dashboard.js/../secret.txt",
                           "/assets/./index.html", "/index.html", "/secret.txt", "/../secret.txt", "/api/other"}) {
    auto r = client_->Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
    EXPECT_EQ(r->body.find("secret"), std::string::npos) << path << " -> " << r->body;
    EXPECT_EQ(r->get_header_value("Content-Security-Policy"), csp) << path;
  }
}

TEST_F(DashboardTest, MissingAssetIs404NamingIt) {
  fs::remove(assets_.dir() / "uPlot.iife.min.js");
  start();
  auto r = client_->Get("/assets/uPlot.iife.min.js");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  EXPECT_NE(r->body.find("uPlot.iife.min.js"), std::string::npos) << r->body;
}

TEST_F(DashboardTest, TokenIsRequiredOnEveryRequest) {
  start("s3cret-42");
  EXPECT_EQ(dash_->url(), "http://127.0.0.1:" + std::to_string(dash_->port()) + "/?token=s3cret-42");
  for (const char* path : {"/", "/api/state", "/assets/dashboard.js", "/assets/secret.txt"}) {
    auto none = client_->Get(path);
    ASSERT_TRUE(none) << path;
    EXPECT_EQ(none->status, 401) << path;
    EXPECT_EQ(none->get_header_value("Content-Security-Policy"), csp) << path;
    for (const std::string wrong : {"s3cret-4", "s3cret-421", "S3CRET-42", ""}) {
      auto q = client_->Get((std::string(path) + "?token=" + wrong).c_str());
      ASSERT_TRUE(q) << path;
      EXPECT_EQ(q->status, 401) << path << " with " << wrong;
      auto h = client_->Get(path, {{"Authorization", "Bearer " + wrong}});
      ASSERT_TRUE(h) << path;
      EXPECT_EQ(h->status, 401) << path << " with " << wrong;
    }
  }
  auto p = post(R"({"action":"arm"})");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, 401);
  EXPECT_TRUE(station_.commands.empty());

  auto state_h = client_->Get("/api/state", {{"Authorization", "Bearer s3cret-42"}});
  ASSERT_TRUE(state_h);
  EXPECT_EQ(state_h->status, 200);
  EXPECT_EQ(json::parse(state_h->body), fake_snapshot());
  auto state_q = client_->Get("/api/state?token=s3cret-42");
  ASSERT_TRUE(state_q);
  EXPECT_EQ(state_q->status, 200);
  EXPECT_EQ(json::parse(state_q->body), fake_snapshot());

  // The page's references to its assets carry the token; the rest of it is unchanged.
  std::string expected_page = index_text;
  for (const std::string ref : {"/assets/dashboard.css", "/assets/dashboard.js"})
    expected_page.insert(expected_page.find(ref) + ref.size(), "?token=s3cret-42");
  auto page_h = client_->Get("/", {{"Authorization", "bearer s3cret-42"}});
  ASSERT_TRUE(page_h);
  EXPECT_EQ(page_h->status, 200);
  EXPECT_EQ(page_h->body, expected_page);
  auto page_q = client_->Get("/?token=s3cret-42");
  ASSERT_TRUE(page_q);
  EXPECT_EQ(page_q->status, 200);
  EXPECT_EQ(page_q->body, expected_page);
  auto js = client_->Get("/assets/dashboard.js?token=s3cret-42");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);

  auto cmd = client_->Post("/api/command?token=s3cret-42", R"({"action":"arm"})", "application/json");
  ASSERT_TRUE(cmd);
  EXPECT_EQ(cmd->status, 200);
  EXPECT_EQ(station_.commands.size(), 1u);
}

TEST_F(DashboardTest, TokenInTheUrlIsPercentEncoded) {
  start("a/b+c=");
  EXPECT_EQ(dash_->url(), "http://127.0.0.1:" + std::to_string(dash_->port()) + "/?token=a%2Fb%2Bc%3D");
  auto r = client_->Get("/api/state?token=a%2Fb%2Bc%3D");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

// A raw TCP connection to the dashboard from a chosen loopback address (Linux routes all of
// 127.0.0.0/8 to this host, so each address is another client).
int connect_from(const char* source, int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in from{};
  from.sin_family = AF_INET;
  ::inet_pton(AF_INET, source, &from.sin_addr);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  if (::bind(s, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0 ||
      ::connect(s, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0) {
    ::close(s);
    return -1;
  }
  return s;
}

// What the server sends before closing, within timeout_ms: the reply, "" for a close without one,
// or none while the connection is still open.
std::optional<std::string> reply_of(int s, int timeout_ms) {
  std::string out;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()).count();
    pollfd p{s, POLLIN, 0};
    if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) return std::nullopt;
    char buf[1024];
    const ssize_t r = ::recv(s, buf, sizeof buf, 0);
    if (r <= 0) return out;
    out.append(buf, static_cast<std::size_t>(r));
  }
}

std::string raw_request(int port, const std::string& request) {
  const int s = connect_from("127.0.0.1", port);
  if (s < 0) return "no connection";
  ::send(s, request.data(), request.size(), MSG_NOSIGNAL);
  const std::optional<std::string> r = reply_of(s, 3000);
  ::close(s);
  return r.value_or("no reply");
}

// Ten clients trickle header bytes (slow-loris) and one of them opens ten connections: someone
// else is still served at once, the one client gets no more than its share, and every trickling
// connection is cut when its request time is up.
TEST_F(DashboardTest, SlowClientsNeitherStarveOthersNorHoldOnForever) {
  DashboardOptions o = options(assets_);
  o.request_timeout_s = 2.0;
  o.connections_per_client = 8;
  dash_ = std::make_unique<Dashboard>(o, station_.snapshot(), station_.command());
  const int port = dash_->port();
  std::vector<int> greedy, many;
  for (int i = 0; i < 10; ++i) greedy.push_back(connect_from("127.0.0.2", port));
  for (int i = 0; i < 10; ++i) many.push_back(connect_from(("127.0.0." + std::to_string(10 + i)).c_str(), port));
  std::vector<int> all = greedy;
  all.insert(all.end(), many.begin(), many.end());
  for (const int s : all) ASSERT_GE(s, 0);
  std::atomic<bool> stop{false};
  struct Join {
    std::atomic<bool>& stop;
    std::thread t;
    ~Join() {
      stop = true;
      t.join();
    }
  } trickle{stop, std::thread([&] {
    const std::string head = "GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
    for (const int s : all) ::send(s, head.data(), head.size(), MSG_NOSIGNAL);
    while (!stop) {
      for (const int s : all) ::send(s, "a", 1, MSG_NOSIGNAL);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  })};
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the attack is under way
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(1);
  c.set_read_timeout(1);  // well inside the request time: served beside the attack, not after it
  auto r = c.Get("/api/state");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(json::parse(r->body), fake_snapshot());
  // 127.0.0.2 is served 8 connections at a time: 2 refused at once.
  auto refused = [&] {
    int n = 0;
    for (const int s : greedy) {
      char head[12];
      n += ::recv(s, head, sizeof head, MSG_PEEK | MSG_DONTWAIT) == 12 && std::string(head, 12) == "HTTP/1.1 503";
    }
    return n;
  };
  for (int i = 0; i < 100 && refused() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(refused(), 2);
  // Every trickling connection is cut at 2 s, with or without a reply.
  int cut = 0;
  for (const int s : all) cut += reply_of(s, 3000).has_value() ? 1 : 0;
  EXPECT_EQ(cut, 20);
  for (const int s : all) ::shutdown(s, SHUT_WR);
  EXPECT_TRUE(station_.commands.empty());
}

TEST_F(DashboardTest, OnlyOneLoopbackHostHeaderIsServedWithoutAToken) {
  start();
  const int port = dash_->port();
  const std::string host = "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";
  EXPECT_EQ(raw_request(port, "GET /api/state HTTP/1.1\r\n" + host + "\r\n").rfind("HTTP/1.1 200", 0), 0u);
  for (const std::string& headers : {std::string("Host: \r\n"), std::string("Host:\r\n"), host + "Host: evil.example\r\n",
                                     "Host: evil.example\r\n" + host, host + host, std::string()}) {
    const std::string reply = raw_request(port, "GET /api/state HTTP/1.1\r\n" + headers + "\r\n");
    EXPECT_EQ(reply.rfind("HTTP/1.1 403", 0), 0u) << headers << " -> " << reply.substr(0, 40);
    EXPECT_EQ(reply.find("depth_hold"), std::string::npos) << headers;
  }
}

TEST_F(DashboardTest, CommandBodiesAreBounded) {
  start();
  auto r = post(json({{"action", "arm"}, {"junk", std::string(60000, 'j')}}).dump());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_TRUE(station_.commands.empty());
  r = post(json({{"action", "arm"}, {"note", std::string(3000, 'n')}}).dump());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

// The real page, served from the source tree: every element its script looks up is on the page
// (the turbidity chart and readout, the track among them), the script publishes the counts the
// headless test reads, and nothing inline or external that the CSP would block.
TEST(Dashboard, TheRealPageHasTheElementsItsScriptUses) {
  FakeStation st;
  DashboardOptions o;
  o.port = 0;
  o.assets_dir = MICROROV_SOURCE_DIR "/src/station/web";
  Dashboard d(o, st.snapshot(), st.command());
  httplib::Client c("127.0.0.1", d.port());
  auto page = c.Get("/");
  auto script = c.Get("/assets/dashboard.js");
  ASSERT_TRUE(page && script);
  ASSERT_EQ(page->status, 200);
  ASSERT_EQ(script->status, 200);
  const std::string& html = page->body;
  const std::string& js = script->body;

  // The ids the script looks up: $('id'), setText('id', ...), setPill('id', ...), makeChart('id', ...).
  std::set<std::string> used;
  for (const std::string call : {"$('", "setText('", "setPill('", "makeChart('"}) {
    for (std::size_t at = js.find(call); at != std::string::npos; at = js.find(call, at + 1)) {
      const std::size_t begin = at + call.size(), end = js.find('\'', begin);
      if (end == std::string::npos || end + 1 >= js.size() || (js[end + 1] != ',' && js[end + 1] != ')')) continue;
      const std::string id = js.substr(begin, end - begin);
      if (!id.empty() && std::isalpha(static_cast<unsigned char>(id[0])) &&
          id.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos)
        used.insert(id);
    }
  }
  for (const char* id : {"chart-depth", "chart-turb", "turb-box", "v-turb", "track-box", "track-plot", "track-lo", "track-hi",
                         "v-speed", "v-north", "v-east", "flags"})
    EXPECT_TRUE(used.count(id)) << "the script does not use #" << id;
  for (const std::string& id : used) EXPECT_NE(html.find("id=\"" + id + "\""), std::string::npos) << "#" << id << " is not on the page";

  for (const char* s : {"turbidity_ntu", "turbidity_status", "'rail'", "speed_m_s", "north_m", "east_m", "'turbidity_rail'",
                        "dataset.chartPoints", "dataset.turbidityPoints", "dataset.trackPoints", "body.dataset.selftest"})
    EXPECT_NE(js.find(s), std::string::npos) << s;
  EXPECT_NE(js.find("sensor at a rail — no reading"), std::string::npos);

  // Scripts only by src, no style attributes, blocks or handlers, nothing from another site.
  for (std::size_t at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1)) {
    const std::string tag = html.substr(at, html.find('>', at) - at);
    EXPECT_NE(tag.find("src=\"/assets/"), std::string::npos) << tag;
  }
  EXPECT_EQ(html.find(" style="), std::string::npos);
  EXPECT_EQ(html.find("<style"), std::string::npos);
  // No inline event handler: whitespace, "on", letters, optional spaces, '='.
  for (std::size_t at = html.find("on"); at != std::string::npos; at = html.find("on", at + 1)) {
    if (at == 0 || !std::isspace(static_cast<unsigned char>(html[at - 1]))) continue;
    std::size_t k = at + 2;
    while (k < html.size() && std::islower(static_cast<unsigned char>(html[k]))) ++k;
    if (k == at + 2) continue;
    while (k < html.size() && std::isspace(static_cast<unsigned char>(html[k]))) ++k;
    EXPECT_FALSE(k < html.size() && html[k] == '=') << "an inline event handler: " << html.substr(at, k - at + 1);
  }
  for (const std::string* text : {&html, &js}) {
    EXPECT_EQ(text->find("http://"), std::string::npos);
    EXPECT_EQ(text->find("https://"), std::string::npos);
  }
}

TEST(Dashboard, RefusesAnOpenHostWithoutAToken) {
  AssetsDir a;
  FakeStation st;
  DashboardOptions o = options(a);
  o.host = "0.0.0.0";
  EXPECT_THROW(Dashboard(o, st.snapshot(), st.command()), std::invalid_argument);
  o.host = "192.168.1.10";
  EXPECT_THROW(Dashboard(o, st.snapshot(), st.command()), std::invalid_argument);
  o.host = "127.0.0.1";
  o.token = "two words";
  EXPECT_THROW(Dashboard(o, st.snapshot(), st.command()), std::invalid_argument);
  o.token.clear();
  o.port = 70000;
  EXPECT_THROW(Dashboard(o, st.snapshot(), st.command()), std::invalid_argument);
  o.port = 0;
  EXPECT_THROW(Dashboard(o, nullptr, st.command()), std::invalid_argument);
}

TEST(Dashboard, AcceptsLoopbackNamesWithoutAToken) {
  AssetsDir a;
  FakeStation st;
  for (const char* host : {"localhost", "127.0.0.2"}) {
    DashboardOptions o = options(a);
    o.host = host;
    Dashboard d(o, st.snapshot(), st.command());
    EXPECT_EQ(d.url(), std::string("http://") + host + ":" + std::to_string(d.port()) + "/");
    httplib::Client c(host, d.port());
    auto r = c.Get("/api/state");
    ASSERT_TRUE(r) << host;
    EXPECT_EQ(r->status, 200) << host;
  }
}

TEST(Dashboard, RefusesAnAssetsDirWithoutThePage) {
  AssetsDir a;
  FakeStation st;
  fs::remove(a.dir() / "index.html");
  try {
    Dashboard d(options(a), st.snapshot(), st.command());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("index.html"), std::string::npos) << e.what();
  }
  DashboardOptions o = options(a);
  o.assets_dir.clear();
  EXPECT_THROW(Dashboard(o, st.snapshot(), st.command()), std::invalid_argument);
}

TEST(Dashboard, PortInUseIsARuntimeErrorNamingIt) {
  AssetsDir a;
  FakeStation st;
  Dashboard first(options(a), st.snapshot(), st.command());
  DashboardOptions o = options(a);
  o.port = first.port();
  try {
    Dashboard second(o, st.snapshot(), st.command());
    FAIL() << "bound a port already in use";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())), std::string::npos)
        << e.what();
  }
  // The first one still answers.
  httplib::Client c("127.0.0.1", first.port());
  auto r = c.Get("/api/state");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

TEST(Dashboard, DestructorStopsServing) {
  AssetsDir a;
  FakeStation st;
  int port = 0;
  {
    Dashboard d(options(a), st.snapshot(), st.command());
    port = d.port();
    httplib::Client c("127.0.0.1", port);
    ASSERT_TRUE(c.Get("/api/state"));
  }
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(1);
  EXPECT_FALSE(c.Get("/api/state"));
}

}  // namespace
}  // namespace microrov::station
