#pragma once
/// \file
/// A tracker's complete state (TrackerState) as a file, so that a tracker can stop and go on
/// later, in another process, with the very results it would have given without the stop. The
/// format, "agrimot-tracker-state" version 1, is JSON with a checksum (docs/dataset-format.md,
/// "Tracker state"); it is written atomically, so a failed write leaves the previous file.

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/filter/constant_position.hpp"
#include "agrimot/filter/constant_velocity.hpp"
#include "agrimot/io/detail/json_fields.hpp"
#include "agrimot/io/detail/json_file.hpp"
#include "agrimot/track/tracker.hpp"
#include "agrimot/track/tracker_state.hpp"

namespace agrimot::io {

namespace detail {

/// The "format" member of a tracker state file.
inline constexpr const char* tracker_state_format = "agrimot-tracker-state";
/// The version this code writes and reads.
inline constexpr int tracker_state_version = 1;

/// FNV-1a, 64 bits, of `text`. Each byte is xored in and the hash multiplied by an odd number,
/// both bijections of the hash, so two texts that differ in one byte, or of which one is the
/// other cut short, never have the same hash.
inline std::uint64_t fnv1a64(const char* data, std::size_t size) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// 16 lowercase hex digits.
inline std::string hex64(std::uint64_t v) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(v));
  return out;
}

/// How a motion model's type and parameters are written. Specialised for the library's models.
template <class Model>
struct ModelJson {
  static constexpr bool available = false;
};

template <class Scalar>
const char* scalar_name() {
  return sizeof(Scalar) == sizeof(float) ? "float" : "double";
}

template <class Scalar, int N>
struct ModelJson<ConstantPosition<Scalar, N>> {
  static constexpr bool available = true;
  static constexpr const char* name = "constant_position";
  static void write(const ConstantPosition<Scalar, N>& m, nlohmann::ordered_json& out) {
    out["q"] = static_cast<double>(m.q);
  }
  static void read(const nlohmann::json& in, ConstantPosition<Scalar, N>& m) {
    m.q = static_cast<Scalar>(finite_number(field(in, "q", "model"), "model.q"));
  }
};

template <class Scalar, int N>
struct ModelJson<ConstantVelocity<Scalar, N>> {
  static constexpr bool available = true;
  static constexpr const char* name = "constant_velocity";
  static void write(const ConstantVelocity<Scalar, N>& m, nlohmann::ordered_json& out) {
    out["acceleration_psd"] = static_cast<double>(m.acceleration_psd);
    out["initial_velocity_var"] = static_cast<double>(m.initial_velocity_var);
  }
  static void read(const nlohmann::json& in, ConstantVelocity<Scalar, N>& m) {
    m.acceleration_psd = static_cast<Scalar>(
        finite_number(field(in, "acceleration_psd", "model"), "model.acceleration_psd"));
    m.initial_velocity_var = static_cast<Scalar>(
        finite_number(field(in, "initial_velocity_var", "model"), "model.initial_velocity_var"));
  }
};

inline const char* cost_name(CostModel c) { return c == CostModel::paper ? "paper" : "innovation"; }
inline const char* gate_policy_name(GatePolicy p) {
  return p == GatePolicy::forbid ? "forbid" : "unassigned_cost";
}

