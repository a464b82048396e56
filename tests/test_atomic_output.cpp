// Tests of atomic outputs and what SIGINT/SIGTERM clean up: stale temporaries of killed runs,
// registered scratch trees and child process groups.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "temp_dir.hpp"
#include "test_support.hpp"
#include "tptdg/render/atomic_output.hpp"

using namespace tptdg::render;
namespace fs = std::filesystem;

namespace {

// A pid that belonged to a process which has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

// Runs `body` in a child process and returns its exit status (128 + signal if killed).
template <class Body>
int in_child(Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    body();
    ::_exit(0);
  }
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

bool process_gone(pid_t pid) {
  for (int k = 0; k < 200; ++k) {
    const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
    if (stat.empty() || stat.find(") Z ") != std::string::npos) return true;  // reaped, or a zombie
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST_SUITE("atomic_output") {
  TEST_CASE("AtomicOutput: removes the temporaries a killed run left for the same file, and no others") {
    TempDir dir("atomic-stale");
    const std::string dead = std::to_string(dead_pid());
    const std::string alive = std::to_string(::getppid());
    std::ofstream(dir / (".out.png.tmp-" + dead + "-0")) << "half";
    const fs::path frames = fs::path(dir / (".out.png.tmp-" + dead + "-1")) / "frames";  // a frame directory
    fs::create_directories(frames);
    std::ofstream(frames / "000001.png") << "half";
    std::ofstream(dir / (".out.png.tmp-" + alive + "-0")) << "a live run's";
    std::ofstream(dir / (".other.png.tmp-" + dead + "-0")) << "another file's";
    std::ofstream(dir / ".out.png.tmp-notapid-0") << "not ours";
    write_file_atomically(dir / "out.png", "new");
    CHECK(read_file(dir / "out.png") == "new");
    CHECK(dir.entries() == std::vector<std::string>{".other.png.tmp-" + dead + "-0", ".out.png.tmp-" + alive + "-0",
                                                    ".out.png.tmp-notapid-0", "out.png"});
  }

  TEST_CASE("remove_on_interrupt: SIGINT and SIGTERM remove a registered directory tree") {
    for (const int sig : {SIGINT, SIGTERM}) {
      CAPTURE(sig);
      TempDir dir("atomic-tree");
      const std::string tree = dir / "scratch";
      fs::create_directories(dir / "outside");
      std::ofstream(dir / "outside/file") << "stays";
      const int status = in_child([&] {
        fs::path deep = tree;
        for (int level = 0; level < 12; ++level) {  // as deep as Chromium's profile
          deep /= "level" + std::to_string(level);
          fs::create_directories(deep);
          std::ofstream(deep / "file") << level;
        }
        fs::create_directory_symlink(dir / "outside", fs::path(tree) / "link");  // removed, not followed
        remove_on_interrupt(tree);
        ::raise(sig);
        ::_exit(99);
      });
      CHECK(status == 128 + sig);
      CHECK(!fs::exists(tree));
      CHECK(read_file(dir / "outside/file") == "stays");
    }
  }

  TEST_CASE("forget_on_interrupt: a forgotten tree survives the signal") {
    TempDir dir("atomic-forget");
    const std::string tree = dir / "kept";
    const int status = in_child([&] {
      fs::create_directories(fs::path(tree) / "a");
      remove_on_interrupt(tree);
      forget_on_interrupt(tree);
      ::raise(SIGTERM);
    });
    CHECK(status == 128 + SIGTERM);
    CHECK(fs::is_directory(fs::path(tree) / "a"));
  }

  TEST_CASE("end_process_group_on_interrupt: the signal kills the whole child group before files go") {
    TempDir dir("atomic-group");
    const std::string pids = dir / "pids", marker = dir / "marker";
    const int status = in_child([&] {
      const pid_t leader = ::fork();
      if (leader == 0) {
        ::setpgid(0, 0);
        const pid_t helper = ::fork();  // a helper in the leader's group, as Chromium's renderers
        if (helper == 0) {
          ::pause();
          ::_exit(0);
        }
        std::ofstream(pids) << ::getpid() << " " << helper << "\n";
        ::pause();
        ::_exit(0);
      }
      ::setpgid(leader, leader);
      while (read_file(pids).find('\n') == std::string::npos) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      end_process_group_on_interrupt(leader);
      std::ofstream(marker) << "x";
      remove_on_interrupt(marker);
      ::raise(SIGINT);
    });
    CHECK(status == 128 + SIGINT);
    CHECK(!fs::exists(marker));
    std::istringstream in(read_file(pids));
    pid_t leader = 0, helper = 0;
    in >> leader >> helper;
    REQUIRE(leader > 0);
    REQUIRE(helper > 0);
    CHECK(process_gone(leader));
    CHECK(process_gone(helper));
    ::kill(-leader, SIGKILL);  // whatever is left if not
  }
}
