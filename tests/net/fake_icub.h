// A fake iCub for tests, written from the traces of ../shared/reference/yarp/ and independent of
// Periskin's encoder: its name server answers one-shot queries as nameserver-text.trace shows,
// and each of its ports answers a reader's header and "~r" as read-vector-*.trace shows, then
// streams Stamp'ed Vectors laid out by hand (index, block lengths, the three blocks).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "net/socket.h"

namespace periskin::testing {

struct RobotPort {
  std::string name;   // "/icub/torso/state:o"
  std::size_t width;  // values per frame
  int part;           // passed to the frame generator
};

enum class Misbehaviour { None, DropMidFrame, Garbage };

// The value of element j of `part` at frame k: a different smooth signal per part.
double fake_signal(int part, int k, std::size_t j);

// One Stamp'ed yarp::sig::Vector message as a real BufferedPort<Vector> sends it.
std::string fake_vector_frame(int seq, double time, const std::vector<double>& v);

class FakeRobot {
 public:
  using Generator = std::function<std::vector<double>(const RobotPort&, int frame)>;
  // Streams `frames` frames per port (time 1000 + 0.01 k: 100 Hz) to whoever reads it, as fast
  // as the reader takes them. DropMidFrame / Garbage: halfway, the first connection of each port
  // breaks off inside a frame / sends 64 bytes of garbage (that frame is lost, the next
  // connection goes on with the one after it).
  // `name_server_port`: where its name server listens (0: the system picks; a restarted robot
  // takes the port of the one before, as a real one comes back at the same name server).
  FakeRobot(std::vector<RobotPort> ports, int frames, Misbehaviour mis = Misbehaviour::None, Generator gen = {},
            int name_server_port = 0);
  ~FakeRobot();
  FakeRobot(const FakeRobot&) = delete;
  FakeRobot& operator=(const FakeRobot&) = delete;
  // Stops writing (a generator that is waiting finishes its frame, which is not sent); the
  // destructor then closes everything.
  void halt();
  net::Endpoint name_server() const { return {"127.0.0.1", names_.port()}; }

 private:
  void serve_names();
  void serve_port(std::size_t i);
  std::vector<RobotPort> ports_;
  int frames_;
  Misbehaviour mis_;
  Generator gen_;
  net::Listener names_;
  std::vector<net::Listener> listeners_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
};

}  // namespace periskin::testing
