#pragma once
// Shared by the fuzz harnesses (tests/fuzz): the temporary file a harness
// hands to a reader that takes a path, a byte cursor over the fuzzer's input,
// and a checkpoint file around a payload.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/checkpoint_file.hpp"

namespace bagnold::fuzz {

// <TMPDIR>/bagnold-fuzz-<pid><suffix>: one per process and reader, so
// harnesses run side by side (or under -fork) never share a file.
inline std::string temp_path(const std::string& suffix) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/bagnold-fuzz-" + std::to_string(::getpid()) + suffix;
}

// Writes `bytes` to `path` and removes it again when destroyed.
class TempFile {
 public:
  TempFile(std::string path, const std::string& bytes) : path_(std::move(path)) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("fuzz harness: cannot write " + path_);
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Reads the fuzzer's bytes front to back; past the end every value is 0.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return empty() ? 0 : data_[pos_++]; }
  template <class T>
  T get() {
    unsigned char raw[sizeof(T)] = {};
    for (auto& c : raw) c = byte();
    T v;
    std::memcpy(&v, raw, sizeof(T));
    return v;
  }
  // Up to max_len bytes, the length taken from the input.
  std::string string(std::size_t max_len) {
    const std::size_t n = byte() % (max_len + 1);
    std::string s;
    for (std::size_t k = 0; k < n && !empty(); ++k) s.push_back(static_cast<char>(byte()));
    return s;
  }
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(data_) + pos_, reinterpret_cast<const char*>(data_) + size_);
    pos_ = size_;
    return s;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// The bytes write_checkpoint_file writes for `payload` in format `version`,
// with the checksum that version is verified with, so mutated payloads get
// past the checksum into the loaders.
inline std::string checkpoint_bytes(const ed::CheckpointKind& kind, std::uint32_t version, const std::string& payload) {
  ed::BinaryWriter w;
  for (char ch : kind.magic) w.put(ch);
  w.put(version);
  w.put<std::uint32_t>(0x01020304u);
  w.put<std::uint64_t>(payload.size());
  ed::BinaryWriter tail;
  tail.put(ed::fnv1a(payload, version < kind.first_standard_checksum));
  return w.bytes() + payload + tail.bytes();
}

// A fuzz input for a checkpoint reader: byte 0 odd, the rest is the whole
// file as given (the header checks); even, the rest is a payload wrapped in a
// valid header of version 1 + (byte 0 / 2) mod kind.version.
inline std::string checkpoint_input(const ed::CheckpointKind& kind, const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {};
  const std::string rest(reinterpret_cast<const char*>(data) + 1, reinterpret_cast<const char*>(data) + size);
  if (data[0] & 1u) return rest;
  return checkpoint_bytes(kind, 1u + (data[0] >> 1) % kind.version, rest);
}

}  // namespace bagnold::fuzz
