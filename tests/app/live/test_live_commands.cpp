// The live camera on the command line: `activemap devices`, and track / map --live without
// a device (exit 2 with the message), with options that cannot work (exit 2), and on
// OpenNI2's test device "Dummy" (a whole run to --max-frames; Ctrl-C during a run still
// writes its outputs).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "activemap/hw/live/openni2_frame_source.hpp"
#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace {
using activemap::testing::run_activemap;
using activemap::testing::TempDir;

bool device_attached() { return !activemap::hw::live::list_devices().devices.empty(); }
bool dummy_driver_installed() { return std::filesystem::exists(OPENNI2_DUMMY_DRIVER); }
const char* kDummy = "--live Dummy --intrinsics 290,290,159.5,119.5";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
int lines(const std::string& text, const std::string& prefix_not) {
  std::istringstream is(text);
  int n = 0;
  for (std::string l; std::getline(is, l);) n += !l.empty() && l.rfind(prefix_not, 0) != 0;
  return n;
}

TEST(DevicesCommand, SaysNoDeviceWhenNoneIsAttached) {
  const auto r = run_activemap("devices");
  EXPECT_EQ(r.status, 0) << r.output;
  if (device_attached()) {
    EXPECT_NE(r.output.find("uri "), std::string::npos) << r.output;
  } else {
    EXPECT_NE(r.output.find("no device"), std::string::npos) << r.output;
  }
}

TEST(LiveCommands, WithoutADeviceTrackMapAndArSaySoAndExit2) {
  if (device_attached()) GTEST_SKIP() << "an OpenNI2 device is attached";
  const TempDir tmp;
  const auto track = run_activemap("track --live --out " + (tmp.path() / "t").string());
  EXPECT_EQ(track.status, 2) << track.output;
  EXPECT_NE(
      track.output.find(
          "activemap track: --live: no OpenNI2 device connected (activemap devices lists them)"),
      std::string::npos)
      << track.output;
  const auto map = run_activemap("map --live --detector onnx --out " + (tmp.path() / "m").string());
  EXPECT_EQ(map.status, 2) << map.output;
  EXPECT_NE(
      map.output.find(
          "activemap map: --live: no OpenNI2 device connected (activemap devices lists them)"),
      std::string::npos)
      << map.output;
  const auto ar = run_activemap("ar --live --model assets/models/glb/tank/warfare_tank.glb --out " +
                                (tmp.path() / "a.mp4").string());
  EXPECT_EQ(ar.status, 2) << ar.output;
  EXPECT_NE(ar.output.find("activemap ar: --live: no OpenNI2 device connected"), std::string::npos) << ar.output;
  const auto second = run_activemap("track --live 1 --out " + (tmp.path() / "t1").string());
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("activemap track: --live 1: no OpenNI2 device connected"),
            std::string::npos)
      << second.output;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "t"));
}

TEST(LiveCommands, OptionsALiveCameraCannotServeAreBadInput) {
  const TempDir tmp;
  const std::string out = " --out " + (tmp.path() / "x").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {
           Case{"track --live --poses groundtruth" + out,
                "a live camera has no arm and no ground truth"},
           Case{"track --live --poses arm" + out, "a live camera has no arm and no ground truth"},
           Case{"map --live" + out, "with --live give --detector"},
           Case{"track --live --tum ../shared/data/rgbd/tum_fr1_xyz_37f" + out, "excludes"},
           Case{"track --live --intrinsics 1,2" + out, "--intrinsics"},
           Case{"map --scene assets/scenes/default.yaml --detector onnx" + out, "excludes"},
       }) {
    const auto r = run_activemap(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST(LiveCommands, TrackOnTheDummyDeviceRunsToMaxFramesAndWritesItsOutputs) {
  if (!dummy_driver_installed()) GTEST_SKIP() << "no " << OPENNI2_DUMMY_DRIVER;
  const TempDir tmp;
  const auto out = tmp.path() / "track";
  const auto r =
      run_activemap(std::string("track ") + kDummy + " --max-frames 12 --out " + out.string());
  // The dummy shows a small disc on black: nothing to track, so exit 1 (no frame with a
  // pose), but every frame was read and the outputs are written.
  EXPECT_TRUE(r.status == 0 || r.status == 1) << r.output;
  EXPECT_NE(r.output.find("live camera stopped after 12 frames: 12 frames (max_frames)"),
            std::string::npos)
      << r.output;
  ASSERT_TRUE(std::filesystem::exists(out / "tracking.txt")) << r.output;
  EXPECT_EQ(lines(read_text(out / "tracking.txt"), "#"), 12);
  EXPECT_TRUE(std::filesystem::exists(out / "trajectory.tum"));
  const auto run = nlohmann::json::parse(read_text(out / "run.json"));
  EXPECT_NE(run["config"]["source"].get<std::string>().find("openni2:Dummy"), std::string::npos)
      << run.dump();
}

TEST(LiveCommands, MapOnTheDummyDeviceReadsItsFramesWithTheDetector) {
  if (!dummy_driver_installed()) GTEST_SKIP() << "no " << OPENNI2_DUMMY_DRIVER;
  const TempDir tmp;
  const auto r =
      run_activemap(std::string("map ") + kDummy + " --detector onnx --max-frames 5 --out " +
                    (tmp.path() / "map").string());
  // No desk in the dummy's images: no table plane, nothing mapped (exit 1, said so).
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("detections from FastestDet"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("live camera stopped after 5 frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("activemap map: no frame could be mapped"), std::string::npos)
      << r.output;
}

TEST(LiveCommands, CtrlCStopsALiveTrackRunWhichStillWritesItsOutputs) {
  if (!dummy_driver_installed()) GTEST_SKIP() << "no " << OPENNI2_DUMMY_DRIVER;
  const TempDir tmp;
  const auto out = tmp.path() / "track";
  const auto log = tmp.path() / "log.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execl(ACTIVEMAP_BINARY, ACTIVEMAP_BINARY, "track", "--live", "Dummy", "--intrinsics",
          "290,290,159.5,119.5", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the camera runs (its first frames tracked), then Ctrl-C.
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  while (read_text(log).find("Ctrl-C ends the run") == std::string::npos && elapsed_s() < 60)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  pid_t done = 0;
  while ((done = waitpid(pid, &status, WNOHANG)) == 0 && elapsed_s() < 120)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "still running 120 s after Ctrl-C:\n" << read_text(log);
  }
  const std::string text = read_text(log);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "\n"
                                 << text;
  EXPECT_TRUE(WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 1) << text;
  EXPECT_NE(text.find("frames: interrupted"), std::string::npos) << text;
  ASSERT_TRUE(std::filesystem::exists(out / "tracking.txt")) << text;
  EXPECT_GT(lines(read_text(out / "tracking.txt"), "#"), 3)
      << text;  // about 30 frames a second for 1 s
  EXPECT_TRUE(std::filesystem::exists(out / "run.json")) << text;
}

}  // namespace
