// The reliability of the granrad program (docs/reliability.md), run against the built binary
// (GRANRAD_EXE) in a fresh directory per case:
//  - the corpus of malformed inputs (reliability_corpus.cpp): the exit status, one line on
//    stderr naming the file and the key or row, nothing on stdout, and the directory exactly as
//    it was (no output, no staging directory, old files unchanged);
//  - the valid edge cases: status 0 and their outputs;
//  - all or nothing under signals (SIGTERM, SIGINT), a directory put in an output's place while
//    a run is under way, and a writable --out inside a read-only parent.
#include <fcntl.h>
#include <grp.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "verification/cli/reliability_corpus.hpp"
#include "verification/support/files.hpp"

namespace fs = std::filesystem;
using namespace granrad::testing;
using namespace granrad::testing::corpus;

namespace {

struct Outcome {
  int status = -1;  // the exit status, or 128 + the signal that ended it
  std::string out, err;
  double seconds = 0;
};

// Runs GRANRAD_EXE (or the program the environment variable GRANRAD_EXE names: the corpus run
// against another build) with `args` in `cwd`, stdout and stderr to files in `io`. `watch` is called
// every 5 ms while the program runs, with its pid (to signal it or change its directory).
// `nobody`: when this test runs as root, the program runs as user and group 65534, so that
// permissions apply. A program still running after `timeout` s is killed (status -1).
Outcome exec_granrad(const fs::path& cwd, const fs::path& io, const std::vector<std::string>& args,
                     const std::function<void(pid_t)>& watch = {}, bool nobody = false, double timeout = 50,
                     const fs::path& exe_path = {}) {
  const fs::path out = io / "stdout", err = io / "stderr";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(120);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
              e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) ::_exit(121);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (nobody && ::geteuid() == 0) {
      if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(122);
    }
    const char* exe = !exe_path.empty()          ? exe_path.c_str()
                      : std::getenv("GRANRAD_EXE") ? std::getenv("GRANRAD_EXE")
                                                   : GRANRAD_EXE;
    std::vector<std::string> a{exe};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::execv(exe, argv.data());
    ::dprintf(2, "exec of %s failed: %s\n", exe, std::strerror(errno));
    ::_exit(123);
  }
  Outcome r;
  int st = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &st, WNOHANG);
    if (w == pid) break;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > timeout) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      r.status = -1;
      r.err = "killed after " + std::to_string(timeout) + " s";
      return r;
    }
    if (watch) watch(pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// Every entry under `dir` (relative path -> file content, or "<dir>" for a directory).
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    t[rel] = e.is_directory() ? "<dir>" : read_file(e.path());
  }
  return t;
}

