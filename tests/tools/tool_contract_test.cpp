// The contract every tool keeps (docs/robustness.md), each case named after the defect it guards
// against: exit status 2 and one line for a bad command line, an unwritable output, a full disk
// and an interruption; no partial output; nothing written outside the output folder; no command
// built from user text; no memory that grows with a number in a file.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "../tool_runner.hpp"

extern char** environ;  // NOLINT: POSIX declares it in no header

namespace fs = std::filesystem;
using agrimot::test::names_in;
using agrimot::test::read_text;
using agrimot::test::run_command;
using agrimot::test::ScratchDir;
using agrimot::test::write_text;

namespace {

/// `s` as one word of a POSIX shell command.
std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// `count` fruit far apart on one frame: a world model of about 400 bytes per fruit.
std::string frame_of(int count) {
  std::string line = R"({"frame": 1, "stamp": 0.0, "detections": [)";
  for (int i = 0; i < count; ++i) {
    if (i > 0) line += ", ";
    line += R"({"mean": [)" + std::to_string(i) +
            R"(, 0.5, 1.0], "cov": [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]})";
  }
  return line + "]}\n";
}

/// A started tool, waited for or interrupted.
class Process {
 public:
  /// Starts `args`, its stderr into `stderr_file`, its stdout to `stdout_fd` (-1: this one's).
  Process(const std::vector<std::string>& args, const fs::path& stderr_file, int stdout_fd = -1) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 2, stderr_file.c_str(), O_WRONLY | O_CREAT, 0644);
    if (stdout_fd >= 0) posix_spawn_file_actions_adddup2(&files, stdout_fd, 1);
    REQUIRE(posix_spawn(&pid_, argv[0], &files, nullptr, argv.data(), environ) == 0);
    posix_spawn_file_actions_destroy(&files);
  }
  /// Sends `signal` and waits: the exit status, or -1 when the signal killed it.
  int interrupt(int signal) {
    ::kill(pid_, signal);
    return wait();
  }
  /// Waits for it to end: its exit status, or -1 when a signal killed it.
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = 0;
};

}  // namespace

TEST_CASE("Every tool exits with 2 on a command-line error", "[tools]") {
  ScratchDir dir("tool_contract");
  for (const char* tool :
       {AGRIMOT_TRACK_EXE, AGRIMOT_EVAL_EXE, AGRIMOT_SIM_EXE, AGRIMOT_EXPERIMENT_EXE}) {
    INFO(tool);
    const auto r = run_command(tool, "--no-such-option", dir);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.error_output.begin(), r.error_output.end(), '\n') == 1);
    CHECK(run_command(tool, "--help > /dev/null", dir).exit_code == 0);
  }
}

TEST_CASE("agrimot-track and agrimot-eval: an error writing stdout gives exit 2, a closed pipe too",
          "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "in.ndjson", frame_of(1));
  const auto track =
      run_command(AGRIMOT_TRACK_EXE, (dir / "in.ndjson").string() + " > /dev/full", dir);
  CHECK(track.exit_code == 2);
  CHECK(track.error_output == "agrimot-track: <stdout>: cannot write: No space left on device\n");
  write_text(dir / "gt.txt", "1,1,10,10,20,20,1,-1,-1,-1\n");
  const auto eval = run_command(AGRIMOT_EVAL_EXE,
                                "--gt " + (dir / "gt.txt").string() + " --tracker " +
                                    (dir / "gt.txt").string() + " > /dev/full",
                                dir);
  CHECK(eval.exit_code == 2);
  CHECK(eval.error_output == "agrimot-eval: <stdout>: cannot write: No space left on device\n");
  // A reader that has gone: an error, not a silent death by SIGPIPE. The pipe's read end is
  // closed before the tool starts.
  int pipe_ends[2];
  REQUIRE(::pipe(pipe_ends) == 0);
  ::close(pipe_ends[0]);
  Process closed({AGRIMOT_TRACK_EXE, (dir / "in.ndjson").string()}, dir / "err.txt", pipe_ends[1]);
  ::close(pipe_ends[1]);
  CHECK(closed.wait() == 2);
  CHECK(read_text(dir / "err.txt") == "agrimot-track: <stdout>: cannot write: Broken pipe\n");
}

