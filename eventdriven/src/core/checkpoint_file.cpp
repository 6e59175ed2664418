#include "bagnold/ed/checkpoint_file.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/error.hpp"
#include "bagnold/schema/atomic_file.hpp"

namespace bagnold::ed {
namespace {
constexpr std::uint32_t kEndianMarker = 0x01020304u;
}  // namespace

std::uint64_t fnv1a(const std::string& s, bool legacy) {
  std::uint64_t h = legacy ? 1469598103934665603ull : 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void write_checkpoint_file(const std::string& path, const CheckpointKind& kind, const std::string& payload) {
  BinaryWriter file;
  for (char ch : kind.magic) file.put(ch);
  file.put(kind.version);
  file.put(kEndianMarker);
  file.put<std::uint64_t>(payload.size());
  std::string bytes = file.bytes() + payload;
  BinaryWriter tail;
  tail.put(fnv1a(payload));
  bytes += tail.bytes();
  schema::write_file_atomically(path, bytes);
}

std::string read_checkpoint_file(const std::string& path, const CheckpointKind& kind, std::uint32_t& version) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw CheckpointError("checkpoint '" + path + "' is not a file" + (ec ? " (" + ec.message() + ")" : ""));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("checkpoint '" + path + "' cannot be opened");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t header = sizeof(kind.magic) + 4 + 4 + 8;
  if (bytes.size() < header + 8 || bytes.compare(0, sizeof(kind.magic), std::string(kind.magic, sizeof(kind.magic))) != 0)
    throw CheckpointError("'" + path + "' is not a " + kind.name);
  BinaryReader head(bytes);
  for (std::size_t k = 0; k < sizeof(kind.magic); ++k) head.get<char>();
  version = head.get<std::uint32_t>();
  const auto endian = head.get<std::uint32_t>();
  const auto length = head.get<std::uint64_t>();
  if (endian != kEndianMarker) throw CheckpointError("checkpoint '" + path + "' was written on a machine of other byte order");
  if (version < 1 || version > kind.version)
    throw CheckpointError("checkpoint '" + path + "' has format version " + std::to_string(version) +
                          "; this build reads versions 1 to " + std::to_string(kind.version));
  if (length != bytes.size() - header - 8)
    throw CheckpointError("checkpoint '" + path + "' is truncated (payload " + std::to_string(bytes.size() - header - 8) +
                          " of " + std::to_string(length) + " bytes)");
  std::string payload = bytes.substr(header, length);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + header + length, 8);
  if (stored != fnv1a(payload, version < kind.first_standard_checksum))
    throw CheckpointError("checkpoint '" + path + "' is corrupt (checksum mismatch)");
  return payload;
}

}  // namespace bagnold::ed
