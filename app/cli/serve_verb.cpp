// graspscope: app/cli/serve_verb.cpp — `graspscope serve`: the viewer in a browser, for a machine
// with no display reached over an SSH tunnel.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "app/cli/cli_support.h"
#include "app/cli/render_flags.h"
#include "app/cli/verbs.h"
#include "app/server/serve_request.h"
#include "engine/core/error.h"
#include "engine/core/log.h"

namespace graspscope::app {
namespace {

void runServe(ServeRequest o, const CLI::App& verb) {
  o.given = givenFlags(verb);
  if (const std::string warning = bindWarning(o.bind); !warning.empty()) Log::warn(warning);
  // Ctrl+C and kill stop the server cleanly (annotations saved): every thread made from here
  // on inherits the blocked signals, and one thread waits for them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::atomic<ViewerServer*> running{nullptr};
  std::atomic<bool> stopped{false};
  std::thread watcher([&] {
    int signal = 0;
    sigwait(&signals, &signal);
    if (stopped) return;
    stopped = true;
    if (ViewerServer* s = running.load()) {
      s->stop();
    } else {
      std::_Exit(130);  // still loading: nothing is written yet
    }
  });
  const auto stopWatcher = [&] {
    if (!stopped.exchange(true)) pthread_kill(watcher.native_handle(), SIGTERM);
    watcher.join();
  };
  try {
    ViewerServer server(o);
    running = &server;
    std::printf("graspscope serve: %s\n", server.url().c_str());
    std::printf(
        "  from another machine: ssh -L %d:localhost:%d HOST, then open the URL there; Ctrl+C "
        "stops\n",
        server.port(), server.port());
    std::fflush(stdout);
    server.run();
    running = nullptr;
  } catch (...) {
    running = nullptr;
    stopWatcher();
    throw;
  }
  stopWatcher();
  Log::info("serve: stopped (annotations saved)");
}

}  // namespace

void addServeVerb(CLI::App& root) {
  auto o = std::make_shared<ServeRequest>();
  CLI::App* verb = root.add_subcommand(
      "serve",
      "Serve the viewer to a browser (WebGL2): for a machine without a display, through an SSH "
      "tunnel");
  o->input.add(*verb);
  o->picture.add(*verb);
  verb->add_option("--view", o->view,
                   "Open on a view JSON (camera, display, frame) saved by the window, the page "
                   "or render --save-view");
  verb->add_flag("--z-up", o->zUp,
                 "Turntable about +z (world-frame clouds) instead of the table's normal");
  verb->add_option("--port", o->port, "TCP port (0: any free one)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  verb->add_option("--bind", o->bind,
                   "Address to listen on; anything but loopback is reachable from other "
                   "machines (warned)")
      ->capture_default_str();
  verb->add_option("--token", o->token,
                   "The secret every request must carry (default: a random 128-bit one, in the "
                   "printed URL)");
  verb->add_option("--connections", o->threads, "Connections served at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  verb->add_option("--max-body", o->maxBodyBytes, "Largest request body accepted (bytes)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1024), std::size_t(64) << 20));
  verb->footer(
      "Prints http://127.0.0.1:PORT/?token=TOKEN. On a remote machine: `ssh -L "
      "8765:localhost:8765 HOST`, run serve there, open the URL in a local browser.\nIn the "
      "page: left drag rotates, right or shift+left drag pans, wheel zooms to the cursor, "
      "click inspects a point or grasp; R resets the camera.");
  verb->callback([o, verb] { runServe(*o, *verb); });
}

}  // namespace graspscope::app