/// `state` as the text of a tracker state file, checksum included.
template <class Model>
std::string tracker_state_text(const TrackerState<Model>& state) {
  using Json = nlohmann::ordered_json;
  static_assert(ModelJson<Model>::available,
                "save_tracker_state writes the library's motion models (ConstantPosition, "
                "ConstantVelocity) only");
  constexpr int n = Model::state_dim;
  Json doc;
  doc["format"] = tracker_state_format;
  doc["version"] = tracker_state_version;
  Json model;
  model["type"] = ModelJson<Model>::name;
  model["scalar"] = scalar_name<typename Model::ScalarType>();
  model["state_dim"] = n;
  ModelJson<Model>::write(state.model, model);
  doc["model"] = model;
  const TrackerConfig& c = state.config;
  Json config;
  config["cost"] = cost_name(c.cost);
  config["gate_policy"] = gate_policy_name(c.gate_policy);
  config["gate"] = c.gate;
  config["n_init"] = c.n_init;
  config["max_misses"] = c.max_misses ? Json(*c.max_misses) : Json(nullptr);
  config["process_noise"] = c.process_noise;
  config["covariance_floor"] = c.covariance_floor;
  config["recovery_gate"] = c.recovery_gate;
  config["spatial_index"] = c.spatial_index;
  config["index_cell"] = c.index_cell;
  config["max_pairs_per_frame"] = c.max_pairs_per_frame;
  doc["config"] = config;
  doc["frame"] = state.frame;
  doc["last_stamp"] = static_cast<double>(state.last_stamp);
  doc["next_id"] = state.next_id;
  Json tracks = Json::array();
  for (const auto& r : state.tracks) {
    Json mean = Json::array();
    Json cov = Json::array();
    for (int i = 0; i < n; ++i) {
      mean.push_back(static_cast<double>(r.state.mean(i)));
      for (int j = 0; j < n; ++j) cov.push_back(static_cast<double>(r.state.cov(i, j)));
    }
    Json t;
    t["id"] = r.id;
    t["status"] = r.status == TrackStatus::confirmed ? "confirmed" : "tentative";
    t["label"] = r.label;
    t["mean"] = mean;
    t["cov"] = cov;
    t["box"] = {static_cast<double>(r.box.x), static_cast<double>(r.box.y),
                static_cast<double>(r.box.w), static_cast<double>(r.box.h)};
    t["score"] = static_cast<double>(r.score);
    t["birth_frame"] = r.birth_frame;
    t["last_frame"] = r.last_frame;
    t["hits"] = r.hits;
    t["run"] = r.run;
    tracks.push_back(t);
  }
  doc["tracks"] = tracks;
  // The checksum covers every byte before its own member, which closes the file.
  std::string text = json_text(doc);
  text.resize(text.size() - 3);  // "\n}\n"
  text += ",\n  ";
  const std::uint64_t sum = fnv1a64(text.data(), text.size());
  text += "\"checksum\": \"fnv1a64:" + hex64(sum) + "\"\n}\n";
  return text;
}

/// Checks the checksum of a tracker state file's text; ParseError naming `path` when it fails.
inline void check_tracker_state_checksum(const std::string& text, const std::string& path) {
  static const std::string key = "\"checksum\": \"fnv1a64:";
  const std::size_t at = text.rfind(key);
  const std::size_t digits = at + key.size();
  const char* const tail = "\"\n}\n";
  if (at == std::string::npos || text.size() != digits + 16 + std::strlen(tail) ||
      text.compare(digits + 16, std::string::npos, tail) != 0) {
    throw ParseError(path, 0,
                     "not a complete tracker state file: it must end with its \"checksum\" "
                     "member (truncated?)");
  }
  const std::string expected = hex64(fnv1a64(text.data(), at));
  if (text.compare(digits, 16, expected) != 0) {
    throw ParseError(path, 0,
                     "checksum mismatch: the file is corrupted (its content hashes to fnv1a64:" +
                         expected + ")");
  }
}

template <class Scalar, int N, class Matrix>
void read_matrix(const nlohmann::json& value, const std::string& path, Matrix& out) {
  double v[static_cast<std::size_t>(N * N)];
  finite_numbers(value, static_cast<std::size_t>(N * N), path, v);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) out(i, j) = static_cast<Scalar>(v[i * N + j]);
  }
}

