#pragma once
// File descriptors for the Pioneer's links: a serial port (termios, raw 8N1), TCP (MobileSim's
// 127.0.0.1:8101) and, for the emulated robot, a TCP listener and a pseudo-terminal. Process shells
// only; the cores above never see a descriptor.
#include <cstdint>
#include <string>
#include <utility>

namespace poleguard::p2os {

// Each throws std::runtime_error naming the device or address and the system's reason.
int openSerialPort(const std::string& path, int baud);  // baud: 9600, 19200, 38400, 57600 or 115200
int connectTcp(const std::string& host, int port);
int listenTcp(const std::string& host, int port);
// "127.0.0.1:PORT" (or "localhost:PORT") into host and port; the emulators and test relays serve on
// loopback only. Throws std::invalid_argument naming what is wrong.
std::pair<std::string, int> loopbackHostPort(const std::string& host_port);
int acceptClient(int listener);  // -1 if none is waiting (non-blocking listener)
// A pseudo-terminal in raw mode; returns the master side and sets *device to the slave's path.
int openPseudoTerminal(std::string* device);

void setNonBlocking(int fd);
// Writes all of `size` bytes (waiting while the descriptor is full); false if the link is gone.
bool writeAll(int fd, const std::uint8_t* data, std::size_t size);
// Waits up to timeout_ms for `fd` to be readable; returns the bytes read (0: nothing yet), -1 if the
// link is closed or failed.
long readSome(int fd, std::uint8_t* buffer, std::size_t size, int timeout_ms);

}  // namespace poleguard::p2os