TEST_CASE("agrimot-track: a full disk gives exit 2 and keeps the old output whole", "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "in.ndjson", frame_of(20));
  write_text(dir / "wm.json", "old");
  // The file-size limit (1 KiB) fails the write as a full disk does.
  const auto r = run_command(
      "bash",
      "-c " + shell_word("ulimit -f 1; exec " + std::string(AGRIMOT_TRACK_EXE) + " " +
                         (dir / "in.ndjson").string() + " --out " + (dir / "wm.json").string()),
      dir);
  CHECK(r.exit_code == 2);
  CHECK(r.error_output.find((dir / "wm.json").string() + ": cannot write: File too large") !=
        std::string::npos);
  CHECK(read_text(dir / "wm.json") == "old");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"in.ndjson", "stderr.txt", "wm.json"});
}

TEST_CASE("agrimot-track: --out is not written when --mot cannot be", "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "in.ndjson", frame_of(2));
  const auto r = run_command(AGRIMOT_TRACK_EXE,
                             (dir / "in.ndjson").string() + " --out " + (dir / "wm.json").string() +
                                 " --mot " + (dir / "missing" / "mot.txt").string(),
                             dir);
  CHECK(r.exit_code == 2);
  CHECK_FALSE(fs::exists(dir / "wm.json"));
  CHECK(names_in(dir.path()) == std::vector<std::string>{"in.ndjson", "stderr.txt"});
}

TEST_CASE("agrimot-track: a FIFO given as --out is written to, not replaced", "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "in.ndjson", frame_of(1));
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0600) == 0);
  const auto r = run_command(
      "bash",
      "-c " + shell_word("cat " + (dir / "fifo").string() + " > " + (dir / "got.json").string() +
                         " & " + AGRIMOT_TRACK_EXE + " " + (dir / "in.ndjson").string() +
                         " --out " + (dir / "fifo").string() + "; status=$?; wait; exit $status"),
      dir);
  CHECK(r.exit_code == 0);
  CHECK(fs::is_fifo(fs::symlink_status(dir / "fifo")));
  CHECK(nlohmann::json::parse(read_text(dir / "got.json")).at("tracks").size() == 1);
}

TEST_CASE("agrimot-track: a NumericalError names the file and line", "[tools]") {
  ScratchDir dir("tool_contract");
  // Covariances of 1e308 m^2 are finite and positive definite, but S = P + R overflows.
  const std::string huge = R"({"mean": [0, 0, 1], "cov": [1e308, 0, 0, 0, 1e308, 0, 0, 0, 1e308]})";
  write_text(dir / "in.ndjson", R"({"frame": 1, "stamp": 0, "detections": [)" + huge + "]}\n" +
                                    R"({"frame": 2, "stamp": 1, "detections": [)" + huge + "]}\n");
  const auto r =
      run_command(AGRIMOT_TRACK_EXE,
                  (dir / "in.ndjson").string() + " --out " + (dir / "wm.json").string(), dir);
  CHECK(r.exit_code == 2);
  CHECK(r.error_output.find("agrimot-track: " + (dir / "in.ndjson").string() + ":2: ") == 0);
  CHECK_FALSE(fs::exists(dir / "wm.json"));
}

TEST_CASE("agrimot-track: a box of negative size is rejected as agrimot-eval rejects it",
          "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "in.ndjson",
             R"({"frame": 1, "stamp": 0, "detections": [{"mean": [0, 0, 1], )"
             R"("cov": [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4], "box": [5, 5, -1, 4]}]})"
             "\n");
  const auto r = run_command(AGRIMOT_TRACK_EXE, (dir / "in.ndjson").string(), dir);
  CHECK(r.exit_code == 2);
  CHECK(r.error_output.find(":1: detections[0].box: width and height must be >= 0") !=
        std::string::npos);
}

TEST_CASE("agrimot-track: SIGTERM while reading gives exit 2 and no output", "[tools]") {
  ScratchDir dir("tool_contract");
  const fs::path fifo = dir / "input";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  Process tool({AGRIMOT_TRACK_EXE, fifo.string(), "--out", (dir / "wm.json").string()},
               dir / "err.txt");
  const int writer = ::open(fifo.c_str(), O_WRONLY);  // the tool now waits for a line
  const std::string line = frame_of(1);
  REQUIRE(::write(writer, line.data(), line.size()) == static_cast<ssize_t>(line.size()));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  CHECK(tool.interrupt(SIGTERM) == 2);
  ::close(writer);
  CHECK(read_text(dir / "err.txt") ==
        "agrimot-track: interrupted by Terminated; no output written or replaced\n");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"err.txt", "input"});
}

