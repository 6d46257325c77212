#include "poleguard/base_driver/transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace poleguard::p2os {

namespace {
[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what + ": " + std::strerror(errno)); }

speed_t baudConstant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
  }
  throw std::invalid_argument("unsupported baud rate " + std::to_string(baud) + " (9600, 19200, 38400, 57600, 115200)");
}

void makeRaw(int fd, const std::string& name, speed_t speed) {
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) fail(name + ": cannot read the terminal settings");
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) fail(name + ": cannot set raw mode");
}

sockaddr_in resolve(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || !found)
    throw std::runtime_error("cannot resolve host '" + host + "'");
  sockaddr_in addr = *reinterpret_cast<sockaddr_in*>(found->ai_addr);
  freeaddrinfo(found);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  return addr;
}
}  // namespace

void setNonBlocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

int openSerialPort(const std::string& path, int baud) {
  const speed_t speed = baudConstant(baud);
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail("cannot open serial port " + path);
  makeRaw(fd, path, speed);
  tcflush(fd, TCIOFLUSH);
  return fd;
}

int connectTcp(const std::string& host, int port) {
  const sockaddr_in addr = resolve(host, port);
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail("cannot create a socket");
  if (connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int saved = errno;
    close(fd);
    errno = saved;
    fail("cannot connect to " + host + ":" + std::to_string(port));
  }
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  setNonBlocking(fd);
  return fd;
}

int listenTcp(const std::string& host, int port) {
  const sockaddr_in addr = resolve(host, port);
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail("cannot create a socket");
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 || listen(fd, 1) != 0) {
    const int saved = errno;
    close(fd);
    errno = saved;
    fail("cannot listen on " + host + ":" + std::to_string(port));
  }
  setNonBlocking(fd);
  return fd;
}

int acceptClient(int listener) {
  const int fd = accept4(listener, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd >= 0) {
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  return fd;
}

int openPseudoTerminal(std::string* device) {
  int master = -1, slave = -1;
  char name[256];
  if (openpty(&master, &slave, name, nullptr, nullptr) != 0) fail("cannot open a pseudo-terminal");
  makeRaw(slave, name, B115200);
  // Keep the slave open too, so that the master does not see a hang-up before a client opens it.
  *device = name;
  setNonBlocking(master);
  return master;
}

bool writeAll(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n > 0) {
      data += n;
      size -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd, POLLOUT, 0};
      if (poll(&p, 1, 100) < 0 && errno != EINTR) return false;
      continue;
    }
    return false;
  }
  return true;
}

long readSome(int fd, std::uint8_t* buffer, std::size_t size, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  const int ready = poll(&p, 1, timeout_ms);
  if (ready < 0) return errno == EINTR ? 0 : -1;
  if (ready == 0) return 0;
  const ssize_t n = read(fd, buffer, size);
  if (n > 0) return n;
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // EOF on a socket; on a pty master EIO when no client has the slave open: not an error for us.
  if (n < 0 && errno == EIO) return 0;
  return -1;
}

std::pair<std::string, int> loopbackHostPort(const std::string& host_port) {
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos) throw std::invalid_argument("want 127.0.0.1:PORT, not '" + host_port + "'");
  const std::string host = host_port.substr(0, colon);
  if (host != "127.0.0.1" && host != "localhost")
    throw std::invalid_argument("loopback only (127.0.0.1:PORT), not '" + host_port + "'");
  int port = -1;
  try {
    port = std::stoi(host_port.substr(colon + 1));
  } catch (const std::logic_error&) {
  }
  if (port <= 0 || port > 65535) throw std::invalid_argument("no port in '" + host_port + "'");
  return {host, port};
}

}  // namespace poleguard::p2os
