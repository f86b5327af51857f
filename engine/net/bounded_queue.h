// A bounded, thread-safe FIFO between a network thread and its consumer (the tick, a writer).
// When full, push drops the oldest item and counts it: a slow consumer loses old frames, it never
// blocks the network thread nor grows memory (the iCub publishes state, the newest is what counts).
// push_wait instead waits for room (a recorder that must lose nothing): the network thread then
// stops reading and TCP's flow control slows the sender down.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

namespace periskin::net {

template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  // Returns false when an old item had to be dropped to make room.
  bool push(T item) {
    bool dropped = false;
    {
      std::lock_guard lock(mutex_);
      if (closed_) return true;
      if (items_.size() >= capacity_) {
        items_.pop_front();
        ++dropped_;
        dropped = true;
      }
      items_.push_back(std::move(item));
      ++pushed_;
    }
    ready_.notify_one();
    return !dropped;
  }

  // Waits until there is room (or `stop` becomes true, or the queue is closed); false then.
  bool push_wait(T item, const std::atomic<bool>& stop) {
    {
      std::unique_lock lock(mutex_);
      while (items_.size() >= capacity_ && !closed_ && !stop) {
        room_.wait_for(lock, std::chrono::milliseconds(50));
      }
      if (closed_ || stop) return false;
      items_.push_back(std::move(item));
      ++pushed_;
    }
    ready_.notify_one();
    return true;
  }

  std::optional<T> try_pop() {
    std::lock_guard lock(mutex_);
    if (items_.empty()) return std::nullopt;
    T v = std::move(items_.front());
    items_.pop_front();
    room_.notify_one();
    return v;
  }

  // Waits up to `timeout` for an item; nothing on timeout or once closed and empty.
  template <class Rep, class Period>
  std::optional<T> pop_for(std::chrono::duration<Rep, Period> timeout) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    T v = std::move(items_.front());
    items_.pop_front();
    room_.notify_one();
    return v;
  }

  // Everything queued, in order (what one tick takes).
  std::vector<T> drain() {
    std::lock_guard lock(mutex_);
    std::vector<T> out;
    out.reserve(items_.size());
    for (auto& v : items_) out.push_back(std::move(v));
    items_.clear();
    room_.notify_all();
    return out;
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
    room_.notify_all();
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  std::size_t capacity() const { return capacity_; }
  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }
  std::uint64_t pushed() const {
    std::lock_guard lock(mutex_);
    return pushed_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable room_;
  std::deque<T> items_;
  std::uint64_t dropped_ = 0;
  std::uint64_t pushed_ = 0;
  bool closed_ = false;
};

}  // namespace periskin::net