TEST_CASE("agrimot-experiment: SIGINT during the run leaves no output and no staging folder",
          "[tools]") {
  ScratchDir dir("tool_contract");
  Process tool({AGRIMOT_EXPERIMENT_EXE, "--plants", "2", "--no-figures", "--out",
                (dir / "results").string()},
               dir / "err.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  CHECK(tool.interrupt(SIGINT) == 2);
  CHECK(names_in(dir.path()) == std::vector<std::string>{"err.txt"});
}

TEST_CASE("agrimot-experiment: a quote in --out runs no command", "[tools]") {
  ScratchDir dir("tool_contract");
  // A python3 of our own, first on the PATH, that records its arguments.
  fs::create_directories(dir / "bin");
  write_text(dir / "bin" / "python3", "#!/bin/sh\nprintf '%s\\n' \"$@\" >> \"$ARGS_FILE\"\n");
  fs::permissions(dir / "bin" / "python3", fs::perms::owner_all);
  const std::string out = (dir / "r'; touch pwned; '").string();
  const auto r = run_command("env",
                             "PATH=" + shell_word((dir / "bin").string() + ":/usr/bin:/bin") +
                                 " ARGS_FILE=" + shell_word((dir / "args.txt").string()) + " " +
                                 AGRIMOT_EXPERIMENT_EXE +
                                 " --plants 1 --heights 2 --viewpoints 2 --out " + shell_word(out),
                             dir);
  INFO(r.error_output);
  CHECK(r.exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "pwned"));
  CHECK_FALSE(fs::exists("pwned"));
  CHECK(fs::exists(fs::path(out) / "results.json"));
  // The probe for matplotlib, then the script with the staging folder beside --out: one word.
  const std::string args = read_text(dir / "args.txt");
  CHECK(args.find("-c\nimport matplotlib\n") == 0);
  CHECK(args.find("plot_results.py\n" + (dir / ".r'; touch pwned; '.").string()) !=
        std::string::npos);
}

TEST_CASE("agrimot-experiment: a full disk keeps the earlier results whole", "[tools]") {
  ScratchDir dir("tool_contract");
  const std::string run = std::string(AGRIMOT_EXPERIMENT_EXE) +
                          " --plants 1 --heights 2 --viewpoints 2 --no-figures --out " +
                          (dir / "r").string();
  REQUIRE(run_command("bash", "-c " + shell_word(run + " --seed 1"), dir).exit_code == 0);
  const std::string before = read_text(dir / "r" / "results.json");
  // Another seed, under a file-size limit of 4 KiB, which the point-cloud files exceed.
  const auto r =
      run_command("bash", "-c " + shell_word("ulimit -f 4; exec " + run + " --seed 2"), dir);
  CHECK(r.exit_code == 2);
  // Named as the file of the output folder it was to be, not by the staging folder's name.
  CHECK(r.error_output.find("\nagrimot-experiment: " + (dir / "r" / "ply").string()) !=
        std::string::npos);
  CHECK(read_text(dir / "r" / "results.json") == before);
  CHECK(names_in(dir.path()) == std::vector<std::string>{"r", "stderr.txt"});
}

TEST_CASE("agrimot-experiment leaves an unrelated R.partial alone", "[tools]") {
  ScratchDir dir("tool_contract");
  fs::create_directories(dir / "r.partial");
  write_text(dir / "r.partial" / "mine.txt", "keep");
  const auto r = run_command(
      AGRIMOT_EXPERIMENT_EXE,
      "--plants 1 --heights 2 --viewpoints 2 --no-figures --out " + (dir / "r").string(), dir);
  CHECK(r.exit_code == 0);
  CHECK(read_text(dir / "r.partial" / "mine.txt") == "keep");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"r", "r.partial", "stderr.txt"});
}

namespace {

/// A one-plant dataset by agrimot-sim in `dir`/data, its sequence renamed to `name`.
void dataset_named(const ScratchDir& dir, const std::vector<std::string>& names) {
  const auto sim = run_command(AGRIMOT_SIM_EXE,
                               "--plants " + std::to_string(names.size()) +
                                   " --heights 1 --viewpoints 2 --out " + (dir / "data").string(),
                               dir);
  REQUIRE(sim.exit_code == 0);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const fs::path file = dir / "data" / ("plant_0" + std::to_string(i + 1)) / "sequence.json";
    nlohmann::json j = nlohmann::json::parse(read_text(file));
    j["name"] = names[i];
    write_text(file, j.dump());
  }
}

}  // namespace

