// graspscope: tests/io/annotation/annotation_durability_test.cpp — a writer killed at random
// moments (SIGKILL, 100 times) never loses a completed save nor leaves an unreadable sidecar.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <iostream>
#include <thread>

#include "io/annotation/annotation_sidecar.h"
#include "tests/io/annotation/annotation_fixtures.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kPoints = 5000;

AnnotationDocument initialDocument() {
  AnnotationDocument d;
  d.input = "durability.ply";
  d.graspsFile = "durability_grasps.npy";
  d.pointCount = kPoints;
  return d;
}

// Annotation number k is a function of k alone, so every process (the killed writers and the
// checking parent) agrees on what the first m annotations are.
void applyAnnotation(AnnotationSession& s, std::size_t k) {
  SplitMix64 rng(0xA11CE000u + k);
  const auto verdict = static_cast<GraspVerdict>(rng.below(3));
  const auto& reasons = allBadReasons();
  const BadReason reason =
      verdict == GraspVerdict::Bad ? reasons[rng.below(reasons.size())] : BadReason::None;
  const auto& notes = test::awkwardNotes();
  std::string note = notes[rng.below(notes.size())] + " #" + std::to_string(k);
  s.setGraspVerdict(k, test::randomGrasp(rng), verdict, reason, std::move(note));
  std::vector<std::size_t> stroke;
  const std::size_t start = rng.below(kPoints - 40);
  for (std::size_t i = start; i < start + 40; ++i)
    if (rng.below(3) != 0) stroke.push_back(i);
  s.paintPoints(stroke, static_cast<PointLabel>(1 + rng.below(3)));
}

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The writer: continues the sidecar where the last saved document left off and reports each
// completed save. Runs until killed (bounded in case the parent dies first).
[[noreturn]] void writerProcess(const std::string& path, int reportFd) {
  int code = 0;
  try {
    AnnotationSession s(fs::exists(path) ? io::loadAnnotations(path) : initialDocument());
    io::Autosaver saver(path);
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    while (Clock::now() < deadline) {
      applyAnnotation(s, s.document().grasps.size());
      if (saver.saveIfChanged(s))
        writeAll(reportFd, std::to_string(s.document().grasps.size()) + "\n");
    }
  } catch (const std::exception& e) {
    writeAll(reportFd, std::string("error ") + e.what() + "\n");
    code = 3;
  }
  ::_exit(code);
}

std::string readAll(int fd) {
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

std::size_t strayTemporaries(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().filename().string().find(".tmp.") != std::string::npos;
  return n;
}

TEST(AnnotationDurability, KilledWritersNeverLoseACompletedSave) {
  const fs::path dir = test::freshOutputDir("annotation_durability");
  const std::string path = (dir / "graspscope_annotations.json").string();
  const auto started = Clock::now();
  SplitMix64 rng(2024);
  AnnotationSession expected(initialDocument());  // annotations 0..m-1, extended as m grows
  std::size_t saved = 0;                          // annotations in the sidecar on disk
  std::size_t reportedSaves = 0, unreportedSaves = 0, loadsWithStrays = 0;

  for (int run = 0; run < 100; ++run) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(fds[0]);
      writerProcess(path, fds[1]);
    }
    ::close(fds[1]);
    std::this_thread::sleep_for(std::chrono::microseconds(rng.below(30001)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const std::string reports = readAll(fds[0]);
    ::close(fds[0]);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "run " << run << ": the writer ended by itself: " << reports;

    // Each line is one save the writer saw complete (pipe writes this small are atomic).
    std::size_t reported = saved;
    for (std::size_t pos = 0; pos < reports.size();) {
      const std::size_t end = reports.find('\n', pos);
      ASSERT_NE(end, std::string::npos) << "partial report line";
      reported = std::stoul(reports.substr(pos, end - pos));
      ++reportedSaves;
      pos = end + 1;
    }

    if (!fs::exists(path)) {
      ASSERT_EQ(reported, 0u) << "run " << run << ": a reported save vanished";
      continue;
    }
    loadsWithStrays += strayTemporaries(dir) > 0;
    AnnotationDocument loaded;
    ASSERT_NO_THROW(loaded = io::loadAnnotations(path)) << "run " << run;
    const std::size_t m = loaded.grasps.size();
    // At least the last reported save; at most one more (saved, killed before reporting).
    ASSERT_GE(m, reported) << "run " << run << ": lost a completed save";
    ASSERT_LE(m, reported + 1) << "run " << run;
    unreportedSaves += m - reported;
    while (expected.document().grasps.size() < m)
      applyAnnotation(expected, expected.document().grasps.size());
    ASSERT_TRUE(loaded == expected.document()) << "run " << run << ": annotations differ";
    saved = m;
  }

  // With every writer dead, the next save clears what the killed ones left behind.
  io::saveAnnotations(path, io::loadAnnotations(path));
  EXPECT_EQ(strayTemporaries(dir), 0u);
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  EXPECT_GT(saved, 0u) << "no writer ever completed a save";
  std::cout << "[durability] 100 kills in " << seconds << " s: " << saved << " annotations kept, "
            << reportedSaves << " reported saves, " << unreportedSaves
            << " saves completed but unreported at the kill, " << loadsWithStrays
            << " loads beside stray temporaries\n";
  EXPECT_LT(seconds, 20.0);
}

}  // namespace
}  // namespace graspscope
