// graspscope: app/server/http_server.cpp — ViewerServer: cpp-httplib (Debian's) routes onto the
// ViewerApi, with the token, host and size checks every request passes first.
#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "app/server/scene_payload.h"
#include "app/server/serve_request.h"
#include "app/server/served_files.h"
#include "app/server/viewer_api.h"
#include "engine/core/error.h"
#include "engine/core/log.h"

// Last: httplib pulls in <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace graspscope::app {
namespace {

constexpr const char* kCookie = "graspscope_token";

std::string randomToken() {
  std::random_device device;
  std::array<std::uint32_t, 4> words{};
  for (auto& w : words)
    w = device();
  char text[33];
  std::snprintf(text, sizeof text, "%08x%08x%08x%08x", words[0], words[1], words[2], words[3]);
  return text;
}

// Compares without an early exit, so the time taken says nothing of how much matched.
bool sameSecret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string cookieValue(const httplib::Request& r, const std::string& name) {
  const std::string cookies = r.get_header_value("Cookie");
  std::size_t at = 0;
  while (at < cookies.size()) {
    std::size_t end = cookies.find(';', at);
    if (end == std::string::npos) end = cookies.size();
    std::string part = cookies.substr(at, end - at);
    const std::size_t first = part.find_first_not_of(' ');
    part = first == std::string::npos ? "" : part.substr(first);
    if (part.rfind(name + "=", 0) == 0) return part.substr(name.size() + 1);
    at = end + 1;
  }
  return {};
}

bool isLoopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

void send(httplib::Response& res, const ApiReply& reply) {
  res.status = reply.status;
  if (reply.body) res.set_content(*reply.body, reply.contentType.c_str());
  if (reply.closeConnection) res.set_header("Connection", "close");
}

void sendError(httplib::Response& res, int status, const std::string& message, bool close = false) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", message}}.dump(), "application/json");
  if (close) res.set_header("Connection", "close");
}

std::uint64_t numberParam(const httplib::Request& r, const char* name) {
  const std::string text = r.get_param_value(name);
  std::size_t used = 0;
  const unsigned long long n = std::stoull(text, &used);
  if (used != text.size()) throw std::invalid_argument(name);
  return n;
}

ViewerOptions viewerOptions(const ServeRequest& o) {
  ViewerOptions vo = viewerOptionsFor(o.input, o.picture, o.view, o.given, o.zUp);
  vo.session.editsAnnotations = true;
  // The browser draws the picture itself: the controller composes, it never draws.
  vo.interactivePointBudget = 0;
  return vo;
}

std::filesystem::path servedRoot(const ServeRequest& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path input(o.input.input);
  if (o.input.input.empty() || o.input.input.rfind("builtin", 0) == 0) return {};
  if (fs::is_directory(input, ec)) return input;
  return input.parent_path().empty() ? fs::path(".") : input.parent_path();
}

}  // namespace

std::string bindWarning(const std::string& host) {
  if (isLoopback(host)) return {};
  return "--bind " + host +
         ": the viewer is reachable from other machines (anyone with the token can read the "
         "dataset's files and write annotations); the safe way is the default 127.0.0.1 and "
         "an SSH tunnel";
}

struct ViewerServer::State {
  ServeRequest request;
  std::string token;
  ViewerApi api;
  ServedFolder files;
  httplib::Server http;
  int port = 0;

  State(const ServeRequest& r, ViewerOptions options)
      : request(r),
        token(r.token.empty() ? randomToken() : r.token),
        api(std::move(options)),
        files(servedRoot(r)) {}

  bool hostAllowed(const httplib::Request& req) const {
    // A page of another site may resolve its own name to 127.0.0.1 (DNS rebinding); a
    // loopback server only answers requests addressed to a loopback name.
    if (!isLoopback(request.bind)) return true;
    std::string host = req.get_header_value("Host");
    if (host.empty()) return true;  // HTTP/1.0 clients send none
    if (host.front() == '[') {
      const auto close = host.find(']');
      host = close == std::string::npos ? host : host.substr(1, close - 1);
    } else if (const auto colon = host.rfind(':'); colon != std::string::npos) {
      host = host.substr(0, colon);
    }
    return isLoopback(host);
  }

  bool authorised(const httplib::Request& req) const {
    if (req.has_param("token")) return sameSecret(req.get_param_value("token"), token);
    if (req.has_header("X-Graspscope-Token"))
      return sameSecret(req.get_header_value("X-Graspscope-Token"), token);
    return sameSecret(cookieValue(req, kCookie), token);
  }