TEST_CASE("agrimot-experiment: sequence names that leave the output folder are rejected",
          "[tools]") {
  for (const std::string name : {"/tmp/agrimot_escape", "../../x", "a/b", "..", ".", "a\\b"}) {
    INFO(name);
    ScratchDir dir("tool_contract");
    dataset_named(dir, {name});
    const auto r = run_command(AGRIMOT_EXPERIMENT_EXE,
                               "--dataset " + (dir / "data").string() + " --no-figures --out " +
                                   (dir / "out" / "r").string(),
                               dir);
    CHECK(r.exit_code == 2);
    CHECK(r.error_output.find("plant_01/sequence.json: name: must") != std::string::npos);
    CHECK(names_in(dir.path()) == std::vector<std::string>{"data", "stderr.txt"});
    CHECK_FALSE(fs::exists("/tmp/agrimot_escape"));
  }
}

TEST_CASE("agrimot-experiment: two sequence folders of one name are rejected", "[tools]") {
  ScratchDir dir("tool_contract");
  dataset_named(dir, {"same", "same"});
  const auto r = run_command(
      AGRIMOT_EXPERIMENT_EXE,
      "--dataset " + (dir / "data").string() + " --no-figures --out " + (dir / "r").string(), dir);
  CHECK(r.exit_code == 2);
  CHECK(r.error_output.find("sequence name 'same' is also that of") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "r"));
}

TEST_CASE("agrimot-eval: a sequence folder whose name is not UTF-8 gives exit 2, not an abort",
          "[tools]") {
  ScratchDir dir("tool_contract");
  const std::string name = "plant\xff";  // a byte no UTF-8 text holds: JSON cannot name it
  for (const char* side : {"gt", "tracker"}) {
    fs::create_directories(dir / side / name);
    write_text(dir / side / name / (std::string(side) + ".txt"), "1,1,10,10,20,20,1,-1,-1,-1\n");
  }
  const auto r = run_command(
      AGRIMOT_EVAL_EXE,
      "--gt-dir " + (dir / "gt").string() + " --tracker-dir " + (dir / "tracker").string(), dir);
  CHECK(r.exit_code == 2);
  CHECK(r.error_output == "agrimot-eval: " + (dir / "gt" / name).string() +
                              ": the folder's name is not valid UTF-8\n");
}

TEST_CASE("agrimot-eval: huge frame numbers cost no memory and change no metric", "[tools]") {
  ScratchDir dir("tool_contract");
  // The same boxes on frames 1, 2, 3 and on frames 1, 10^8, 2^53: frames without boxes add
  // nothing to any metric, so the two evaluations must agree to the last digit.
  const std::string rows[] = {"%,1,10,10,20,20,1,-1,-1,-1", "%,2,50,10,20,20,1,-1,-1,-1"};
  const std::string tracker_rows[] = {"%,7,11,10,20,20,1,-1,-1,-1", "%,8,52,12,20,20,1,-1,-1,-1"};
  const auto frames_file = [&](const fs::path& file, const std::string(&lines)[2],
                               const std::vector<std::string>& frames) {
    std::string text;
    for (const std::string& f : frames) {
      for (const std::string& line : lines) text += f + line.substr(1) + "\n";
    }
    write_text(file, text);
  };
  fs::create_directories(dir / "dense");
  fs::create_directories(dir / "sparse");
  frames_file(dir / "dense" / "gt.txt", rows, {"1", "2", "3"});
  frames_file(dir / "dense" / "tracker.txt", tracker_rows, {"1", "2", "3"});
  frames_file(dir / "sparse" / "gt.txt", rows, {"1", "100000000", "9007199254740992"});
  frames_file(dir / "sparse" / "tracker.txt", tracker_rows, {"1", "100000000", "9007199254740992"});
  const auto evaluate = [&](const std::string& folder) {
    const auto r = run_command(AGRIMOT_EVAL_EXE,
                               "--gt " + (dir / folder / "gt.txt").string() + " --tracker " +
                                   (dir / folder / "tracker.txt").string() + " --out " +
                                   (dir / (folder + ".json")).string(),
                               dir);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(read_text(dir / (folder + ".json")));
  };
  const nlohmann::json dense = evaluate("dense");
  const nlohmann::json sparse = evaluate("sparse");
  CHECK(sparse.at("combined") == dense.at("combined"));
  CHECK(dense.at("combined").at("HOTA").get<double>() > 0.5);
}

