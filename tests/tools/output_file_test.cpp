// The tools' outputs (examples/common): a file replaced only by a complete new one, with its
// permissions and links kept; streams written to, never replaced; failures that leave the old
// content and no temporary file; and the exit status and error line of every failure.
#include <sys/resource.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "../tool_runner.hpp"
#include "common/output_file.hpp"
#include "common/staging_folder.hpp"
#include "common/tool_main.hpp"

namespace fs = std::filesystem;
using agrimot::test::names_in;
using agrimot::test::read_text;
using agrimot::test::ScratchDir;
using agrimot::test::write_text;
using agrimot_tools::OutputFile;
using agrimot_tools::StagingFolder;

namespace {

/// Lowers the file-size limit of this process to `bytes` while it lives (SIGXFSZ ignored, so
/// that a write beyond it fails with EFBIG as on a full disk).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lower = old_;
    lower.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &lower);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_{};
  void (*previous_handler_)(int) = nullptr;
};

}  // namespace

TEST_CASE("OutputFile replaces a file only on commit, with nothing else left in its folder") {
  ScratchDir dir("output_file");
  write_text(dir / "out.txt", "old");
  {
    OutputFile out((dir / "out.txt").string());
    out.stage("new content");
    CHECK(read_text(dir / "out.txt") == "old");
    CHECK(names_in(dir.path()).size() == 2);  // out.txt and the staged file
    out.commit();
  }
  CHECK(read_text(dir / "out.txt") == "new content");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"out.txt"});
}

TEST_CASE("OutputFile destroyed before commit leaves the old file and no temporary file") {
  ScratchDir dir("output_file");
  write_text(dir / "out.txt", "old");
  {
    OutputFile out((dir / "out.txt").string());
    out.stage("never committed");
  }
  CHECK(read_text(dir / "out.txt") == "old");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"out.txt"});
}

TEST_CASE("OutputFile gives the new file the replaced file's permissions") {
  ScratchDir dir("output_file");
  write_text(dir / "out.txt", "old");
  fs::permissions(dir / "out.txt",
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  agrimot_tools::write_output((dir / "out.txt").string(), "new");
  CHECK(fs::status(dir / "out.txt").permissions() ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
}

TEST_CASE("OutputFile writes through symbolic links and keeps them links") {
  ScratchDir dir("output_file");
  fs::create_directories(dir / "sub");
  fs::create_symlink("../target.txt", dir / "sub" / "relative");  // dangling at first
  agrimot_tools::write_output((dir / "sub" / "relative").string(), "one");
  CHECK(fs::is_symlink(fs::symlink_status(dir / "sub" / "relative")));
  CHECK(read_text(dir / "target.txt") == "one");
  fs::create_symlink(dir / "sub" / "relative", dir / "chain");  // a link to a link
  agrimot_tools::write_output((dir / "chain").string(), "two");
  CHECK(fs::is_symlink(fs::symlink_status(dir / "chain")));
  CHECK(read_text(dir / "target.txt") == "two");
}

TEST_CASE("OutputFile writes to a FIFO and leaves it a FIFO") {
  ScratchDir dir("output_file");
  const fs::path fifo = dir / "fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    std::ostringstream text;
    text << in.rdbuf();
    received = text.str();
  });
  agrimot_tools::write_output(fifo.string(), "streamed");
  reader.join();
  CHECK(received == "streamed");
  CHECK(fs::is_fifo(fs::symlink_status(fifo)));
}

TEST_CASE("OutputFile names a full device and leaves the device in place") {
  REQUIRE(fs::is_character_file("/dev/full"));
  try {
    agrimot_tools::write_output("/dev/full", "text");
    FAIL("writing /dev/full succeeded");
  } catch (const agrimot::Error& e) {
    CHECK(std::string(e.what()) == "/dev/full: cannot write: No space left on device");
  }
  CHECK(fs::is_character_file("/dev/full"));
}