/// The TrackerState of a parsed file whose checksum is right (InvalidArgument naming the JSON
/// path of a bad member).
template <class Model>
TrackerState<Model> tracker_state_from_json(const nlohmann::json& doc) {
  using Scalar = typename Model::ScalarType;
  constexpr int n = Model::state_dim;
  object(doc, "");
  require(string(field(doc, "format", ""), "format") == tracker_state_format, "format",
          std::string("must be \"") + tracker_state_format + "\"");
  const int version = integer<int>(field(doc, "version", ""), "version");
  require(version == tracker_state_version, "version",
          "is " + std::to_string(version) + "; this build reads version " +
              std::to_string(tracker_state_version));
  TrackerState<Model> state;
  const nlohmann::json& model = object(field(doc, "model", ""), "model");
  const std::string& type = string(field(model, "type", "model"), "model.type");
  const std::string& scalar = string(field(model, "scalar", "model"), "model.scalar");
  const int dim = integer<int>(field(model, "state_dim", "model"), "model.state_dim");
  if (type != ModelJson<Model>::name || scalar != scalar_name<Scalar>() || dim != n) {
    throw InvalidArgument("model: the file holds the state of a tracker with model " + type + " (" +
                          scalar + ", state_dim " + std::to_string(dim) +
                          "), not of the one asked for: " + ModelJson<Model>::name + " (" +
                          scalar_name<Scalar>() + ", state_dim " + std::to_string(n) + ")");
  }
  ModelJson<Model>::read(model, state.model);

  const nlohmann::json& config = object(field(doc, "config", ""), "config");
  TrackerConfig& c = state.config;
  const std::string& cost = string(field(config, "cost", "config"), "config.cost");
  require(cost == "paper" || cost == "innovation", "config.cost",
          "must be \"paper\" or \"innovation\"");
  c.cost = cost == "paper" ? CostModel::paper : CostModel::innovation;
  const std::string& policy = string(field(config, "gate_policy", "config"), "config.gate_policy");
  require(policy == "forbid" || policy == "unassigned_cost", "config.gate_policy",
          "must be \"forbid\" or \"unassigned_cost\"");
  c.gate_policy = policy == "forbid" ? GatePolicy::forbid : GatePolicy::unassigned_cost;
  c.gate = finite_number(field(config, "gate", "config"), "config.gate");
  c.n_init = integer<int>(field(config, "n_init", "config"), "config.n_init");
  const nlohmann::json& max_misses = field(config, "max_misses", "config");
  if (!max_misses.is_null()) c.max_misses = integer<int>(max_misses, "config.max_misses");
  c.process_noise = finite_number(field(config, "process_noise", "config"), "config.process_noise");
  c.covariance_floor =
      finite_number(field(config, "covariance_floor", "config"), "config.covariance_floor");
  c.recovery_gate = finite_number(field(config, "recovery_gate", "config"), "config.recovery_gate");
  c.spatial_index = boolean(field(config, "spatial_index", "config"), "config.spatial_index");
  c.index_cell = finite_number(field(config, "index_cell", "config"), "config.index_cell");
  c.max_pairs_per_frame = integer<std::size_t>(field(config, "max_pairs_per_frame", "config"),
                                               "config.max_pairs_per_frame", 1);

  state.frame = integer<std::int64_t>(field(doc, "frame", ""), "frame", 0);
  state.last_stamp = static_cast<Scalar>(finite_number(field(doc, "last_stamp", ""), "last_stamp"));
  state.next_id = integer<TrackId>(field(doc, "next_id", ""), "next_id", 1);
  const nlohmann::json& tracks = array(field(doc, "tracks", ""), "tracks");
  state.tracks.resize(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const std::string path = element_path("tracks", i);
    const nlohmann::json& t = object(tracks[i], path);
    auto& r = state.tracks[i];
    const auto member = [&](const char* key) -> const nlohmann::json& {
      return field(t, key, path);
    };
    const auto name = [&](const char* key) { return member_path(path, key); };
    r.id = integer<TrackId>(member("id"), name("id"), 1);
    const std::string& status = string(member("status"), name("status"));
    require(status == "tentative" || status == "confirmed", name("status"),
            "must be \"tentative\" or \"confirmed\"");
    r.status = status == "confirmed" ? TrackStatus::confirmed : TrackStatus::tentative;
    r.label = integer<int>(member("label"), name("label"));
    double mean[static_cast<std::size_t>(n)];
    finite_numbers(member("mean"), static_cast<std::size_t>(n), name("mean"), mean);
    for (int k = 0; k < n; ++k) r.state.mean(k) = static_cast<Scalar>(mean[k]);
    read_matrix<Scalar, n>(member("cov"), name("cov"), r.state.cov);
    double box[4];
    finite_numbers(member("box"), 4, name("box"), box);
    r.box = {static_cast<Scalar>(box[0]), static_cast<Scalar>(box[1]), static_cast<Scalar>(box[2]),
             static_cast<Scalar>(box[3])};
    r.score = static_cast<Scalar>(finite_number(member("score"), name("score")));
    r.birth_frame = integer<std::int64_t>(member("birth_frame"), name("birth_frame"));
    r.last_frame = integer<std::int64_t>(member("last_frame"), name("last_frame"));
    r.hits = integer<int>(member("hits"), name("hits"));
    r.run = integer<int>(member("run"), name("run"));
  }
  return state;
}

/// The TrackerState in the file at `path`, not yet checked by a tracker.
template <class Model>
TrackerState<Model> tracker_state_fields(const std::string& text, const std::string& name) {
  check_tracker_state_checksum(text, name);
  const nlohmann::json doc = parse_json_text(text, name);
  return parse_in_file(name, [&] { return tracker_state_from_json<Model>(doc); });
}

