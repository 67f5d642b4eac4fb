#include "magav/serial/serial_transport.h"

#include <array>
#include <cerrno>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "raw_terminal.h"

namespace magav::serial {

using device::TransportStatus;
using Clock = std::chrono::steady_clock;

namespace {

constexpr size_t kReadChunk = 4096;

// Milliseconds from now until `deadline`, rounded up, for poll(): 0 once it has passed.
int PollTimeout(Clock::time_point deadline) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
  if (left <= 0) return 0;
  return left > 60'000 ? 60'000 : static_cast<int>(left);
}

}  // namespace

std::unique_ptr<SerialTransport> SerialTransport::Open(const std::string& path, std::string* error) {
  return Open(path, SerialOptions{}, error);
}

std::unique_ptr<SerialTransport> SerialTransport::Open(const std::string& path, const SerialOptions& options,
                                                       std::string* error) {
  const std::optional<speed_t> speed = BaudToSpeed(options.baud);
  if (!speed) {
    *error = fmt::format("{} bit/s is not a standard serial line speed", options.baud);
    return nullptr;
  }
  // O_NOCTTY: the device must never become our controlling terminal (its hang-up would signal us).
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = ErrnoMessage(fmt::format("cannot open {}", path).c_str(), errno);
    return nullptr;
  }
  const auto fail = [&](std::string message) -> std::unique_ptr<SerialTransport> {
    ::close(fd);
    *error = fmt::format("{}: {}", path, message);
    return nullptr;
  };
  if (!::isatty(fd)) return fail("not a terminal (serial port) device");
  // Exclusive: a second program opening the port would steal bytes from the frames.
  if (::ioctl(fd, TIOCEXCL) != 0) return fail(ErrnoMessage("cannot get exclusive use", errno));
  termios saved{};
  std::string terminal_error;
  if (!MakeRawTerminal(fd, *speed, &saved, &terminal_error)) {
    ::ioctl(fd, TIOCNXCL);
    return fail(terminal_error);
  }
  // Bytes that waited in the port from before are the tail of someone else's conversation.
  ::tcflush(fd, TCIFLUSH);
  return std::unique_ptr<SerialTransport>(new SerialTransport(fd, path, options, saved));
}

SerialTransport::SerialTransport(int fd, std::string path, const SerialOptions& options, const termios& saved)
    : fd_(fd), path_(std::move(path)), options_(options), saved_(saved) {
  rx_.reserve(kReadChunk);
}

SerialTransport::~SerialTransport() {
  if (!closed_) {
    ::tcsetattr(fd_, TCSANOW, &saved_);
    ::ioctl(fd_, TIOCNXCL);
  }
  if (fd_ >= 0) ::close(fd_);
}

TransportStatus SerialTransport::Reopen(std::chrono::milliseconds timeout) {
  constexpr std::chrono::milliseconds kPoll{100};
  if (!closed_) {
    ::tcsetattr(fd_, TCSANOW, &saved_);
    ::ioctl(fd_, TIOCNXCL);
  }
  ::close(fd_);
  fd_ = -1;
  closed_ = true;
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    std::unique_ptr<SerialTransport> fresh = Open(path_, options_, &error_);
    if (fresh) {
      // Take over the new connection; the old framing state belongs to the lost one.
      fd_ = fresh->fd_;
      saved_ = fresh->saved_;
      fresh->fd_ = -1;
      fresh->closed_ = true;  // its destructor must not touch the terminal we now own
      earlier_resyncs_ += decoder_.errors();
      decoder_.Reset();
      rx_.clear();
      rx_pos_ = 0;
      sent_any_ = false;
      closed_ = false;
      error_.clear();
      return TransportStatus::kOk;
    }
    if (Clock::now() + kPoll > deadline) return TransportStatus::kTimeout;
    std::this_thread::sleep_for(kPoll);
  }
}

std::string SerialTransport::description() const { return fmt::format("serial device {}", path_); }

TransportStatus SerialTransport::Closed() {
  closed_ = true;
  error_ = "device disconnected";
  return TransportStatus::kClosed;
}

TransportStatus SerialTransport::Failed(const char* what, int error_number) {
  error_ = ErrnoMessage(what, error_number);
  return TransportStatus::kError;
}

