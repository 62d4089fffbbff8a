// The dashboard's defence against clients that hold connections open (slow-loris): httplib's own
// read timeout restarts with every byte, so ten clients sending a header byte every few seconds
// kept every worker thread busy and nobody else was served. Here each connection carries one
// request, which must arrive whole (headers and body) within a time limit, and one client
// address holds at most a few connections at once; the rest are answered 503 at once.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <httplib.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

namespace microrov::station {

// A connection's socket as httplib reads it, against one deadline for the whole request.
class DeadlineStream final : public httplib::Stream {
 public:
  using Clock = std::chrono::steady_clock;
  DeadlineStream(int sock, Clock::time_point read_deadline, std::chrono::milliseconds write_timeout)
      : sock_(sock), deadline_(read_deadline), write_timeout_(write_timeout) {}

  bool is_readable() const override { return begin_ < end_ || wait(POLLIN, left()); }
  bool is_writable() const override { return wait(POLLOUT, write_timeout_); }

  ssize_t read(char* ptr, std::size_t size) override {
    if (begin_ == end_) {
      if (!wait(POLLIN, left())) return -1;  // the request's time is up
      ssize_t r;
      do r = ::recv(sock_, buf_, sizeof buf_, 0);
      while (r < 0 && errno == EINTR);
      if (r <= 0) return r;
      begin_ = 0;
      end_ = static_cast<std::size_t>(r);
    }
    const std::size_t n = std::min(size, end_ - begin_);
    std::memcpy(ptr, buf_ + begin_, n);
    begin_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, std::size_t size) override {
    if (!wait(POLLOUT, write_timeout_)) return -1;
    ssize_t w;
    do w = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    while (w < 0 && errno == EINTR);
    return w;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { name_of(::getpeername, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { name_of(::getsockname, ip, port); }
  socket_t socket() const override { return sock_; }

 private:
  std::chrono::milliseconds left() const {
    return std::max(std::chrono::milliseconds(0), std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()));
  }
  bool wait(short events, std::chrono::milliseconds timeout) const {
    const Clock::time_point until = Clock::now() + timeout;
    for (;;) {
      pollfd p{sock_, events, 0};
      const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
      const int n = ::poll(&p, 1, static_cast<int>(std::max<long long>(0, ms)));
      if (n < 0 && errno == EINTR) continue;
      return n > 0 && (p.revents & (events | POLLHUP | POLLERR)) != 0;
    }
  }
  template <typename Name>
  void name_of(Name name, std::string& ip, int& port) const {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    ip.clear();
    port = -1;
    if (name(sock_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return;
    char text[INET6_ADDRSTRLEN] = {};
    if (a.ss_family == AF_INET) {
      const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
      ::inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
      port = ntohs(v4.sin_port);
    } else if (a.ss_family == AF_INET6) {
      const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
      ::inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
      port = ntohs(v6.sin6_port);
    }
    ip = text;
  }

  int sock_;
  Clock::time_point deadline_;
  std::chrono::milliseconds write_timeout_;
  char buf_[4096];
  std::size_t begin_ = 0, end_ = 0;
};

// httplib's server with the limits above on every connection it accepts.
class GuardedServer final : public httplib::Server {
 public:
  GuardedServer(std::chrono::milliseconds request_time, int per_client, int workers)
      : request_time_(request_time), per_client_(per_client) {
    new_task_queue = [workers] { return new httplib::ThreadPool(static_cast<std::size_t>(workers)); };
  }

  // httplib listens with a backlog of 5: a burst of connections (an attack, or a page loading its
  // assets beside one) would have further SYNs dropped and their clients retrying a second
  // later. listen() again on the bound socket raises it.
  void widen_backlog(int backlog) {
    if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, backlog);
  }

 private:
  bool process_and_close_socket(socket_t sock) override {
    DeadlineStream stream(sock, DeadlineStream::Clock::now() + request_time_, std::chrono::seconds(5));
    std::string client;
    int client_port = 0;
    stream.get_remote_ip_and_port(client, client_port);
    bool ok = false;
    if (admit(client)) {
      bool closed = false;
      ok = process_request(stream, true, closed, nullptr);
      release(client);
    } else {
      static constexpr char busy[] =
          "HTTP/1.1 503 Service Unavailable\r\nConnection: close\r\nContent-Type: text/plain; charset=utf-8\r\n"
          "Content-Length: 38\r\n\r\n503 too many connections from you now\n";
      stream.write(busy, sizeof busy - 1);
    }
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    return ok;
  }

  bool admit(const std::string& client) {
    const std::lock_guard<std::mutex> lock(m_);
    int& n = open_[client];
    if (n >= per_client_) return false;
    ++n;
    return true;
  }
  void release(const std::string& client) {
    const std::lock_guard<std::mutex> lock(m_);
    if (--open_[client] <= 0) open_.erase(client);
  }

  std::chrono::milliseconds request_time_;
  int per_client_;
  std::mutex m_;
  std::map<std::string, int> open_;  // connections being served, by client address
};

}  // namespace microrov::station