template <class Model>
TrackerState<Model> read_tracker_state_fields(const std::string& path) {
  return tracker_state_fields<Model>(read_text_file(path), path);
}

/// Writes `text` to `path` through a temporary file in the same folder: written, flushed to the
/// disk, then renamed over `path`, so that `path` holds either its previous content or all of
/// `text`, whatever happens. The file is readable and writable by its owner only (mkstemp's
/// mode). Error naming the path on failure (the temporary file is removed).
inline void write_file_atomically(const std::string& path, const std::string& text) {
  std::string temp = path + ".tmp.XXXXXX";
  const auto fail = [&](const std::string& what, int fd) {
    const int code = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    throw Error(path + ": " + what + ": " + std::strerror(code));
  };
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    throw Error(path + ": cannot create a temporary file beside it: " + std::strerror(errno));
  }
  for (std::size_t done = 0; done < text.size();) {
    const ::ssize_t wrote = ::write(fd, text.data() + done, text.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) fail("writing " + temp + " failed", fd);
    done += static_cast<std::size_t>(wrote);
  }
  if (::fsync(fd) != 0) fail("flushing " + temp + " to disk failed", fd);
  if (::close(fd) != 0) fail("closing " + temp + " failed", -1);
  if (std::rename(temp.c_str(), path.c_str()) != 0) fail("renaming " + temp + " failed", -1);
  // The rename is durable once the folder is flushed too.
  const std::size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const int dir = ::open(folder.c_str(), O_RDONLY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace detail

/// The text of the state file of `state`: what save_tracker_state writes, for a caller that
/// writes its files its own way (agrimot-track does, to keep its outputs' contract).
template <class Model>
std::string tracker_state_file_text(const TrackerState<Model>& state) {
  return detail::tracker_state_text(state);
}

/// Writes `state` to the file at `path` ("agrimot-tracker-state" version 1), atomically: the
/// previous file at `path`, if any, stays whole until the new one is complete on disk. Throws
/// Error naming the path when the file cannot be written.
template <class Model>
void save_tracker_state(const std::string& path, const TrackerState<Model>& state) {
  detail::write_file_atomically(path, tracker_state_file_text(state));
}

/// Writes tracker.state() to the file at `path`, as above: e.g. after each frame, so that a
/// process that stops can go on with load_tracker_state().
template <class Model>
void save_tracker_state(const std::string& path, const Tracker<Model>& tracker) {
  save_tracker_state(path, tracker.state());
}

/// The TrackerState in the file at `path`, for a tracker of motion model `Model`. Throws
/// ParseError naming the file when it cannot be read, is cut short or corrupted (its checksum),
/// is not a tracker state of a version this build reads, holds the state of a tracker of another
/// model or scalar, or holds a state no tracker can be in.
template <class Model>
TrackerState<Model> read_tracker_state(const std::string& path) {
  TrackerState<Model> state = detail::read_tracker_state_fields<Model>(path);
  // Checked as a tracker checks it, so that a state read here always builds one.
  detail::parse_in_file(path, [&] { return Tracker<Model>(state).frame(); });
  return state;
}

/// The TrackerState in `text`, the content of a state file (tracker_state_file_text() of a
/// state), for a tracker of motion model `Model`: what read_tracker_state() does once it has read
/// the file, for a caller that keeps states elsewhere (a database, a message, a Python pickle).
/// `name` stands for the file in errors. Throws ParseError as read_tracker_state() does.
template <class Model>
TrackerState<Model> tracker_state_from_text(const std::string& text, const std::string& name) {
  TrackerState<Model> state = detail::tracker_state_fields<Model>(text, name);
  detail::parse_in_file(name, [&] { return Tracker<Model>(state).frame(); });
  return state;
}

/// The tracker saved in the file at `path`, going on from where it stopped: the same results,
/// to the last bit, as the tracker that saved it. `TrackerType` is the tracker asked for (e.g.
/// Tracker3d); a file of another model or scalar is rejected. Throws as read_tracker_state().
template <class TrackerType>
TrackerType load_tracker_state(const std::string& path) {
  const auto state = detail::read_tracker_state_fields<typename TrackerType::ModelType>(path);
  return detail::parse_in_file(path, [&] { return TrackerType(state); });
}

}  // namespace agrimot::io