TEST_CASE("OutputFile past the file-size limit throws, keeping the old file and no other") {
  ScratchDir dir("output_file");
  write_text(dir / "out.txt", "old");
  const std::string big(100000, 'x');
  {
    const FileSizeLimit limit(1000);
    OutputFile out((dir / "out.txt").string());
    CHECK_THROWS_WITH(out.stage(big), Catch::Contains((dir / "out.txt").string() +
                                                      ": cannot write: File too large"));
  }
  CHECK(read_text(dir / "out.txt") == "old");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"out.txt"});
}

TEST_CASE("OutputFile refuses a folder, an empty path and a folder that does not exist") {
  ScratchDir dir("output_file");
  CHECK_THROWS_WITH(OutputFile(dir.path().string()), Catch::Contains("is a folder"));
  CHECK_THROWS_AS(OutputFile(""), agrimot::Error);
  OutputFile nowhere((dir / "missing" / "out.txt").string());
  CHECK_THROWS_WITH(nowhere.stage("x"), Catch::Contains("cannot create a file beside it"));
  CHECK(names_in(dir.path()).empty());
}

TEST_CASE("StagingFolder exchanges an existing folder in one rename and removes the old one") {
  ScratchDir dir("staging_folder");
  fs::create_directories(dir / "out");
  write_text(dir / "out" / "old.txt", "old");
  {
    StagingFolder staging(dir / "out");
    write_text(staging.path() / "new.txt", "new");
    CHECK(read_text(dir / "out" / "old.txt") == "old");
    staging.commit(StagingFolder::Existing::replace);
  }
  CHECK(names_in(dir / "out") == std::vector<std::string>{"new.txt"});
  CHECK(names_in(dir.path()) == std::vector<std::string>{"out"});
}

TEST_CASE("StagingFolder refuses an existing output when asked to, and cleans up after itself") {
  ScratchDir dir("staging_folder");
  write_text(dir / "out", "someone's file");
  {
    StagingFolder staging(dir / "out");
    write_text(staging.path() / "new.txt", "new");
    CHECK_THROWS_AS(staging.commit(StagingFolder::Existing::refuse), agrimot::Error);
  }
  CHECK(read_text(dir / "out") == "someone's file");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"out"});
  {
    StagingFolder abandoned(dir / "other");
    write_text(abandoned.path() / "partial.txt", "partial");
  }
  CHECK(names_in(dir.path()) == std::vector<std::string>{"out"});
}

namespace {

/// tool_main's status for `body` and the command line `args`, with what it wrote to stderr.
template <class Body>
std::pair<int, std::string> run_tool_main(std::vector<std::string> args, Body body) {
  args.insert(args.begin(), "tool");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  CLI::App app{"a tool"};
  int value = 0;
  app.add_option("--value", value, "a number");
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  const int status =
      agrimot_tools::tool_main("tool", app, static_cast<int>(argv.size()), argv.data(), body);
  std::cerr.rdbuf(old);
  return {status, captured.str()};
}

}  // namespace

TEST_CASE("tool_main turns every failure into status 2 and one line") {
  using Result = std::pair<int, std::string>;
  CHECK(run_tool_main({"--value", "3"}, [] { return 0; }) == Result{0, ""});
  CHECK(run_tool_main({}, []() -> int { throw std::bad_alloc(); }) ==
        Result{2, "tool: out of memory\n"});
  CHECK(run_tool_main({}, []() -> int { throw agrimot::ParseError("f.txt", 3, "bad\nvalue"); }) ==
        Result{2, "tool: f.txt:3: bad value\n"});
  CHECK(run_tool_main({}, []() -> int { throw std::out_of_range("index"); }) ==
        Result{2, "tool: index\n"});
  const Result usage = run_tool_main({"--value", "x"}, [] { return 0; });
  CHECK(usage.first == 2);
  CHECK(usage.second.find("tool: ") == 0);
  CHECK(std::count(usage.second.begin(), usage.second.end(), '\n') == 1);
  CHECK(run_tool_main({"--unknown"}, [] { return 0; }).first == 2);
}