namespace {

/// Frame `frame` with fruit at x = 0, 0.2, ... (one fewer every third frame) and clutter.
std::string fruit_frame(int frame) {
  std::string line = R"({"frame": )" + std::to_string(frame) + R"(, "stamp": )" +
                     std::to_string(0.5 * frame) + R"(, "detections": [)";
  const int count = frame % 3 == 0 ? 4 : 5;
  for (int i = 0; i < count; ++i) {
    if (i > 0) line += ", ";
    line += R"({"mean": [)" + std::to_string(0.2 * i + 0.001 * frame) +
            R"(, 0.5, 1.0], "cov": [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4], "box": [1, 2, 3, 4]})";
  }
  if (frame % 4 == 0) {
    line += R"(, {"mean": [5, 5, 5], "cov": [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]})";
  }
  return line + "]}\n";
}

std::string frames(int first, int last) {
  std::string text;
  for (int f = first; f <= last; ++f) text += fruit_frame(f);
  return text;
}

}  // namespace

TEST_CASE("agrimot-track --resume gives the world model of a run that never stopped", "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "all.ndjson", frames(1, 12));
  write_text(dir / "first.ndjson", frames(1, 5));
  write_text(dir / "rest.ndjson", frames(6, 12));
  const auto track = [&](const std::string& args) {
    const auto r = run_command(AGRIMOT_TRACK_EXE, args, dir);
    INFO(r.error_output);
    REQUIRE(r.exit_code == 0);
  };
  const std::string preset = " --preset recommended --n-init 1";
  track((dir / "all.ndjson").string() + preset + " --out " + (dir / "all.json").string());
  track((dir / "first.ndjson").string() + preset + " --out " + (dir / "first.json").string() +
        " --state " + (dir / "state.json").string());
  track((dir / "rest.ndjson").string() + " --resume " + (dir / "state.json").string() + " --out " +
        (dir / "resumed.json").string());
  const std::string all = read_text(dir / "all.json");
  CHECK(nlohmann::json::parse(all).at("tracks").size() >= 5);
  CHECK(read_text(dir / "resumed.json") == all);
  // The configuration is the state's: giving one as well is an error.
  CHECK(run_command(AGRIMOT_TRACK_EXE,
                    (dir / "rest.ndjson").string() + " --resume " + (dir / "state.json").string() +
                        " --preset paper",
                    dir)
            .exit_code == 2);
}

TEST_CASE("agrimot-track --state-every: a run stopped by a bad line goes on from its last state",
          "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "all.ndjson", frames(1, 9));
  write_text(dir / "broken.ndjson", frames(1, 6) + "{not json\n" + frames(7, 9));
  write_text(dir / "rest.ndjson", frames(7, 9));
  REQUIRE(run_command(AGRIMOT_TRACK_EXE,
                      (dir / "all.ndjson").string() + " --out " + (dir / "all.json").string(), dir)
              .exit_code == 0);
  const auto broken =
      run_command(AGRIMOT_TRACK_EXE,
                  (dir / "broken.ndjson").string() + " --state " + (dir / "state.json").string() +
                      " --state-every 3 --out " + (dir / "never.json").string(),
                  dir);
  CHECK(broken.exit_code == 2);
  CHECK_FALSE(fs::exists(dir / "never.json"));
  // The state of frame 6, the last multiple of 3 before the bad line.
  CHECK(nlohmann::json::parse(read_text(dir / "state.json")).at("frame") == 6);
  REQUIRE(run_command(AGRIMOT_TRACK_EXE,
                      (dir / "rest.ndjson").string() + " --resume " +
                          (dir / "state.json").string() + " --out " +
                          (dir / "resumed.json").string(),
                      dir)
              .exit_code == 0);
  CHECK(read_text(dir / "resumed.json") == read_text(dir / "all.json"));
}

TEST_CASE("agrimot-track --resume names a state file that is corrupted", "[tools]") {
  ScratchDir dir("tool_contract");
  write_text(dir / "in.ndjson", frames(1, 3));
  REQUIRE(run_command(AGRIMOT_TRACK_EXE,
                      (dir / "in.ndjson").string() + " --state " + (dir / "state.json").string() +
                          " --out " + (dir / "wm.json").string(),
                      dir)
              .exit_code == 0);
  std::string text = read_text(dir / "state.json");
  text[text.size() / 2] = text[text.size() / 2] == '1' ? '2' : '1';
  write_text(dir / "state.json", text);
  const auto r =
      run_command(AGRIMOT_TRACK_EXE,
                  (dir / "in.ndjson").string() + " --resume " + (dir / "state.json").string() +
                      " --out " + (dir / "wm.json").string(),
                  dir);
  CHECK(r.exit_code == 2);
  CHECK(r.error_output.find("agrimot-track: " + (dir / "state.json").string() + ": ") == 0);
}
