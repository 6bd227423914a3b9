// graspscope: app/server/serve_request.h — `graspscope serve` as a typed request: the viewer in a
// browser. The verb fills a ServeRequest from its flags; a test (or a later caller) fills one too
// and runs the same server.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "app/session/picture_flags.h"
#include "app/session/request_parsing.h"

namespace graspscope::app {

/// Every flag of `graspscope serve`.
struct ServeRequest {
  InputFlags input;
  PictureFlags picture;
  std::string view;  ///< --view FILE.json: the opening camera, display and frame
  bool zUp = false;
  std::string bind = "127.0.0.1";
  int port = 8765;  ///< 0: any free port (tests)
  /// Empty: a random one (128 bits). Every request must carry it.
  std::string token;
  std::size_t maxBodyBytes = 1 << 20;  ///< larger request bodies are refused (413)
  int threads = 24;                    ///< connections served at once
  GivenFlags given;
  Spelling spelling = Spelling::Cli;
};

/// The server: loads the input when made (throws graspscope::Error for bad input or a port
/// that cannot be bound, before anything is served), serves until stop().
class ViewerServer {
 public:
  explicit ViewerServer(const ServeRequest& request);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  int port() const;
  const std::string& token() const;
  /// http://HOST:PORT/?token=TOKEN, what the user opens (through an SSH tunnel).
  std::string url() const;
  /// Serves until stop() (from any thread or a signal watcher).
  void run();
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The server's warning for a --bind that is not a loopback address, or empty.
std::string bindWarning(const std::string& host);

}  // namespace graspscope::app
