// A single-producer, single-consumer ring of fixed-size records in storage allocated once:
// the control period pushes (never blocks, never allocates; a full ring refuses the record),
// the log writer thread pops.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

namespace wheeltwin::runtime::flightlog {

/// Lock-free SPSC ring of records of record_bytes each.
class RecordRing {
 public:
  /// Allocates room for at least capacity records (rounded up to a power of two). Set-up only.
  void allocate(std::size_t capacity, std::size_t record_bytes) {
    std::size_t c = 1;
    while (c < capacity) c <<= 1;
    capacity_ = c;
    record_bytes_ = record_bytes;
    storage_ = std::make_unique<std::uint8_t[]>(c * record_bytes);
    head_.store(0);
    tail_.store(0);
  }

  /// Producer: copies record_bytes from record into the ring. False when full.
  bool push(const std::uint8_t* record) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= capacity_) return false;
    std::memcpy(slot(head), record, record_bytes_);
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer: the oldest record, or nullptr when empty. Valid until pop().
  const std::uint8_t* front() const noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return nullptr;
    return slot(tail);
  }
  /// Consumer: releases the record front() returned.
  void pop() noexcept {
    tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }

  std::size_t capacity() const noexcept { return capacity_; }
  std::size_t record_bytes() const noexcept { return record_bytes_; }

 private:
  std::uint8_t* slot(std::uint64_t i) const noexcept {
    return storage_.get() + (i & (capacity_ - 1)) * record_bytes_;
  }

  std::unique_ptr<std::uint8_t[]> storage_;
  std::size_t capacity_ = 0;
  std::size_t record_bytes_ = 0;
  // producer and consumer indices on separate cache lines
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
};

}  // namespace wheeltwin::runtime::flightlog
