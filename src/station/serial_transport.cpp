#include "microrov/station/serial_transport.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace microrov::station {

namespace {
speed_t speed_of(unsigned baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    default: return B0;
  }
}
}  // namespace

SerialTransport::SerialTransport(std::string device, unsigned baud) : device_(std::move(device)), baud_(baud) {
  if (speed_of(baud_) == B0)
    throw std::runtime_error("--baud: " + std::to_string(baud_) + " is not a serial baud rate (9600 .. 921600)");
  open_port();
}

SerialTransport::~SerialTransport() { close_port(); }

void SerialTransport::open_port() {
  const int fd = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(device_ + ": cannot open: " + std::strerror(errno));
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    const int e = errno;
    ::close(fd);
    throw std::runtime_error(device_ + ": not a serial port: " + std::strerror(e));
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed_of(baud_));
  ::cfsetospeed(&t, speed_of(baud_));
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    const int e = errno;
    ::close(fd);
    throw std::runtime_error(device_ + ": cannot set " + std::to_string(baud_) + " baud 8N1: " + std::strerror(e));
  }
  fd_ = fd;
}

void SerialTransport::close_port() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  unsent_ += queue_.size();  // for a vehicle that is gone; a reopened port starts clean
  queue_.clear();
}

void SerialTransport::flush() {
  std::size_t done = 0;
  while (fd_ >= 0 && done < queue_.size()) {
    const ssize_t w = ::write(fd_, queue_.data() + done, queue_.size() - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else if (w < 0 && errno == EAGAIN) {
      break;  // no room now: the rest waits for the next send or advance
    } else {
      queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(done));
      close_port();  // the port went away: advance() reopens it
      return;
    }
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(done));
}

void SerialTransport::send(const std::uint8_t* data, std::size_t n) {
  if (fd_ >= 0) flush();
  // With the queue empty, a send of any size is begun (a relayed burst may exceed the queue) and
  // its tail waits: a frame is never cut.
  if (fd_ < 0 || (!queue_.empty() && queue_.size() + n > queue_limit)) {
    unsent_ += n;
    return;
  }
  queue_.insert(queue_.end(), data, data + n);
  flush();
}

std::vector<std::uint8_t> SerialTransport::advance(double dt_s) {
  std::vector<std::uint8_t> out;
  const auto timeout = std::chrono::duration<double>(dt_s > 0.0 ? dt_s : 0.0);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout);
  if (fd_ < 0) {
    if (std::chrono::steady_clock::now() >= next_try_) {
      next_try_ = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      try {
        open_port();
        ++reopens_;
      } catch (const std::runtime_error&) {
      }
    }
    if (fd_ < 0) {
      std::this_thread::sleep_until(end);
      return out;
    }
  }
  flush();
  for (;;) {
    std::uint8_t buf[4096];
    const ssize_t r = ::read(fd_, buf, sizeof buf);
    if (r > 0) {
      out.insert(out.end(), buf, buf + r);
      continue;
    }
    if (r < 0 && errno != EAGAIN && errno != EINTR) {  // EIO: the other end of a pty closed
      close_port();
      break;
    }
    if (!out.empty()) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()).count();
    if (left <= 0) break;
    pollfd p{fd_, POLLIN, 0};
    const int n = ::poll(&p, 1, static_cast<int>(left));
    if (n <= 0) break;
    if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) {
      if (!(p.revents & POLLIN)) {
        close_port();
        break;
      }
    }
  }
  return out;
}

double SerialTransport::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string SerialTransport::describe() const { return device_ + " at " + std::to_string(baud_) + " baud"; }

}  // namespace microrov::station
