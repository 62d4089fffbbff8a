// The dashboard's HTTP server as the station sees it: a module (libmicrorov_dashboard_http.so)
// that Dashboard loads on first use, so that only a station serving the dashboard loads
// cpp-httplib with OpenSSL, brotli and zlib (6 ms of every start of the CLI otherwise).
#pragma once

#include "microrov/station/dashboard.hpp"

namespace microrov::station {

struct DashboardServer {
  virtual ~DashboardServer() = default;  // stops the server and joins its thread
  virtual int port() const = 0;
};

// Serves on its own thread; the options are already checked. Throws std::runtime_error naming
// host:port when it cannot bind.
extern "C" DashboardServer* microrov_dashboard_open(const DashboardOptions& opt, Dashboard::Snapshot snapshot,
                                                   Dashboard::Command command);
using DashboardOpen = decltype(&microrov_dashboard_open);

}  // namespace microrov::station
