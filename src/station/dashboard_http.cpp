// The dashboard's HTTP server (cpp-httplib), built as a module that the station loads when it
// serves the dashboard (dashboard.cpp): httplib brings OpenSSL, brotli and zlib, which every start
// of every program linking the station would load otherwise.
#include <sys/socket.h>

#include <httplib.h>

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "dashboard_address.hpp"
#include "dashboard_guard.hpp"
#include "dashboard_server.hpp"

namespace microrov::station {

namespace {

using nlohmann::json;

struct Asset {
  std::string_view name;
  std::string_view content_type;
};

// The only files the dashboard serves: a fixed list, so no request path ever reaches the file
// system.
constexpr std::array<Asset, 5> assets = {{
    {"index.html", "text/html; charset=utf-8"},
    {"dashboard.js", "text/javascript; charset=utf-8"},
    {"dashboard.css", "text/css; charset=utf-8"},
    {"uPlot.iife.min.js", "text/javascript; charset=utf-8"},
    {"uPlot.min.css", "text/css; charset=utf-8"},
}};

const Asset* find_asset(std::string_view name) {
  for (const Asset& a : assets)
    if (a.name == name) return &a;
  return nullptr;
}

// uPlot sizes its elements through element.style, which the CSP allows; 'unsafe-inline' for
// styles keeps any style attribute it may set working.
constexpr const char* content_security_policy = "default-src 'self'; style-src 'self' 'unsafe-inline'";

// Runs over the whole expected token whatever the input, so the time taken does not tell an
// attacker how many leading characters were right.
bool same_token(std::string_view given, std::string_view expected) {
  unsigned diff = given.size() == expected.size() ? 0u : 1u;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const char g = i < given.size() ? given[i] : '\0';
    diff |= static_cast<unsigned>(static_cast<unsigned char>(g) ^ static_cast<unsigned char>(expected[i]));
  }
  return diff == 0;
}

bool iequals_prefix(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) != std::tolower(static_cast<unsigned char>(prefix[i])))
      return false;
  return true;
}

std::optional<std::string> read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return s.str();
}

// The host name of a Host header ("127.0.0.1:8080", "[::1]:8080", "localhost").
std::string host_of(const std::string& header) {
  if (!header.empty() && header.front() == '[') {
    const std::size_t close = header.find(']');
    return close == std::string::npos ? header : header.substr(1, close - 1);
  }
  const std::size_t colon = header.find(':');
  return colon == std::string::npos ? header : header.substr(0, colon);
}

const char* reason(int status) {
  switch (status) {
    case 400: return "bad request";
    case 404: return "not found";
    case 405: return "method not allowed";
    case 413: return "payload too large";
    case 414: return "URI too long";
    case 431: return "request header fields too large";
    case 500: return "internal server error";
    default: return "error";
  }
}

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

void reply_json(httplib::Response& res, int status, const json& j) {
  res.status = status;
  res.set_content(dump(j), "application/json");
}

void reply_error(httplib::Response& res, int status, const std::string& message) {
  reply_json(res, status, {{"ok", false}, {"message", message}});
}

}  // namespace

// A command is under 200 bytes: a body of more is refused (413) before it is read.
constexpr std::size_t max_request_body = 4096;
// Enough for a browser's six parallel requests from each of a few clients, with the slow ones
// bounded by the request time.
constexpr int worker_threads = 32;

struct HttpDashboard final : DashboardServer {
  DashboardOptions opt;
  Dashboard::Snapshot snapshot;
  Dashboard::Command command;
  std::filesystem::path assets_dir;
  std::mutex calls;  // snapshot() and command() one at a time
  GuardedServer server;
  std::thread thread;
  std::atomic<bool> listen_returned{false};
  int bound_port = 0;

  int port() const override { return bound_port; }

  HttpDashboard(DashboardOptions o, Dashboard::Snapshot s, Dashboard::Command c)
      : opt(std::move(o)),
        snapshot(std::move(s)),
        command(std::move(c)),
        assets_dir(opt.assets_dir),
        server(std::chrono::milliseconds(static_cast<long long>(opt.request_timeout_s * 1000.0)), opt.connections_per_client,
               worker_threads) {}

