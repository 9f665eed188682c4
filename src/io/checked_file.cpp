#include "hairl/io/checked_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace hairl {

namespace {
constexpr char kMagic[] = "HAIRL";  // then the kind, padded to 16 bytes
constexpr size_t kMagicSize = 16;
constexpr size_t kHeaderSize = kMagicSize + 4 + 8 + 8;

std::string magic_for(const std::string& kind) {
  std::string magic = std::string(kMagic) + "-" + kind;
  magic.resize(kMagicSize, '\0');
  return magic;
}

uint64_t fnv1a(const std::string& data) {
  uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : data) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <class T>
T get(const std::string& in, size_t at) {
  T value;
  std::memcpy(&value, in.data() + at, sizeof(T));
  return value;
}

void fsync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}
}  // namespace

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  fsync_path(temporary, O_RDONLY);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw CheckpointError("cannot move '" + temporary + "' to '" + path + "'");
  }
  const size_t slash = path.find_last_of('/');
  fsync_path(slash == std::string::npos ? "." : path.substr(0, slash),
             O_RDONLY | O_DIRECTORY);
}

void write_file_atomically(const std::string& path,
                           const std::string& contents) {
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), contents.size());
    out.close();
    if (!out) throw CheckpointError("cannot write '" + path + "'");
  });
}

std::string checked_bytes(const std::string& kind, uint32_t version,
                          const std::string& payload) {
  std::string header = magic_for(kind);
  put<uint32_t>(header, version);
  put<uint64_t>(header, payload.size());
  put<uint64_t>(header, fnv1a(payload));
  return header + payload;
}

void write_checked_file(const std::string& path, const std::string& kind,
                        uint32_t version, const std::string& payload) {
  write_file_atomically(path, checked_bytes(kind, version, payload));
}

std::string read_checked_file(const std::string& path, const std::string& kind,
                              uint32_t version) {
  return checked_payload(read_checkpoint_file(path, kind), path, kind, version);
}

std::string read_checkpoint_file(const std::string& path,
                                 const std::string& kind) {
  // A directory opens as a stream and fails on the first read, with a
  // message about filebufs.
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw CheckpointError("'" + path + "' is a directory; expected a " + kind +
                          " checkpoint file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CheckpointError("checkpoint '" + path +
                          "' does not exist or cannot be read");
  return std::string{std::istreambuf_iterator<char>(in), {}};
}

std::string checked_payload(const std::string& data, const std::string& name,
                            const std::string& kind, uint32_t version) {
  if (data.size() < kHeaderSize ||
      data.compare(0, kMagicSize, magic_for(kind)) != 0) {
    throw CheckpointError("'" + name + "' is not a hairl " + kind +
                          " checkpoint (or its header is damaged)");
  }
  const uint32_t file_version = get<uint32_t>(data, kMagicSize);
  if (file_version != version) {
    throw CheckpointError("checkpoint '" + name + "' has format version " +
                          std::to_string(file_version) +
                          "; this hairl reads version " +
                          std::to_string(version));
  }
  const uint64_t size = get<uint64_t>(data, kMagicSize + 4);
  const uint64_t checksum = get<uint64_t>(data, kMagicSize + 12);
  if (data.size() - kHeaderSize != size) {
    throw CheckpointError("checkpoint '" + name + "' is truncated: " +
                          std::to_string(data.size() - kHeaderSize) + " of " +
                          std::to_string(size) + " payload bytes");
  }
  std::string payload = data.substr(kHeaderSize);
  if (fnv1a(payload) != checksum) {
    throw CheckpointError("checkpoint '" + name +
                          "' is corrupt: its checksum does not match");
  }
  return payload;
}

}  // namespace hairl