// A case's working directory and, beside it, the captured output streams.
struct CaseDir {
  TempDir root{"granrad_reliability"};
  fs::path cwd = root / "case", io = root / "io";
  explicit CaseDir(const Files& files) {
    fs::create_directories(cwd);
    fs::create_directories(io);
    for (const auto& [name, text] : files) {
      if (name.size() > 1 && name.back() == '/')
        fs::create_directories(cwd / name);
      else
        write_file(cwd / name, text);
    }
  }
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// A scene whose time loop takes a minute: 1000 cells, 48 directions, 10^5 steps.
std::string long_transient(double end = 1000) {
  SceneText t = particles();
  t.set("mesh", "cells", "[20, 10, 5]");
  t.set("radiation", "n_theta", "4");
  t.set("radiation", "n_phi", "3");
  t.set("time", "dt", "0.01");
  t.set("time", "end", std::to_string(end));
  return t.str();
}

// The staging directory of a run whose --out is `out` in `cwd` (beside it, or inside it).
bool staging_exists(const fs::path& cwd, const std::string& out) {
  std::error_code ec;
  for (const fs::path& d : {cwd, cwd / out}) {
    if (!fs::is_directory(d, ec)) continue;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (contains(e.path().filename().string(), ".granrad-staging-")) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("reliability: every malformed input of the corpus fails cleanly and writes nothing", "[cli][reliability]") {
  const std::vector<Case> cases = bad_cases();
  // The corpus covers every key family of docs/scenes.md, the packing CSV, the PACK file and the
  // command line; 150 is the floor docs/reliability.md promises.
  REQUIRE(cases.size() >= 150);
  std::set<std::string> names;
  double total = 0, slowest = 0;
  std::string slowest_name;
  for (const auto& c : cases) {
    INFO("case: " << c.name);
    CHECK(names.insert(c.name).second);  // names are unique, so that a failure names its row
    CaseDir d(c.files);
    const auto before = tree(d.cwd);
    const Outcome r = exec_granrad(d.cwd, d.io, c.args);
    total += r.seconds;
    if (r.seconds > slowest) slowest = r.seconds, slowest_name = c.name;
    INFO("stderr: " << r.err);
    CHECK(r.status == c.status);
    CHECK(r.out.empty());
    // One message: a single line starting with the program's name.
    CHECK(lines(r.err) == 1);
    CHECK(r.err.rfind("granrad: ", 0) == 0);
    for (const auto& part : c.says) CHECK(contains(r.err, part));
    CHECK(tree(d.cwd) == before);  // no output, no staging directory, old files unchanged
  }
  std::printf("reliability corpus: %zu malformed inputs, %.2f s in the program (slowest %.2f s: %s)\n", cases.size(),
              total, slowest, slowest_name.c_str());
}

TEST_CASE("reliability: the valid edge cases pass", "[cli][reliability]") {
  for (const auto& c : valid_cases()) {
    INFO("case: " << c.name);
    CaseDir d(c.files);
    const auto before = tree(d.cwd);
    const Outcome r = exec_granrad(d.cwd, d.io, c.args);
    INFO("stdout: " << r.out << "\nstderr: " << r.err);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    for (const auto& part : c.says) CHECK(contains(r.out, part));
    auto after = tree(d.cwd);
    for (const auto& f : c.makes) {
      INFO("output: " << f);
      CHECK(after.count(f) == 1);
      if (after.count(f)) CHECK(after[f] != "old");  // an old file of that name was replaced
    }
    // Nothing else: every entry after is an input, an output or a directory on an output's path.
    for (const auto& [name, text] : after) {
      INFO("entry: " << name);
      bool expected = before.count(name) > 0;
      for (const auto& f : c.makes) expected = expected || f == name || f.rfind(name + "/", 0) == 0;
      CHECK(expected);
    }
  }
}

TEST_CASE("reliability: SIGTERM and SIGINT during a run leave no partial output", "[cli][reliability]") {
  for (int sig : {SIGTERM, SIGINT}) {
    for (bool existing : {false, true}) {
      INFO("signal " << sig << (existing ? ", into an existing --out" : ", --out new"));
      Files files{{"s.toml", long_transient()}};
      if (existing) files.push_back({"out/summary.json", "old"});
      CaseDir d(files);
      const auto before = tree(d.cwd);
      bool sent = false;
      int seen = 0;
      const Outcome r = exec_granrad(d.cwd, d.io, {"run", "s.toml", "--out", "out", "-q"}, [&](pid_t pid) {
        // Once outputs are staged (the time loop runs), the signal must remove them. Seen in
        // three polls in a row (15 ms): the probe of the output location before computing lives
        // for microseconds only.
        seen = staging_exists(d.cwd, "out") ? seen + 1 : 0;
        if (!sent && seen >= 3) {
          ::kill(pid, sig);
          sent = true;
        }
      });
      INFO("stderr: " << r.err);
      REQUIRE(sent);
      CHECK(r.status == 128 + sig);
      CHECK(contains(r.err, sig == SIGTERM ? "interrupted by SIGTERM" : "interrupted by SIGINT"));
      CHECK(lines(r.err) == 1);
      CHECK(tree(d.cwd) == before);
    }
  }
  // Before anything is staged (a steady solve of 5e5 cells x 48 directions, several seconds):
  // the program ends at once, having written nothing.
  SceneText big = steady();
  big.set("mesh", "cells", "[100, 100, 50]").set("radiation", "n_theta", "4").set("radiation", "n_phi", "3");
  big.set("boundaries.xmin", "emissivity", "0.5");
  CaseDir d({{"s.toml", big.str()}});
  const auto t0 = std::chrono::steady_clock::now();
  bool sent = false;
  const Outcome r = exec_granrad(d.cwd, d.io, {"run", "s.toml", "--out", "out", "-q"}, [&](pid_t pid) {
    if (!sent && std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(300)) {
      ::kill(pid, SIGINT);
      sent = true;
    }
  });
  INFO("stderr: " << r.err);
  CHECK(sent);
  CHECK(r.status == 128 + SIGINT);
  CHECK(contains(r.err, "interrupted; nothing was written"));
  CHECK(tree(d.cwd) == std::map<std::string, std::string>{{"s.toml", big.str()}});
}

TEST_CASE("reliability: a directory put in an output's place during a run: the old outputs stay",
          "[cli][reliability]") {
  // A run of about a second (100 steps of the long scene); while it runs, particles.vtk
  // becomes a directory in the existing --out. The commit must refuse before moving anything.
  CaseDir d({{"s.toml", long_transient(1.0)}, {"out/summary.json", "old"}, {"out/cells.csv", "old"}});
  bool made = false;
  int seen = 0;
  const Outcome r = exec_granrad(d.cwd, d.io, {"run", "s.toml", "--out", "out", "-q"}, [&](pid_t) {
    seen = staging_exists(d.cwd, "out") ? seen + 1 : 0;  // the time loop runs (see above)
    if (!made && seen >= 3) made = fs::create_directory(d.cwd / "out" / "particles.vtk");
  });
  INFO("stderr: " << r.err);
  REQUIRE(made);
  CHECK(r.status == 1);
  CHECK(contains(r.err, "out: key '--out': holds a directory named 'particles.vtk'"));
  const auto after = tree(d.cwd);
  CHECK(after == std::map<std::string, std::string>{{"s.toml", long_transient(1.0)},
                                                    {"out", "<dir>"},
                                                    {"out/summary.json", "old"},
                                                    {"out/cells.csv", "old"},
                                                    {"out/particles.vtk", "<dir>"}});
}

TEST_CASE("reliability: a writable --out inside a read-only parent", "[cli][reliability]") {
  // The parent is read-only for the program (run as user 65534 when the test runs as root, whom
  // permissions do not stop); the output directory itself is writable.
  CaseDir d({{"s.toml", steady().str()}, {"ro/out/", ""}});
  fs::permissions(d.root.path, fs::perms::all);  // the unprivileged program must reach the case
  fs::permissions(d.cwd, fs::perms::all);
  fs::permissions(d.io, fs::perms::all);
  fs::permissions(d.cwd / "s.toml", fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(d.cwd / "ro" / "out", fs::perms::all);
  fs::permissions(d.cwd / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                    fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  // The program itself is copied into the (world-readable) case directory: the build tree may lie
  // under a directory user 65534 cannot enter (a checkout in /root).
  const char* built = std::getenv("GRANRAD_EXE") ? std::getenv("GRANRAD_EXE") : GRANRAD_EXE;
  const fs::path exe = d.root.path / "granrad";
  fs::copy_file(built, exe, fs::copy_options::overwrite_existing);
  fs::permissions(exe, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                           fs::perms::others_exec);
  const Outcome ok = exec_granrad(d.cwd, d.io, {"run", "s.toml", "--out", "ro/out", "-q"}, {}, true, 50, exe);
  INFO("stderr: " << ok.err);
  CHECK(ok.status == 0);
  CHECK(fs::exists(d.cwd / "ro" / "out" / "summary.json"));
  CHECK(fs::exists(d.cwd / "ro" / "out" / "cells.vtk"));
  // A new directory in the read-only parent cannot be made: refused before computing.
  const Outcome no = exec_granrad(d.cwd, d.io, {"run", "s.toml", "--out", "ro/new", "-q"}, {}, true, 50, exe);
  INFO("stderr: " << no.err);
  CHECK(no.status == 1);
  CHECK(contains(no.err, "ro/new: key '--out': cannot write there"));
  CHECK(!fs::exists(d.cwd / "ro" / "new"));
  fs::permissions(d.cwd / "ro", fs::perms::owner_all);  // so that TempDir can remove it
}
