// The station's live web dashboard: serves the page (index.html and its assets) and a small JSON
// API over HTTP on its own thread. GET /api/state returns the station's snapshot, POST
// /api/command passes an operator command to the station. Off the loopback interface a token is
// required; with a token every request must carry it (header `Authorization: Bearer TOKEN` or
// query parameter `token=TOKEN`).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace microrov::station {

struct DashboardOptions {
  std::string host = "127.0.0.1";
  int port = 8080;         // 0: an ephemeral port (see port())
  std::string token;       // empty: none, allowed only when host is a loopback address
  std::string assets_dir;  // index.html, dashboard.js, dashboard.css, uPlot.iife.min.js, uPlot.min.css
  // One request per connection, which must arrive whole within this time (slow clients are
  // cut), and at most this many connections being served per client address (503 beyond).
  double request_timeout_s = 5.0;
  int connections_per_client = 8;
};

class Dashboard {
 public:
  // Both are called from the HTTP threads, never two at once (the dashboard serialises them),
  // but concurrently with the station's own loop: they must be safe against that.
  using Snapshot = std::function<nlohmann::json()>;
  // Returns {"ok": bool, "message": "..."}.
  using Command = std::function<nlohmann::json(const nlohmann::json& request)>;

  // Starts serving on its own thread. Throws std::invalid_argument when host is not loopback
  // (127.0.0.0/8, ::1, localhost) and token is empty, or assets_dir lacks index.html;
  // std::runtime_error naming host:port when it cannot bind.
  Dashboard(DashboardOptions opt, Snapshot snapshot, Command command);
  ~Dashboard();  // stops the server and joins its thread
  Dashboard(const Dashboard&) = delete;
  Dashboard& operator=(const Dashboard&) = delete;

  int port() const;
  std::string url() const;  // http://host:port/ (with ?token=... when a token is set)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The page and uPlot as this build installed them (the build tree's station/web).
std::string default_dashboard_assets();

}  // namespace microrov::station
