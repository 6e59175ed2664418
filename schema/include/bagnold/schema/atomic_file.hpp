#pragma once
// A file is replaced whole or not at all: written to a temporary beside it
// (<path>.tmp-<pid>), every write, the flush to disk and the close checked,
// then renamed onto it. A reader sees the old file or the whole new one; a
// full disk, a file-size limit or a folder that became read-only leaves the
// old file as it was and no temporary, and the error names the file and the
// system's cause. The one writer of every result, checkpoint, report and
// sidecar, so that none of them reports success for a file it did not write.
#include <stdexcept>
#include <string>
#include <string_view>

namespace bagnold::schema {

// A file that could not be written: "PATH: cannot write ...: <cause>" (e.g.
// "No space left on device", "File too large", "Read-only file system").
// A fault of the machine, not of the input: bagnold exits 1 on it.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Replaces path by bytes atomically; throws WriteError. Temporaries of path
// left by writers that no longer live (killed mid-write) are removed first.
void write_file_atomically(const std::string& path, std::string_view bytes);

// The temporary write_file_atomically(path, ...) writes in this process.
std::string temporary_of(const std::string& path);

}  // namespace bagnold::schema
