#pragma once
// The ED chute's --dump writer (the DE decks write their own dumps).
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include <fmt/core.h>

#include "chute_run.hpp"

namespace bagnold::apps::chute {

// --dump of an ED chute: frames at t = k EVERY (TIMESTEP k) appended to
// <dump>.part, the final state (TIMESTEP one more than the last k) when it
// is not one of them, and the file renamed to <dump> at the end of the run,
// so a killed run leaves only the .part and a previous <dump> stays whole.
// A resumed run starts the .part afresh at its checkpoint's time. Frames are
// streamed (a long run's dump need not fit in memory), each one flushed and
// checked, so a full disk stops the run at the frame that did not fit.
class EdDump {
 public:
  EdDump(const ChuteOptions& o, double t) : every_(o.dump_every) {
    if (!o.dump_given) return;
    path_ = dump_path(o);
    part_ = path_ + ".part";
    file_ = std::fopen(part_.c_str(), "w");
    if (file_ == nullptr) fail("cannot create its temporary " + part_, errno);
    k_ = static_cast<long long>(std::ceil(t / every_ - 1e-9));
  }
  ~EdDump() {
    if (file_ != nullptr) std::fclose(file_);
  }
  EdDump(const EdDump&) = delete;
  EdDump& operator=(const EdDump&) = delete;
  double next() const { return file_ != nullptr ? static_cast<double>(k_) * every_ : ed::kNever; }
  void frame_if_due(const EdChute& chute) {
    if (file_ == nullptr || chute.time() < next() - 1e-9) return;
    write(chute, k_++);
  }
  void finish(const EdChute& chute) {
    if (file_ == nullptr) return;
    frame_if_due(chute);
    if (chute.time() > last_ + 1e-9) write(chute, k_);
    if (::fsync(::fileno(file_)) != 0) fail("cannot flush to disk", errno);
    std::FILE* f = std::exchange(file_, nullptr);
    if (std::fclose(f) != 0) fail("cannot close", errno);
    if (::rename(part_.c_str(), path_.c_str()) != 0) fail("cannot rename " + part_ + " onto it", errno);
  }

 private:
  void write(const EdChute& chute, long long step) {
    errno = 0;
    if (!write_dump_frame(file_, chute.engine(), chute.time(), step) || std::fflush(file_) != 0)
      fail(fmt::format("cannot write the frame at t = {:g} tau", chute.time()), errno != 0 ? errno : EIO);
    last_ = chute.time();
  }
  // The run stops here: a dump with a frame missing is no dump.
  [[noreturn]] void fail(const std::string& what, int err) {
    if (file_ != nullptr) std::fclose(std::exchange(file_, nullptr));
    const bool had_part = !part_.empty() && ::unlink(part_.c_str()) == 0;
    throw schema::WriteError(fmt::format("--dump {}: {}: {} ({} unchanged{})", path_, what, std::strerror(err), path_,
                                         had_part ? ", its temporary removed" : ""));
  }
  double every_;
  std::string path_, part_;
  std::FILE* file_ = nullptr;
  long long k_ = 0;
  double last_ = -1;
};

}  // namespace bagnold::apps::chute