  ~HttpDashboard() override {
    server.stop();
    if (thread.joinable()) thread.join();
  }

  bool authorised(const httplib::Request& req) const {
    const std::string auth = req.get_header_value("Authorization");
    if (iequals_prefix(auth, "Bearer ")) {
      std::string_view t(auth);
      t.remove_prefix(7);
      while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
      while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
      if (same_token(t, opt.token)) return true;
    }
    for (std::size_t i = 0; i < req.get_param_value_count("token"); ++i)
      if (same_token(req.get_param_value("token", i), opt.token)) return true;
    return false;
  }

  // Every request passes here first.
  httplib::Server::HandlerResponse gate(const httplib::Request& req, httplib::Response& res) const {
    if (!opt.token.empty()) {
      if (authorised(req)) return httplib::Server::HandlerResponse::Unhandled;
      res.status = 401;
      res.set_header("WWW-Authenticate", "Bearer");
      res.set_content("401 unauthorised: this dashboard needs its token "
                      "(Authorization: Bearer TOKEN, or ?token=TOKEN in the URL)\n",
                      "text/plain; charset=utf-8");
      return httplib::Server::HandlerResponse::Handled;
    }
    // Without a token, only pages served under a loopback name: a web site whose name an
    // attacker points at 127.0.0.1 (DNS rebinding) must not reach the vehicle. Exactly one Host
    // header naming a loopback host: none, an empty one or two (which a proxy and this server
    // could read differently) are refused alike.
    if (req.get_header_value_count("Host") != 1 || !is_loopback(host_of(req.get_header_value("Host")))) {
      res.status = 403;
      res.set_content("403 forbidden: without a token the dashboard answers only to one Host header with a loopback name\n",
                      "text/plain; charset=utf-8");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  }

  void serve_asset(std::string_view name, httplib::Response& res) const {
    const Asset* a = find_asset(name);
    if (!a) {
      res.status = 404;
      res.set_content("404 not found\n", "text/plain; charset=utf-8");
      return;
    }
    std::optional<std::string> body = read_file(assets_dir / std::string(a->name));
    if (!body) {
      res.status = 404;
      res.set_content(std::string(a->name) + " is missing from the dashboard's assets directory\n",
                      "text/plain; charset=utf-8");
      return;
    }
    if (a->name == "index.html" && !opt.token.empty()) {
      // The page's own script and style requests cannot add the token themselves: the links
      // to the assets get it here.
      const std::string query = "?token=" + percent_encode(opt.token);
      for (const Asset& other : assets) {
        const std::string ref = "/assets/" + std::string(other.name) + "\"";
        for (std::size_t at = body->find(ref); at != std::string::npos; at = body->find(ref, at + 1)) {
          body->insert(at + ref.size() - 1, query);
          at += query.size();
        }
      }
    }
    res.status = 200;
    res.set_content(*body, std::string(a->content_type));
  }

  void state(httplib::Response& res) {
    try {
      json j;
      {
        std::lock_guard<std::mutex> lock(calls);
        j = snapshot();
      }
      reply_json(res, 200, j);
    } catch (const std::exception& e) {
      reply_error(res, 500, std::string("snapshot failed: ") + e.what());
    } catch (...) {
      reply_error(res, 500, "snapshot failed");
    }
  }

  void post_command(const httplib::Request& req, httplib::Response& res) {
    // A JSON content type makes a cross-site form or fetch a CORS preflight, which this server
    // never grants; a foreign Origin is refused outright.
    const std::string type = req.get_header_value("Content-Type");
    const std::string_view media = std::string_view(type).substr(0, type.find(';'));
    if (!iequals_prefix(media, "application/json") || media.find_first_not_of(' ', 16) != std::string_view::npos) {
      reply_error(res, 415, "the command body must be sent as Content-Type: application/json");
      return;
    }
    if (req.has_header("Origin") && req.get_header_value("Origin") != "http://" + req.get_header_value("Host")) {
      reply_error(res, 403, "commands from another origin are refused");
      return;
    }
    const json body = json::parse(req.body, nullptr, false);
    if (body.is_discarded()) {
      reply_error(res, 400, "the command body is not valid JSON");
      return;
    }
    if (!body.is_object()) {
      reply_error(res, 400, "the command body must be a JSON object");
      return;
    }
    if (!body.contains("action") || !body["action"].is_string()) {
      reply_error(res, 400, "the command needs an \"action\" string");
      return;
    }
    try {
      json reply;
      {
        std::lock_guard<std::mutex> lock(calls);
        reply = command(body);
      }
      if (!reply.is_object() || !reply.contains("ok") || !reply["ok"].is_boolean()) {
        reply_error(res, 500, "the station gave no {\"ok\": ...} reply to " + body["action"].get<std::string>());
        return;
      }
      reply_json(res, 200, reply);
    } catch (const std::exception& e) {
      reply_error(res, 500, std::string("command failed: ") + e.what());
    } catch (...) {
      reply_error(res, 500, "command failed");
    }
  }

  void routes() {
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) { return gate(req, res); });
    server.Get("/", [this](const httplib::Request&, httplib::Response& res) { serve_asset("index.html", res); });
    server.Get(R"(/assets/(.*))", [this](const httplib::Request& req, httplib::Response& res) {
      serve_asset(req.matches.size() > 1 ? std::string(req.matches[1]) : std::string(), res);
    });
    server.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) { state(res); });
    server.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) { post_command(req, res); });
    server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (res.body.empty())
        res.set_content(std::to_string(res.status) + " " + reason(res.status) + "\n",
                        "text/plain; charset=utf-8");
    });
    // Nothing the dashboard serves is worth caching, and the page may carry the token.
    server.set_default_headers({{"Content-Security-Policy", content_security_policy},
                                {"Cache-Control", "no-store"},
                                {"X-Content-Type-Options", "nosniff"},
                                {"X-Frame-Options", "DENY"},
                                {"Referrer-Policy", "no-referrer"}});
  }
};

