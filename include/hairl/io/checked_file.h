// Files that know when they are damaged: a header (magic, format version,
// payload length, FNV-1a 64 checksum) before the payload, written
// atomically. Checkpoints of every kind use it.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace hairl {

// What is wrong with a file, in words for the user.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `write(temporary_path)`'s file to `path` atomically: a crash or an
// exception leaves the old file (or none), never a partial one.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

// Writes `contents` to `path` through write_atomically; throws
// CheckpointError naming `path` when it cannot be written whole (a missing
// folder, a full disk), leaving the old file.
void write_file_atomically(const std::string& path,
                           const std::string& contents);

// `kind` names the file's purpose in the magic ("policy", "trainer").
void write_checked_file(const std::string& path, const std::string& kind,
                        uint32_t version, const std::string& payload);

// Returns the payload. Throws CheckpointError when the file is missing, is
// not a hairl `kind` file, has another version than `version`, is truncated
// or fails its checksum.
std::string read_checked_file(const std::string& path, const std::string& kind,
                              uint32_t version);

// A `kind` checkpoint file's bytes, unchecked. Throws CheckpointError for a
// folder or a file that cannot be read.
std::string read_checkpoint_file(const std::string& path,
                                 const std::string& kind);

// The same checked format in memory (what a checked file holds), for bytes
// sent to another process; `name` says where they came from in messages.
std::string checked_bytes(const std::string& kind, uint32_t version,
                          const std::string& payload);
std::string checked_payload(const std::string& data, const std::string& name,
                            const std::string& kind, uint32_t version);

}  // namespace hairl
