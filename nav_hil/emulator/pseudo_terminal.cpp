// The pseudo-terminal behind --link (openpty, raw mode, the symlink) and its vanish/replug.
#include "pseudo_terminal.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace nav_hil::emulator {

void Pty::open() {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) {
    throw std::runtime_error(std::string("openpty: ") + std::strerror(errno));
  }
  termios t{};
  tcgetattr(slave, &t);
  cfmakeraw(&t);  // bytes as they are: no echo, no line editing, no CR/LF translation
  tcsetattr(slave, TCSANOW, &t);
  master_ = master;
  slave_ = slave;  // kept open, so the master never sees EIO while the driver reconnects
  const char* name = ttyname(slave);
  ::unlink(link_.c_str());
  if (!name || ::symlink(name, link_.c_str()) != 0) {
    throw std::runtime_error("cannot link " + link_ + " to the pty");
  }
  std::printf("sick_emulator: %s -> %s\n", link_.c_str(), name);
}

void Pty::close() {
  ::unlink(link_.c_str());
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
}

std::vector<uint8_t> Pty::read(int timeout_ms) {
  pollfd p{master_, POLLIN, 0};
  std::vector<uint8_t> out;
  if (::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN)) {
    uint8_t buf[512];
    const ssize_t n = ::read(master_, buf, sizeof(buf));
    if (n > 0) out.assign(buf, buf + n);
  }
  return out;
}

void Pty::write(const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (n <= 0) return;  // nobody reads: the bytes are lost, as on a real line
    done += static_cast<size_t>(n);
  }
}

VanishSchedule::Event VanishSchedule::update(double t, Pty& pty) {
  if (at_s_ >= 0.0 && !vanished_ && t >= at_s_) {
    pty.close();
    vanished_ = true;
    std::printf("sick_emulator: port gone for %.1f s\n", for_s_);
    return Event::kGone;
  }
  if (vanished_ && !pty.isOpen() && t >= at_s_ + for_s_) {
    pty.open();
    return Event::kBack;
  }
  return Event::kNone;
}

}  // namespace nav_hil::emulator