  void routes() {
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (!hostAllowed(req)) {
        sendError(res, 403, "this server answers requests for 127.0.0.1 or localhost only", true);
        return httplib::Server::HandlerResponse::Handled;
      }
      if (!authorised(req)) {
        if (req.method == "GET" && req.path == "/") {
          // A link from a report, in a browser that has not opened the printed URL yet.
          res.status = 403;
          res.set_content(
              "<!doctype html><meta charset=utf-8><title>graspscope</title><body style=\"font:"
              "14px system-ui;margin:2em\"><h1>graspscope serve</h1><p>This viewer needs its "
              "token: open the URL <code>graspscope serve</code> printed (<code>http://…/?token=…"
              "</code>) once in this browser; links then work without it.</p>",
              "text/html; charset=utf-8");
          return httplib::Server::HandlerResponse::Handled;
        }
        sendError(res, 403,
                  "this viewer needs its token: open the URL `graspscope serve` printed "
                  "(…/?token=…)",
                  true);
        return httplib::Server::HandlerResponse::Handled;
      }
      res.set_header("Cache-Control", "no-store");
      res.set_header("X-Content-Type-Options", "nosniff");
      res.set_header("Referrer-Policy", "no-referrer");
      return httplib::Server::HandlerResponse::Unhandled;
    });
    http.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
          try {
            std::rethrow_exception(ep);
          } catch (const std::exception& e) {
            sendError(res, 400, std::string("bad request: ") + e.what(), true);
          } catch (...) {
            sendError(res, 500, "internal error", true);
          }
        });
    http.Get("/", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(std::string(*webAsset("index.html")), "text/html; charset=utf-8");
      // The page's own requests carry the token as a cookie. Lax: a link from a report (a top-
      // level navigation) carries it too; another site's requests and forms never do.
      res.set_header("Set-Cookie",
                     std::string(kCookie) + "=" + token + "; Path=/; HttpOnly; SameSite=Lax");
      res.set_header("Content-Security-Policy",
                     "default-src 'self'; img-src 'self' data:; connect-src 'self'; "
                     "object-src 'none'; base-uri 'none'; frame-ancestors 'none'");
    });
    http.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) {
      res.status = 204;  // none: browsers ask anyway
    });
    http.Get(R"(/static/([A-Za-z0-9_.-]+))",
             [](const httplib::Request& req, httplib::Response& res) {
               const std::string name = req.matches[1];
               const auto asset = webAsset(name);
               if (!asset) return sendError(res, 404, "no page file " + name);
               res.set_content(std::string(*asset), contentTypeFor(name).c_str());
             });
    http.Get(R"(/shaders/([A-Za-z0-9_.-]+))",
             [](const httplib::Request& req, httplib::Response& res) {
               const std::string name = req.matches[1];
               const auto source = webGlShader(name);
               if (!source) return sendError(res, 404, "no shader " + name);
               res.set_content(*source, "text/plain; charset=utf-8");
             });
    http.Get(R"(/files/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
      std::string why;
      const auto path = files.resolve(req.matches[1].str(), why);
      if (!path) return sendError(res, 404, req.matches[1].str() + ": " + why);
      std::ifstream in(*path, std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      if (!in && !in.eof()) return sendError(res, 500, "cannot read " + req.matches[1].str());
      res.set_content(bytes.str(), contentTypeFor(path->filename().string()).c_str());
    });
    const auto post = [this](const char* path, ApiReply (ViewerApi::*call)(const std::string&)) {
      http.Post(path, [this, call](const httplib::Request& req, httplib::Response& res) {
        send(res, (api.*call)(req.body));
      });
    };
    post("/api/picture", &ViewerApi::picture);
    post("/api/inspect", &ViewerApi::inspect);
    post("/api/annotate", &ViewerApi::annotate);
    post("/api/view", &ViewerApi::saveView);
    http.Get("/api/settings", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(settingsJson().dump(), "application/json");
    });
    http.Get("/api/cloud", [this](const httplib::Request& req, httplib::Response& res) {
      send(res, api.cloud(numberParam(req, "generation")));
    });
    http.Get("/api/field", [this](const httplib::Request& req, httplib::Response& res) {
      send(res, api.field(numberParam(req, "generation"), req.get_param_value("name")));
    });
    http.Get("/api/visibility", [this](const httplib::Request& req, httplib::Response& res) {
      send(res, api.visibility(req.get_param_value("key")));
    });
  }
};

ViewerServer::ViewerServer(const ServeRequest& o) {
  if (o.port < 0 || o.port > 65535)
    throw Error("--port must be between 0 and 65535, not " + std::to_string(o.port));
  if (o.threads < 1 || o.threads > 256) throw Error("--threads must be between 1 and 256");
  if (!o.token.empty() && o.token.size() < 16)
    throw Error("--token must be at least 16 characters (a guessable token protects nothing)");
  state_ = std::make_unique<State>(o, viewerOptions(o));
  State& s = *state_;
  s.routes();
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second server on the
  // same port would start and silently share the connections with the first.
  s.http.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.http.set_payload_max_length(o.maxBodyBytes);
  s.http.set_read_timeout(10, 0);
  s.http.set_write_timeout(30, 0);
  s.http.set_keep_alive_timeout(2);
  s.http.set_keep_alive_max_count(1000);
  const int threads = o.threads;
  s.http.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<size_t>(threads));
  };
  if (o.port == 0) {
    s.port = s.http.bind_to_any_port(o.bind);
    if (s.port < 0) throw Error("--bind " + o.bind + ": cannot listen there");
  } else {
    if (!s.http.bind_to_port(o.bind, o.port))
      throw Error("--port " + std::to_string(o.port) + " on " + o.bind +
                  ": cannot listen there (in use? try another --port, or 0 for any free one)");
    s.port = o.port;
  }
}

ViewerServer::~ViewerServer() {
  if (state_) state_->http.stop();
}

int ViewerServer::port() const {
  return state_->port;
}
const std::string& ViewerServer::token() const {
  return state_->token;
}

std::string ViewerServer::url() const {
  const std::string& host = state_->request.bind;
  const std::string shown = host == "0.0.0.0" || host == "::"     ? "127.0.0.1"
                            : host.find(':') != std::string::npos ? "[" + host + "]"
                                                                  : host;
  return "http://" + shown + ":" + std::to_string(state_->port) + "/?token=" + state_->token;
}

void ViewerServer::run() {
  state_->http.listen_after_bind();
}

void ViewerServer::stop() {
  state_->http.stop();
}

}  // namespace graspscope::app