extern "C" DashboardServer* microrov_dashboard_open(const DashboardOptions& opt, Dashboard::Snapshot snapshot,
                                                   Dashboard::Command command) {
  auto server = std::make_unique<HttpDashboard>(opt, std::move(snapshot), std::move(command));
  HttpDashboard& d = *server;
  d.routes();
  d.server.set_payload_max_length(max_request_body);
  // httplib's default SO_REUSEPORT would let a second server share a port in use; SO_REUSEADDR
  // alone still allows a restart while old connections linger in TIME_WAIT.
  d.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // "localhost" could resolve to anything /etc/hosts says: bind the loopback address itself.
  const std::string bind_host = d.opt.host == "localhost" ? "127.0.0.1" : d.opt.host;
  errno = 0;
  bool bound = false;
  if (d.opt.port == 0) {
    d.bound_port = d.server.bind_to_any_port(bind_host);
    bound = d.bound_port > 0;
  } else {
    bound = d.server.bind_to_port(bind_host, d.opt.port);
    d.bound_port = d.opt.port;
  }
  const int bind_errno = errno;
  if (bound) d.server.widen_backlog(128);
  if (!bound) {
    std::string why = bind_errno != 0 ? std::strerror(bind_errno) : "address unavailable";
    throw std::runtime_error("dashboard: cannot listen on " + d.opt.host + ":" + std::to_string(d.opt.port) +
                             ": " + why);
  }
  d.thread = std::thread([&d] {
    d.server.listen_after_bind();
    d.listen_returned = true;
  });
  // stop() is a no-op until the server runs: wait for it, so the destructor always ends it.
  while (!d.server.is_running() && !d.listen_returned) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!d.server.is_running())
    throw std::runtime_error("dashboard: the server on " + d.opt.host + ":" + std::to_string(d.bound_port) +
                             " stopped at once");
  return server.release();
}

}  // namespace microrov::station
