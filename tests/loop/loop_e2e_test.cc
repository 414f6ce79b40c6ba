// `lintel --no-gui loop` end to end, in real time, over the pseudo-terminal devices it
// starts: what it announces against the synthetic world's ground truth, the laser's duty
// cycle, faults injected into the simulated devices, SIGTERM, and a recording replayed to
// the same decisions.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "tests/support/run_binary.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using lintel::test::ReadFile;

std::vector<json> Lines(const fs::path& p) {
  std::vector<json> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

class LoopRun : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("loop");
    dir_ = tmp_->path();
  }
  void TearDown() override { tmp_.reset(); }

  // Starts lintel --no-gui loop ARGS with stdout and stderr to files; returns its pid.
  pid_t Start(std::vector<std::string> args) {
    args.insert(args.begin(), {"--no-gui", "loop"});
    return lintel::test::StartLintel(args, dir_);
  }
  int Wait(pid_t pid) { return lintel::test::WaitExit(pid); }
  int Run(std::vector<std::string> args) { return Wait(Start(std::move(args))); }
  json Summary() { return json::parse(ReadFile(dir_ / "summary.json")); }
  std::string Out() { return ReadFile(dir_ / "stdout.txt"); }
  std::string Err() { return ReadFile(dir_ / "stderr.txt"); }
  std::string P(const char* name) { return (dir_ / name).string(); }

  std::optional<lintel::test::TempDir> tmp_;  // removed with the test
  fs::path dir_;
};

// The decisions in a log: everything but packets, timings and the summary.
std::vector<json> Decisions(const std::vector<json>& log) {
  std::vector<json> out;
  for (const json& j : log) {
    const std::string e = j["event"];
    if (e == "state" || e == "verify" || e == "announce" || e == "fault" || e == "skip" ||
        e == "aimed")
      out.push_back(j);
  }
  return out;
}

