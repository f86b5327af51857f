// The reader thread of a remote output port.
#include "net/remote_reader.h"

#include "net/bottle.h"

namespace periskin::net {

// ---- [SECTION] Backoff ---------------------------------------------------------------------

Duration Backoff::next() {
  const Duration d = next_;
  next_ = std::min(max_, next_ * 2);
  return d;
}

const char* link_state_name(LinkState s) {
  switch (s) {
    case LinkState::Idle: return "idle";
    case LinkState::Looking: return "looking up";
    case LinkState::Connecting: return "connecting";
    case LinkState::Connected: return "connected";
    case LinkState::Lost: return "lost";
    case LinkState::Stopped: return "stopped";
  }
  return "?";
}

// ---- [SECTION] RemoteReader ----------------------------------------------------------------

RemoteReader::RemoteReader(RemoteReaderOptions options)
    : options_(std::move(options)), queue_(options_.capacity) {
  status_.source = options_.source;
  thread_ = std::thread([this] { run(); });
}

RemoteReader::~RemoteReader() { stop(); }

void RemoteReader::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_.exchange(true)) {
      // already stopping; fall through to join
    }
  }
  wake_.notify_all();
  Socket::interrupt_descriptor(live_fd_.load());
  if (thread_.joinable()) thread_.join();
  queue_.close();
  set_state(LinkState::Stopped);
}

ReaderStatus RemoteReader::status() const {
  std::lock_guard lock(mutex_);
  ReaderStatus s = status_;
  s.dropped = queue_.dropped();
  // The rate over the last second: arrivals older than that do not count.
  const auto now = Clock::now();
  std::size_t n = 0;
  for (auto t : recent_) {
    if (now - t <= std::chrono::seconds(1)) ++n;
  }
  s.rate_hz = static_cast<double>(n);
  // The text of the last message is made only when someone looks; a frame that does not decode
  // is still handed on (the consumer reports it) but shown as such here.
  if (!last_content_.empty()) {
    try {
      s.last_message = to_text(decode_binary(last_content_));
    } catch (const Error& e) {
      s.last_message = "(undecodable: " + e.message() + ")";
    }
    if (s.last_message.size() > 160) s.last_message = s.last_message.substr(0, 157) + "...";
  }
  return s;
}

void RemoteReader::set_state(LinkState st, const std::string& error) {
  std::lock_guard lock(mutex_);
  status_.state = st;
  if (!error.empty()) status_.last_error = error;
}

void RemoteReader::run() {
  Backoff backoff(options_.first_backoff, options_.max_backoff);
  while (!stopping_) {
    try {
      set_state(LinkState::Looking);
      NameClient names(options_.name_server, NameClientOptions{options_.timeout});
      const auto contact = names.query(options_.source);
      if (!contact) throw NetError(NetError::Reason::Refused, options_.source + " is not registered");
      {
        std::lock_guard lock(mutex_);
        status_.contact = contact->endpoint().to_string();
      }
      set_state(LinkState::Connecting);
      Socket sock = Socket::connect(contact->endpoint(), options_.timeout);
      live_fd_ = sock.descriptor();
      if (stopping_) break;
      Connection c = Connection::open(std::move(sock), options_.reader_name, options_.carrier, options_.timeout,
                                      options_.limits);
      c.reverse(options_.timeout);
      {
        std::lock_guard lock(mutex_);
        status_.state = LinkState::Connected;
        ++status_.connects;
      }
      backoff.reset();
      read_from(c);
    } catch (const Error& e) {
      if (stopping_) break;
      set_state(LinkState::Lost, e.message());
    }
    live_fd_ = -1;
    if (stopping_) break;
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, backoff.next(), [&] { return stopping_.load(); });
  }
}

void RemoteReader::read_from(Connection& c) {
  auto last = Clock::now();
  while (!stopping_) {
    auto m = c.read_message(Duration(200));
    if (!m) {
      if (Clock::now() - last > options_.silence) {
        throw NetError(NetError::Reason::Timeout, options_.source + " has been silent for " +
                                                      std::to_string(options_.silence.count()) + " ms");
      }
      continue;
    }
    last = Clock::now();
    if (m->command.key == 'q') {
      c.finish({}, options_.timeout);
      throw NetError(NetError::Reason::Closed, options_.source + " closed the connection");
    }
    Received r;
    r.sequence = ++sequence_;
    r.sender = options_.source;
    r.envelope = m->command.envelope();
    const std::size_t size = m->content.size();
    r.content = std::move(m->content);
    std::string last_content = r.content;
    // Acknowledged (on tcp) as soon as it is taken in: the consumer may stop the reader the
    // moment it sees the message, and the publisher must not wait for a tick.
    c.finish({}, options_.timeout);
    // The status first, so that whoever takes the message sees it counted.
    {
      std::lock_guard lock(mutex_);
      ++status_.messages;
      status_.bytes += size;
      last_content_ = std::move(last_content);
      status_.last_message_time = last;
      recent_.push_back(last);
      while (recent_.size() > 2000 || (!recent_.empty() && last - recent_.front() > std::chrono::seconds(2))) {
        recent_.pop_front();
      }
    }
    if (options_.lossless) {
      if (!queue_.push_wait(std::move(r), stopping_)) return;
    } else {
      queue_.push(std::move(r));
    }
  }
}

}  // namespace periskin::net
