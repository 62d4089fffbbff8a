#include "microrov/station/dashboard.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "dashboard_address.hpp"
#include "dashboard_server.hpp"

namespace microrov::station {

namespace {

// The server module, loaded once and kept for the life of the process (its threads and httplib's
// statics outlive any one dashboard).
DashboardOpen server_module() {
  static std::mutex m;
  static DashboardOpen open = nullptr;
  const std::lock_guard<std::mutex> lock(m);
  if (open) return open;
  void* handle = ::dlopen(MICROROV_DASHBOARD_MODULE, RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error(std::string("dashboard: cannot load its server: ") + ::dlerror());
  void* symbol = ::dlsym(handle, "microrov_dashboard_open");
  if (!symbol) throw std::runtime_error(std::string("dashboard: ") + MICROROV_DASHBOARD_MODULE + " has no microrov_dashboard_open");
  std::memcpy(&open, &symbol, sizeof open);  // POSIX: a function's address from dlsym
  return open;
}

}  // namespace

struct Dashboard::Impl {
  DashboardOptions opt;
  std::unique_ptr<DashboardServer> server;
};

Dashboard::Dashboard(DashboardOptions opt, Snapshot snapshot, Command command) {
  if (opt.host.empty()) throw std::invalid_argument("dashboard: the host is empty");
  if (opt.port < 0 || opt.port > 65535)
    throw std::invalid_argument("dashboard: port " + std::to_string(opt.port) + " is outside 0..65535");
  for (const char c : opt.token)
    if (c < '!' || c > '~')
      throw std::invalid_argument("dashboard: the token must be printable ASCII without spaces");
  if (opt.token.empty() && !is_loopback(opt.host))
    throw std::invalid_argument("dashboard: host " + opt.host +
                                " is not a loopback address; serving beyond this computer needs a token");
  if (!(opt.request_timeout_s >= 0.1 && opt.request_timeout_s <= 600.0))
    throw std::invalid_argument("dashboard: the request timeout must be 0.1 .. 600 s");
  if (opt.connections_per_client < 1 || opt.connections_per_client > 1000)
    throw std::invalid_argument("dashboard: connections per client must be 1 .. 1000");
  if (!snapshot || !command) throw std::invalid_argument("dashboard: snapshot and command handlers are required");
  const std::filesystem::path index = std::filesystem::path(opt.assets_dir) / "index.html";
  std::error_code ec;
  if (opt.assets_dir.empty() || !std::filesystem::is_regular_file(index, ec))
    throw std::invalid_argument("dashboard: " + index.string() + " not found (assets directory '" +
                                opt.assets_dir + "')");
  const DashboardOpen open = server_module();
  impl_ = std::make_unique<Impl>();
  impl_->server.reset(open(opt, std::move(snapshot), std::move(command)));
  impl_->opt = std::move(opt);
}

Dashboard::~Dashboard() = default;

int Dashboard::port() const { return impl_->server->port(); }

std::string Dashboard::url() const {
  const std::string& h = impl_->opt.host;
  std::string u = "http://" + (is_ipv6_literal(h) ? "[" + h + "]" : h) + ":" + std::to_string(port()) + "/";
  if (!impl_->opt.token.empty()) u += "?token=" + percent_encode(impl_->opt.token);
  return u;
}

std::string default_dashboard_assets() { return MICROROV_STATION_ASSETS; }

}  // namespace microrov::station
