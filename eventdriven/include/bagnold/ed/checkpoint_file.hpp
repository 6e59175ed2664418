#pragma once
// The file around a checkpoint payload: 8 magic bytes, format version,
// endianness marker, payload length, payload, FNV-1a 64 checksum of the
// payload. Written atomically (schema::write_file_atomically: a full disk
// throws schema::WriteError and leaves the previous checkpoint whole); read
// with every check a foreign, truncated or corrupt file fails (CheckpointError
// naming the file).
#include <cstdint>
#include <string>

namespace bagnold::ed {

struct CheckpointKind {
  char magic[8];
  const char* name;          // "bagnold ED checkpoint": what a foreign file is not
  std::uint32_t version;     // written; read: 1 to version
  // Versions below this were checksummed with the offset basis a digit short
  // (1469598103934665603) and are still verified with it.
  std::uint32_t first_standard_checksum = 1;
};

// FNV-1a 64 (Fowler, Noll, Vo: offset basis 14695981039346656037, prime
// 1099511628211); `legacy`: the short offset basis.
std::uint64_t fnv1a(const std::string& s, bool legacy = false);

void write_checkpoint_file(const std::string& path, const CheckpointKind& kind, const std::string& payload);
// The payload; `version` is set to the file's format version.
std::string read_checkpoint_file(const std::string& path, const CheckpointKind& kind, std::uint32_t& version);

}  // namespace bagnold::ed