TransportStatus SerialTransport::Send(std::span<const uint8_t> packet) {
  if (closed_) return Closed();
  if (packet.size() > protocol::kMaxPacketSize) {
    error_ = fmt::format("a packet of {} bytes is larger than {}", packet.size(), protocol::kMaxPacketSize);
    return TransportStatus::kError;
  }
  std::array<uint8_t, 1 + protocol::kMaxFrameSize> frame{};
  size_t size = 0;
  if (!sent_any_) frame[size++] = protocol::kFrameDelimiter;  // flushes whatever the device half-received
  const size_t encoded = protocol::EncodeFrame(packet.data(), packet.size(), frame.data() + size,
                                               frame.size() - size);
  if (encoded == 0) {
    error_ = "cannot frame the packet";
    return TransportStatus::kError;
  }
  size += encoded;
  const Clock::time_point deadline = Clock::now() + options_.write_timeout;
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd_, frame.data() + written, size - written);
    if (n > 0) {
      written += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EIO) return Closed();
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return Failed("cannot write", errno);
    // The line is full: wait for room, but not forever (a stuck port is an error, not a hang).
    pollfd waiting{fd_, POLLOUT, 0};
    const int ready = ::poll(&waiting, 1, PollTimeout(deadline));
    if (ready < 0 && errno != EINTR) return Failed("cannot wait for the port", errno);
    if (ready > 0 && (waiting.revents & POLLHUP) != 0) return Closed();
    if (ready > 0 && (waiting.revents & (POLLERR | POLLNVAL)) != 0) {
      error_ = "the port reported an error while writing";
      return TransportStatus::kError;
    }
    if (ready == 0 && Clock::now() >= deadline) {
      error_ = fmt::format("write timed out after {} ms: the port does not take data",
                           options_.write_timeout.count());
      return TransportStatus::kError;
    }
  }
  sent_any_ = true;
  return TransportStatus::kOk;
}

bool SerialTransport::TakeFrame(std::vector<uint8_t>& packet) {
  while (rx_pos_ < rx_.size()) {
    const protocol::FrameDecoder::Event event = decoder_.Push(rx_[rx_pos_++]);
    if (event == protocol::FrameDecoder::Event::kFrame) {
      packet.assign(decoder_.data(), decoder_.data() + decoder_.size());
      return true;
    }
    // kError is counted by the decoder (resyncs()); it goes on at the next frame.
  }
  rx_.clear();
  rx_pos_ = 0;
  return false;
}

TransportStatus SerialTransport::Receive(std::vector<uint8_t>& packet, std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    if (TakeFrame(packet)) return TransportStatus::kOk;
    if (closed_) {
      packet.clear();
      return Closed();
    }
    pollfd waiting{fd_, POLLIN, 0};
    const int ready = ::poll(&waiting, 1, PollTimeout(deadline));
    if (ready < 0) {
      if (errno == EINTR) continue;
      packet.clear();
      return Failed("cannot wait for the port", errno);
    }
    if (ready == 0) {
      if (Clock::now() < deadline) continue;  // poll's millisecond rounding woke us early
      packet.clear();
      return TransportStatus::kTimeout;
    }
    if ((waiting.revents & POLLNVAL) != 0) {
      packet.clear();
      error_ = "the port's file descriptor is not open";
      return TransportStatus::kError;
    }
    // Read even on POLLHUP: bytes that arrived before the hang-up come first.
    rx_.resize(kReadChunk);
    const ssize_t n = ::read(fd_, rx_.data(), rx_.size());
    if (n > 0) {
      rx_.resize(static_cast<size_t>(n));
      rx_pos_ = 0;
      continue;
    }
    rx_.clear();
    rx_pos_ = 0;
    if (n == 0 || errno == EIO) {
      closed_ = true;  // end of file or EIO: the other side closed (a pty master, an unplugged adapter)
      continue;        // returns kClosed above
    }
    if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) {
      if ((waiting.revents & POLLHUP) != 0) closed_ = true;
      continue;
    }
    packet.clear();
    return Failed("cannot read", errno);
  }
}

}  // namespace magav::serial
