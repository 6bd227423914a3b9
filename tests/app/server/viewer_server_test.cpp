// graspscope: tests/app/server/viewer_server_test.cpp — `graspscope serve` over real HTTP on
// loopback: the token and host checks, size limits, malformed requests (answered, connection
// closed, server still serving), the picture, the inspectors, annotations with conflicts.
#include "app/server/serve_request.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/scene/picture_settings.h"
#include "tests/support/cli_runner.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

// Last: httplib's <resolv.h> defines `_res`, which breaks Eigen headers included after it.
#include <httplib.h>

namespace graspscope::app {
namespace {

namespace fs = std::filesystem;
constexpr const char* kToken = "0123456789abcdef0123456789abcdef";

// A server on a private copy of the shared dataset with its ground-truth grasps, on any port.
class ServedDataset {
 public:
  explicit ServedDataset(const std::string& name) {
    root_ = test::sharedSyntheticDatasetCopy(name);
    grasps_ = (fs::path(root_).parent_path() / "grasps.npy").string();
    const test::CliResult r = test::runCli({"-q", "labels-to-grasps", root_, "-o", grasps_});
    if (r.exitCode != 0) throw std::runtime_error(r.output);
    ServeRequest o;
    o.input.input = root_;
    o.picture.grasps.path = grasps_;
    o.port = 0;
    o.token = kToken;
    o.maxBodyBytes = 64 * 1024;
    server_ = std::make_unique<ViewerServer>(o);
    thread_ = std::thread([this] { server_->run(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    client_->set_read_timeout(60, 0);
    client_->set_default_headers({{"X-Graspscope-Token", kToken}});
  }
  ~ServedDataset() {
    server_->stop();
    thread_.join();
  }
  httplib::Client& client() { return *client_; }
  httplib::Client fresh() const { return httplib::Client("127.0.0.1", server_->port()); }
  const std::string& root() const { return root_; }
  ViewerServer& server() { return *server_; }

  nlohmann::json post(const std::string& path, const nlohmann::json& body, int expect = 200) {
    const auto r = client_->Post(path.c_str(), body.dump(), "application/json");
    EXPECT_TRUE(r) << path;
    if (!r) return {};
    EXPECT_EQ(r->status, expect) << path << ": " << r->body;
    return nlohmann::json::parse(r->body, nullptr, false);
  }

 private:
  std::string root_, grasps_;
  std::unique_ptr<ViewerServer> server_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

nlohmann::json openingState() {
  return {{"size", {640, 360}}};
}

TEST(ViewerServer, EveryRequestNeedsTheToken) {
  ServedDataset s("serve_token");
  httplib::Client bare = s.fresh();
  for (const char* path : {"/", "/static/viewer.js", "/shaders/points.vert.glsl",
                           "/api/cloud?generation=0", "/files/splits.json"}) {
    const auto r = bare.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 403) << path;
    EXPECT_NE(r->body.find("token"), std::string::npos) << r->body;
  }
  EXPECT_EQ(bare.Get("/?token=0123456789abcdef0123456789abcdeX")->status, 403);
  bare.set_default_headers({{"X-Graspscope-Token", "short"}});
  EXPECT_EQ(bare.Get("/")->status, 403);
  // The printed URL works and leaves a cookie that authorises the page's own requests.
  httplib::Client page = s.fresh();
  const auto r = page.Get((std::string("/?token=") + kToken).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find("<canvas id=\"scene\""), std::string::npos);
  const std::string cookie = r->get_header_value("Set-Cookie");
  EXPECT_NE(cookie.find(std::string("graspscope_token=") + kToken), std::string::npos) << cookie;
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  page.set_default_headers({{"Cookie", std::string("graspscope_token=") + kToken}});
  EXPECT_EQ(page.Get("/static/viewer.js")->status, 200);
  EXPECT_EQ(s.server().url().rfind("http://127.0.0.1:", 0), 0u);
  EXPECT_NE(s.server().url().find(std::string("/?token=") + kToken), std::string::npos);
}

TEST(ViewerServer, AnswersOnlyRequestsForALoopbackHost) {
  ServedDataset s("serve_host");
  s.client().set_default_headers({{"X-Graspscope-Token", kToken}, {"Host", "evil.example:80"}});
  const auto r = s.client().Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);  // a rebinding page cannot reach it, even with the token
  EXPECT_FALSE(bindWarning("0.0.0.0").empty());
  EXPECT_TRUE(bindWarning("127.0.0.1").empty());
  EXPECT_TRUE(bindWarning("localhost").empty());
}

TEST(ViewerServer, ServesOnlyTheDatasetsFiles) {
  ServedDataset s("serve_files");
  const fs::path outside = fs::path(s.root()).parent_path() / "outside.txt";
  std::ofstream(outside) << "secret";
  fs::create_symlink(outside, fs::path(s.root()) / "escape.txt");
  EXPECT_EQ(s.client().Get("/files/splits.json")->status, 200);
  for (const char* path : {"/files/../outside.txt", "/files/%2e%2e/outside.txt",
                           "/files/scenes/%2e%2e/%2e%2e/outside.txt", "/files/escape.txt",
                           "/files//etc/passwd", "/files/%2fetc%2fpasswd", "/files/scenes"}) {
    const auto r = s.client().Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_NE(r->status, 200) << path;
    EXPECT_EQ(r->body.find("secret"), std::string::npos) << path;
    EXPECT_EQ(r->body.find("root:"), std::string::npos) << path;
  }
}

TEST(ViewerServer, MalformedRequestsAreRefusedAndTheServerGoesOn) {
  ServedDataset s("serve_malformed");
  for (const std::string& body :
       {std::string("{not json"), std::string("[1, 2]"), std::string(R"({"view": 3})"),
        std::string(R"({"display": {"colour": "rgb"}})"), std::string(R"({"size": [1, 1]})"),
        std::string(R"({"frame": {"frame": 99}})"),
        std::string(
            R"({"view": {"width": 640, "height": 360, "eye": [0,0,0], "target": [0,0,0]}})")}) {
    const auto r = s.client().Post("/api/picture", body, "application/json");
    ASSERT_TRUE(r) << body;
    EXPECT_EQ(r->status, 400) << body << " -> " << r->body;
    EXPECT_TRUE(nlohmann::json::parse(r->body).contains("error")) << r->body;
  }
  // The unknown key is named, with the known ones.
  const auto r =
      s.client().Post("/api/picture", R"({"display": {"colour": "rgb"}})", "application/json");
  EXPECT_NE(r->body.find("colour"), std::string::npos) << r->body;
  // A body over the limit (64 KiB here) is refused before it is read.
  const auto big =
      s.client().Post("/api/picture", std::string(100 * 1024, ' '), "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);
  EXPECT_EQ(s.client().Get("/api/cloud?generation=x")->status, 400);
  EXPECT_EQ(s.client().Get("/api/field?generation=0&name=nothing")->status, 409);
  // Still serving.
  const nlohmann::json p = s.post("/api/picture", openingState());
  EXPECT_EQ(p["points"].get<std::size_t>() > 0, true);
}

TEST(ViewerServer, ThePictureIsWhatTheRendererDraws) {
  ServedDataset s("serve_picture");
  const nlohmann::json p = s.post("/api/picture", openingState());
  EXPECT_EQ(p["view"]["width"], 640);
  EXPECT_EQ(p["view"]["height"], 360);
  const nlohmann::json& style = p["point_style"];
  EXPECT_EQ(style["mode"], 0);  // RGB
  EXPECT_EQ(style["colormap"]["table"].size(), 768u);
  ASSERT_TRUE(p["grippers"].is_object());
  EXPECT_EQ(p["grippers"]["count"], 50);
  EXPECT_EQ(p["grippers"]["instances"].size(), 50u * 16u);
  EXPECT_EQ(p["grippers"]["template"].size() % 9, 0u);
  EXPECT_EQ(p["grippers"]["rows"].size(), 50u);
  EXPECT_FALSE(p["legends"].empty());  // the grasp score's colour bar
  EXPECT_EQ(p["legends"][0]["png"].get<std::string>().rfind("data:image/png;base64,", 0), 0u);
  EXPECT_TRUE(p["model"]["dataset"].get<bool>());
  EXPECT_EQ(p["model"]["frame_count"], 2);

  // The cloud: every point, quantised to 16 bits over the bounds, with its colours.
  const auto cloud = s.client().Get(
      ("/api/cloud?generation=" + std::to_string(p["generation"].get<std::uint64_t>())).c_str());
  ASSERT_TRUE(cloud);
  ASSERT_EQ(cloud->status, 200);
  const std::size_t n = p["points"];
  EXPECT_EQ(cloud->body.substr(0, 4), "GSC1");
  EXPECT_EQ(cloud->body.size(), 36 + n * 9);

  // Colour by graspness: the field comes as floats; the colormap's table with it.
  nlohmann::json state = openingState();
  state["display"] = p["display"];
  state["display"]["color"] = "graspness";
  const nlohmann::json g = s.post("/api/picture", state);
  EXPECT_EQ(g["point_style"]["mode"], 1);
  EXPECT_EQ(g["point_style"]["field"], "graspness");
  const auto field = s.client().Get(
      ("/api/field?generation=" + std::to_string(g["generation"].get<std::uint64_t>()) +
       "&name=graspness")
          .c_str());
  ASSERT_TRUE(field);
  ASSERT_EQ(field->status, 200);
  // (Ground truth replaces the cloud by the one it was computed on: a new generation.)
  EXPECT_EQ(field->body.size(), 8 + 4 * g["points"].get<std::size_t>());
  // Another tab that did not ask for graspness still gets RGB: tabs never inherit choices.
  EXPECT_EQ(s.post("/api/picture", openingState())["point_style"]["mode"], 0);
  // Another frame: a new generation; the old generation's buffers are refused (409).
  nlohmann::json next = openingState();
  next["frame"] = {{"frame", 1}, {"camera", "kinect"}};
  const nlohmann::json f1 = s.post("/api/picture", next);
  EXPECT_EQ(f1["model"]["frame"], 1);
  EXPECT_NE(f1["generation"], p["generation"]);
  EXPECT_EQ(
      s.client()
          .Get(("/api/cloud?generation=" + std::to_string(p["generation"].get<std::uint64_t>()))
                   .c_str())
          ->status,
      409);
}

TEST(ViewerServer, InspectsAPointAndAGrasp) {
  ServedDataset s("serve_inspect");
  const nlohmann::json p = s.post("/api/picture", openingState());
  nlohmann::json ask = openingState();
  ask["view"] = p["view"];
  ask["grasp"] = p["grippers"]["rows"][0];
  const nlohmann::json g = s.post("/api/inspect", ask);
  ASSERT_TRUE(g.contains("grasp")) << g.dump().substr(0, 400);
  EXPECT_EQ(g["grasp"]["row"], p["grippers"]["rows"][0]);
  EXPECT_FALSE(g["grasp"]["verdicts"].empty());
  EXPECT_EQ(g["picture"]["grippers"]["inspected"], 0);  // drawn bold, the others faded
  EXPECT_GT(g["picture"]["grippers"]["dim"].get<double>(), 0);

  // A point on an object: the grasp's centre lies on one, so take the nearest cloud point.
  nlohmann::json point = openingState();
  point["view"] = p["view"];
  point["point"] = 0;  // the first point of the frame is on the table: no label point near it?
  const nlohmann::json seed = s.post("/api/inspect", point);
  ASSERT_TRUE(seed.contains("seed"));
  EXPECT_EQ(seed["seed"]["point"], 0);
  // Its own values, every field of the cloud (the window's hover): here the label and height.
  EXPECT_TRUE(seed["seed"]["fields"].contains("label")) << seed["seed"]["fields"].dump();
  EXPECT_TRUE(seed["seed"]["fields"].contains("height")) << seed["seed"]["fields"].dump();
  EXPECT_FALSE(seed["seed"]["ground_truth_note"].get<std::string>().empty());
  point["point"] = 1u << 30;
  const auto bad = s.client().Post("/api/inspect", point.dump(), "application/json");
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(bad->body.find("there is no point"), std::string::npos) << bad->body;
}

TEST(ViewerServer, AnnotationsGoToTheSidecarAndAStaleTabGetsAConflict) {
  ServedDataset s("serve_annotate");
  const nlohmann::json p = s.post("/api/picture", openingState());
  const std::uint64_t revision = p["annotations"]["revision"];
  const std::string sidecar = p["annotations"]["sidecar"];
  ASSERT_FALSE(sidecar.empty());
  nlohmann::json a = openingState();
  a["grasp"] = p["grippers"]["rows"][3];
  a["verdict"] = "bad";
  a["reason"] = "collides_with_table";
  a["note"] = "first tab";
  a["revision"] = revision;
  a["seen"] = nullptr;  // the grasp has no annotation yet, as far as this tab knows
  const nlohmann::json done = s.post("/api/annotate", a);
  EXPECT_EQ(done["grasp"]["annotation"]["verdict"], "bad");
  const std::uint64_t after = done["picture"]["annotations"]["revision"];
  EXPECT_NE(after, revision);
  // Saved before the answer, atomically, where the window keeps it.
  std::ifstream in(sidecar);
  ASSERT_TRUE(in) << sidecar;
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_NE(doc.dump().find("first tab"), std::string::npos);
  // A second tab that looked at the grasp before the first wrote: refused, nothing lost.
  a["verdict"] = "good";
  a["note"] = "second tab";
  a["revision"] = revision;
  const nlohmann::json conflict = s.post("/api/annotate", a, 409);
  EXPECT_NE(conflict["error"].get<std::string>().find("another tab"), std::string::npos);
  EXPECT_EQ(conflict["revision"], after);
  EXPECT_EQ(conflict["annotation"]["note"], "first tab");  // what is there now
  // Another grasp of the same frame is no conflict, however stale the tab's revision.
  nlohmann::json other = a;
  other["grasp"] = p["grippers"]["rows"][4];
  other["note"] = "other grasp";
  EXPECT_EQ(s.post("/api/annotate", other)["grasp"]["annotation"]["note"], "other grasp");
  // Without "seen" the server cannot tell: refused with a message.
  nlohmann::json blind = a;
  blind.erase("seen");
  EXPECT_EQ(s.client().Post("/api/annotate", blind.dump(), "application/json")->status, 400);
  std::ifstream again(sidecar);
  const std::string text((std::istreambuf_iterator<char>(again)), {});
  EXPECT_NE(text.find("first tab"), std::string::npos);
  EXPECT_EQ(text.find("second tab"), std::string::npos);
  // Knowing what is there now, it goes through.
  a["seen"] = conflict["annotation"];
  const nlohmann::json good = s.post("/api/annotate", a);
  EXPECT_EQ(good["grasp"]["annotation"]["verdict"], "good");
  a["seen"] = good["grasp"]["annotation"];
  a["verdict"] = "maybe";
  a["revision"] = s.post("/api/picture", openingState())["annotations"]["revision"];
  EXPECT_EQ(s.client().Post("/api/annotate", a.dump(), "application/json")->status, 400);
}

TEST(ViewerServer, PaintsPointLabelsAsTheWindowsBrushAndUndoes) {
  ServedDataset s("serve_paint");
  const nlohmann::json p = s.post("/api/picture", openingState());
  const std::string sidecar = p["annotations"]["sidecar"];
  // A stroke across the middle of the picture, label 1 (graspable), radius 10 px.
  nlohmann::json a = openingState();
  a["view"] = p["view"];
  a["revision"] = p["annotations"]["revision"];
  a["paint"] = {{"label", 1}, {"radius", 10}, {"pixels", {{300, 180}, {340, 180}}}};
  const nlohmann::json painted = s.post("/api/annotate", a);
  EXPECT_NE(painted["status"].get<std::string>().find("painted"), std::string::npos)
      << painted["status"];
  std::ifstream in(sidecar);
  ASSERT_TRUE(in) << sidecar;
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\"runs\""), std::string::npos) << text.substr(0, 300);  // painted labels
  // Undo takes the stroke back in one step; a stale revision is refused.
  nlohmann::json undo = openingState();
  undo["revision"] = a["revision"];
  undo["undo"] = true;
  s.post("/api/annotate", undo, 409);
  undo["revision"] = painted["picture"]["annotations"]["revision"];
  const nlohmann::json undone = s.post("/api/annotate", undo);
  EXPECT_NE(undone["picture"]["annotations"]["revision"], undo["revision"]);
  a["revision"] = undone["picture"]["annotations"]["revision"];
  a["paint"]["label"] = 9;
  EXPECT_EQ(s.client().Post("/api/annotate", a.dump(), "application/json")->status, 400);
  a["paint"] = {{"label", 1}, {"radius", 10}, {"pixels", nlohmann::json::array()}};
  EXPECT_EQ(s.client().Post("/api/annotate", a.dump(), "application/json")->status, 400);
}

TEST(ViewerServer, TheSettingsTableIsTheOneEveryCallerUses) {
  ServedDataset s("serve_settings");
  const auto r = s.client().Get("/api/settings");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const nlohmann::json t = nlohmann::json::parse(r->body);
  EXPECT_EQ(t["settings"].size(), displaySettings().size());
  bool sawTop = false;
  for (const auto& row : t["settings"])
    if (row["key"] == "top") sawTop = row["type"] == "count" && row["section"] == "grasps";
  EXPECT_TRUE(sawTop);
  EXPECT_FALSE(t["colormaps"].empty());
  EXPECT_EQ(t["point_labels"].size(), 4u);
}

TEST(ViewerServer, SaveViewGivesTheWindowsViewJson) {
  ServedDataset s("serve_view");
  const nlohmann::json p = s.post("/api/picture", openingState());
  nlohmann::json state = openingState();
  state["view"] = p["view"];
  state["display"] = p["display"];
  const auto r = s.client().Post("/api/view", state.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const nlohmann::json v = nlohmann::json::parse(r->body);
  EXPECT_EQ(v["width"], 640);
  EXPECT_EQ(v["display"]["color"], "rgb");  // the resolved colouring, as the window saves it
  EXPECT_EQ(v["frame"]["frame"], 0);
  // render --view of it draws the same size.
  const fs::path view = fs::path(s.root()).parent_path() / "view.json";
  std::ofstream(view) << r->body;
  const fs::path png = fs::path(s.root()).parent_path() / "view.png";
  const test::CliResult out =
      test::runCli({"-q", "render", s.root(), "--view", view.string(), "-o", png.string()});
  EXPECT_EQ(out.exitCode, 0) << out.output;
}

TEST(ViewerServer, APortInUseIsRefusedNotShared) {
  ServeRequest o;
  o.input.input = "builtin:tabletop";
  o.port = 0;
  ViewerServer first(o);
  o.port = first.port();
  try {
    ViewerServer second(o);
    FAIL() << "a second server listened on port " << o.port;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen"), std::string::npos) << e.what();
  }
}

TEST(ViewerServer, RefusesBadOptionsBeforeServing) {
  ServeRequest o;
  o.input.input = "builtin:tabletop";
  o.port = 70000;
  EXPECT_THROW(ViewerServer{o}, Error);
  o.port = 0;
  o.token = "short";
  EXPECT_THROW(ViewerServer{o}, Error);
  o.token.clear();
  o.input.input = "/no/such/input.ply";
  EXPECT_THROW(ViewerServer{o}, Error);
}

}  // namespace
}  // namespace graspscope::app
