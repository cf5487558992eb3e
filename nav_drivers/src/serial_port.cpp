#include "nav_drivers/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace nav_drivers {
namespace {

speed_t speedOf(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 500000:
      return B500000;
    default:
      throw std::runtime_error("unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

SerialPort::~SerialPort() { close(); }

void SerialPort::open(const std::string& path, int baud) {
  close();
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  fd_ = fd;
  path_ = path;
  try {
    setBaud(baud);
  } catch (...) {
    close();
    throw;
  }
}

void SerialPort::setBaud(int baud) {
  termios t{};
  if (tcgetattr(fd_, &t) != 0) {
    throw std::runtime_error("not a serial port: " + path_ + ": " + std::strerror(errno));
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  const speed_t s = speedOf(baud);
  cfsetispeed(&t, s);
  cfsetospeed(&t, s);
  if (tcsetattr(fd_, TCSANOW, &t) != 0) {
    throw std::runtime_error("cannot set " + std::to_string(baud) + " baud on " + path_ + ": " +
                             std::strerror(errno));
  }
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::vector<uint8_t> SerialPort::read(size_t max, int timeout_ms) {
  std::vector<uint8_t> out;
  if (fd_ < 0) return out;
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r <= 0) return out;
  if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) {
    if (!(p.revents & POLLIN)) {
      close();
      return out;
    }
  }
  out.resize(max);
  const ssize_t n = ::read(fd_, out.data(), max);
  if (n > 0) {
    out.resize(static_cast<size_t>(n));
    return out;
  }
  out.clear();
  if (n == 0 || (errno != EAGAIN && errno != EINTR)) close();
  return out;
}

bool SerialPort::write(const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (fd_ >= 0 && done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 100);
    } else {
      close();
    }
  }
  return fd_ >= 0;
}

}  // namespace nav_drivers