TEST_F(LoopRun, TheCorridorsDoorwaysAreAnnouncedOnceAndNothingElseAndTheReplayAgrees) {
  ASSERT_EQ(Run({"--source", "sim:corridor", "--log", P("live.jsonl"), "--summary",
                 P("summary.json"), "--record", P("session.rec")}),
            0)
      << Err();
  const json s = Summary();
  const json& score = s["score"];
  std::cout << Out();
  // The goal is 95%; the real-time run announces all 7 of the corridor's doorways on
  // this 2-core machine (README), one may be lost on a loaded one. What must never happen is
  // asserted exactly below.
  EXPECT_GE(score["doors_announced"].get<int>(), score["doors_passed"].get<int>() - 1)
      << score.dump();
  EXPECT_EQ(score["trap_announcements"], 0);
  EXPECT_EQ(score["false_announcements"], 0);
  EXPECT_EQ(score["duplicate_announcements"], 0);
  EXPECT_EQ(score["wrong_side"], 0);
  EXPECT_LE(s["laser"]["duty_max"].get<double>(), s["laser"]["duty_limit"].get<double>());
  EXPECT_TRUE(s["laser"]["off_at_end"].get<bool>());
  EXPECT_LT(s["laser"]["longest_on_s"].get<double>(), 1.0);
  // Every announcement is of a doorway a verification said yes to, and whose latest
  // verification did not say no.
  const auto live = Lines(dir_ / "live.jsonl");
  std::map<int, bool> doorway_ok;  // doorway -> its latest verification's verdict
  std::map<int, int> track_doorway;
  int announced = 0;
  for (const json& j : live) {
    if (j["event"] == "verify" && j.contains("doorway"))
      track_doorway[j["track"].get<int>()] = j["doorway"].get<int>();
    const bool device_gave_up = j.value("reason", "").rfind("timed out", 0) == 0 ||
                                j.value("reason", "").rfind("abandoned", 0) == 0;
    if (j["event"] == "verify" && !device_gave_up && track_doorway.count(j["track"].get<int>()))
      doorway_ok[track_doorway[j["track"].get<int>()]] = j["verified"].get<bool>();
    if (j["event"] == "announce") {
      const int d = j["doorway"].get<int>();
      EXPECT_TRUE(doorway_ok.count(d) && doorway_ok[d]) << j.dump();
      ++announced;
    }
  }
  EXPECT_EQ(announced, s["announcements"].get<int>());
  // The recording replays to exactly the same decisions.
  const pid_t replay = Start({"--replay", P("session.rec"), "--log", P("replay.jsonl")});
  ASSERT_EQ(Wait(replay), 0) << Err();
  const auto a = Decisions(live), b = Decisions(Lines(dir_ / "replay.jsonl"));
  ASSERT_GT(a.size(), 10u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "decision " << i;
}

TEST_F(LoopRun, ATrapSceneAnnouncesOnlyItsRealDoorway) {
  ASSERT_EQ(Run({"--source", "sim:cabinet", "--summary", P("summary.json")}), 0) << Err();
  const json score = Summary()["score"];
  std::cout << Out();
  EXPECT_EQ(score["doors_passed"], 1) << score.dump();
  EXPECT_EQ(score["trap_announcements"], 0) << score.dump();
  EXPECT_EQ(score["false_announcements"], 0);
  EXPECT_GE(score["recall"].get<double>(), 0.95) << score.dump();
}

TEST_F(LoopRun, FaultsEndWithTheLaserOffAReasonAndTheLoopResuming) {
  // Line noise at 2 s, the controller unplugged at 4 s for 1.5 s, the camera stalled at 8 s
  // for 2 s, the laser driver dead from 12 s for 5 s (verifications time out).
  ASSERT_EQ(Run({"--source", "sim:corridor", "--duration", "27", "--log", P("log.jsonl"),
                 "--summary", P("summary.json"), "--sim-fault", "noise@2", "--sim-fault",
                 "unplug@4+1.5", "--sim-fault", "stall@8+2", "--sim-fault", "laser-dead@12+5"}),
            0)
      << Err();
  const auto log = Lines(dir_ / "log.jsonl");
  auto first = [&](const std::string& event, const std::string& text, double after) -> double {
    for (const json& j : log)
      if (j["event"] == event && j["t"].get<double>() >= after &&
          j.dump().find(text) != std::string::npos)
        return j["t"].get<double>();
    return -1;
  };
  const double lost = first("fault", "controller link lost", 4);
  ASSERT_GT(lost, 0) << Err();
  EXPECT_LT(lost, 4 + 2.0)
      << "the link's loss is noticed (generous: the bound is the test's, not the loop's)";
  EXPECT_GT(first("reconnected", "controller", lost), 0);
  EXPECT_GT(first("state", "devices back", lost), 0);
  const double stalled = first("fault", "camera stalled", 8);
  ASSERT_GT(stalled, 0);
  EXPECT_GT(first("state", "devices back", stalled), stalled);
  EXPECT_GT(first("verify", "timed out: the controller did not report the laser on", 12), 0);
  EXPECT_GT(first("verify", "", 17.0), 0)
      << "the loop verifies again after the faults (10 s left for it)";
  const json s = Summary();
  EXPECT_GE(s["garbage_bytes"].get<int>(), 3);
  EXPECT_TRUE(s["laser"]["off_at_end"].get<bool>());
  EXPECT_LE(s["laser"]["duty_max"].get<double>(), s["laser"]["duty_limit"].get<double>());
  EXPECT_EQ(s["score"]["trap_announcements"], 0);
  EXPECT_EQ(s["score"]["false_announcements"], 0);
  // While a fault lasted, nothing was announced.
  for (const json& j : log)
    if (j["event"] == "announce") {
      const double t = j["t"];
      EXPECT_FALSE(t > lost && t < 5.5) << j.dump();
      EXPECT_FALSE(t > stalled && t < 10) << j.dump();
    }
}

// SIGTERM, and SIGHUP (an ssh session to the chair dropped): the same clean stop.
TEST_F(LoopRun, SigtermAndSighupStopItWithTheLaserOff) {
  for (const int sig : {SIGTERM, SIGHUP}) {
    fs::remove(dir_ / "summary.json");
    const pid_t pid = Start(
        {"--source", "sim:corridor", "--summary", P("summary.json"), "--log", P("log.jsonl")});
    // Wait for the loop to be verifying (the log names a verification), then stop it.
    for (int i = 0; i < 3000; ++i) {
      if (ReadFile(lintel::test::PartialOf(dir_ / "log.jsonl")).find("\"event\":\"verify\"") !=
          std::string::npos)
        break;
      ::usleep(10000);  // polling a file another process writes; not a race on the outcome
    }
    ::kill(pid, sig);
    EXPECT_EQ(Wait(pid), 130) << Err();
    const json s = Summary();
    EXPECT_TRUE(s["interrupted"].get<bool>());
    EXPECT_TRUE(s["laser"]["off_at_end"].get<bool>());
    // The last laser command in the log is "off".
    std::string last;
    for (const json& j : Lines(dir_ / "log.jsonl"))
      if (j["event"] == "packet" && j["dir"] == "sent" &&
          j.value("text", "").rfind("Laser", 0) == 0)
        last = j["text"];
    EXPECT_EQ(last, "Laser off") << sig;
  }
}

// `lintel --no-gui loop | head -2`: the reader goes away; SIGPIPE stops the loop like SIGTERM.
TEST_F(LoopRun, ABrokenPipeStopsItWithTheLaserOffAndASummary) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    ::close(fds[1]);
    const int e = ::open((dir_ / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(e, 2);
    ::execl(LINTEL_BINARY_PATH, LINTEL_BINARY_PATH, "--no-gui", "loop", "--summary",
            P("summary.json").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  FILE* in = ::fdopen(fds[0], "r");
  char* line = nullptr;
  size_t cap = 0;
  ASSERT_GT(::getline(&line, &cap, in), 0);  // the header line
  ASSERT_GT(::getline(&line, &cap, in), 0);  // the first announcement
  ::free(line);
  ::fclose(in);  // as `head -2` exits
  EXPECT_EQ(Wait(pid), 130) << Err();
  const json s = Summary();
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_TRUE(s["laser"]["off_at_end"].get<bool>());
}

// A forged "laser on" (81 05 00 01) arriving at the controller: the host sees a laser it did
// not command, switches it off, logs a fault and counts the light in the duty cycle.
TEST_F(LoopRun, AForgedLaserOnIsSwitchedOffLoggedAndCounted) {
  // A candidate must persist 30 frames (2 s at 15 fps) before the loop verifies it, so in this
  // 1.8 s run the loop never commands the laser: whatever light there is, is the forger's.
  ASSERT_EQ(Run({"--source", "sim:corridor", "--duration", "1.8", "--set", "loop.persist_frames=30",
                 "--log", P("log.jsonl"), "--summary", P("summary.json"), "--sim-fault",
                 "laser-forge@0.5"}),
            0)
      << Err();
  const json s = Summary();
  EXPECT_EQ(s["verifications"], 0) << s.dump();
  EXPECT_EQ(s["laser"]["uncommanded_on"], 1) << s.dump();
  EXPECT_EQ(s.value("fault_kinds", json::object()).value("laser on without a command", 0), 1)
      << s.dump();
  EXPECT_GT(s["laser"]["on_share"].get<double>(), 0.0);
  // The lease (250 ms) + 100 ms bounds it even if the host had not looked.
  EXPECT_LT(s["laser"]["longest_on_s"].get<double>(), 0.35);
  EXPECT_TRUE(s["laser"]["off_at_end"].get<bool>());
  EXPECT_NE(Err().find("laser reported on without a command"), std::string::npos) << Err();
}

// The controller is gone at the end: nobody can confirm the laser is off, so the run says so
// and fails, instead of claiming `off_at_end`.
TEST_F(LoopRun, AControllerLostAtTheEndIsNotReportedAsLaserOff) {
  EXPECT_EQ(Run({"--source", "sim:corridor", "--duration", "3", "--summary", P("summary.json"),
                 "--sim-fault", "unplug@1+100"}),
            4)
      << Err();
  const json s = Summary();
  EXPECT_FALSE(s["laser"]["off_at_end"].get<bool>());
  EXPECT_NE(Err().find("did not confirm the laser off at the end (link down)"), std::string::npos)
      << Err();
}

TEST_F(LoopRun, ADamagedRecordingReplaysUpToTheDamageAndSaysWhere) {
  ASSERT_EQ(Run({"--source", "sim:corridor", "--duration", "3", "--record", P("s.rec")}), 0)
      << Err();
  const auto size = fs::file_size(dir_ / "s.rec");
  fs::resize_file(dir_ / "s.rec", size * 2 / 3);
  EXPECT_EQ(Run({"--replay", P("s.rec")}), 3);
  EXPECT_NE(Err().find("s.rec: "), std::string::npos) << Err();
  EXPECT_NE(Err().find("truncated"), std::string::npos) << Err();
  EXPECT_NE(Out().find("steps"), std::string::npos);
  std::ofstream(dir_ / "junk.rec") << "not a recording";
  EXPECT_EQ(Run({"--replay", P("junk.rec")}), 2);
  EXPECT_NE(Err().find("not a lintel recording"), std::string::npos) << Err();
}

}  // namespace
