// A fixed-capacity queue of USB packets between exactly one producer and one consumer that may run in
// different contexts (the main loop and the USB interrupt), without locks: the producer alone writes
// write_, the consumer alone writes read_, both free-running 32-bit counters published with release stores
// and read with acquire loads (std::atomic<uint32_t>, lock-free plain loads/stores on the Cortex-M4). A slot
// is written only while it is free in the producer's view and read only while it is full in the consumer's,
// so a slot is never touched by both sides at once.
//
// Flushing: the consumer may drop everything (ConsumerDiscardAll). The producer may not move read_; it asks
// instead (ProducerDiscardAll): the consumer drops every packet pushed before the request the next time it
// looks. Until then those slots still count as used, so the producer never overwrites a slot being read.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace magav::usb {

struct QueuedPacket {
  static constexpr size_t kMaxSize = 64;
  uint8_t data[kMaxSize];
  uint8_t size;
  uint8_t endpoint;  // the endpoint it goes out on / came in on
};

template <size_t Capacity>
class PacketQueue {
  static_assert(Capacity > 0 && (Capacity & (Capacity - 1)) == 0, "capacity must be a power of two");
  static_assert(std::atomic<uint32_t>::is_always_lock_free);

 public:
  // ---- producer side ----
  size_t FreeSlots() const {
    return Capacity - static_cast<size_t>(write_.load(std::memory_order_relaxed) -
                                          read_.load(std::memory_order_acquire));
  }
  // The slot to fill, or nullptr when full. Nothing is visible to the consumer before Commit().
  QueuedPacket* Reserve() {
    if (FreeSlots() == 0) return nullptr;
    return &slots_[write_.load(std::memory_order_relaxed) & (Capacity - 1)];
  }
  void Commit() { write_.store(write_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
  void ProducerDiscardAll() {
    discard_until_.store(write_.load(std::memory_order_relaxed), std::memory_order_release);
  }

  // ---- consumer side ----
  // The oldest packet, or nullptr when empty.
  const QueuedPacket* Front() {
    uint32_t read = read_.load(std::memory_order_relaxed);
    const uint32_t discard_until = discard_until_.load(std::memory_order_acquire);
    if (static_cast<int32_t>(discard_until - read) > 0) {
      read = discard_until;
      read_.store(read, std::memory_order_release);
    }
    if (read == write_.load(std::memory_order_acquire)) return nullptr;
    return &slots_[read & (Capacity - 1)];
  }
  void Pop() { read_.store(read_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
  void ConsumerDiscardAll() { read_.store(write_.load(std::memory_order_acquire), std::memory_order_release); }

  // Either side, for tests and statistics: packets in the queue (including ones awaiting a discard).
  size_t size() const {
    return static_cast<size_t>(write_.load(std::memory_order_acquire) - read_.load(std::memory_order_acquire));
  }
  static constexpr size_t capacity() { return Capacity; }

 private:
  QueuedPacket slots_[Capacity]{};
  std::atomic<uint32_t> write_{0};
  std::atomic<uint32_t> read_{0};
  std::atomic<uint32_t> discard_until_{0};
};

}  // namespace magav::usb
