// Runs a pixel codec where its failure cannot take the process down. Debian builds GDCM with
// assertions on, and its codecs assert (abort) on some corrupt compressed streams; a codec
// may also crash or hang on hostile input. The codec therefore runs in a forked child that
// writes the decoded bytes into memory shared with the parent; a child that aborts, crashes,
// fails or runs past its time limit becomes an io::Error, and the open study survives.
//
// A fork costs ~5-10 ms on the VMs we measured, as much as decoding a slice, so a child is
// forked once and then decodes one request after another; a new one replaces it after a crash.
#pragma once
#include <sys/types.h>

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace io::detail {

// The time a child may take for `bytes` of decoded pixels before it is killed.
double isolatedDecodeTimeoutS(std::size_t bytes);

class IsolatedDecoder {
 public:
  // work(request, out, bytes) runs in the child: it decodes what `request` names into `out`.
  using Work = std::function<void(const std::string& request, unsigned char* out, std::size_t bytes)>;
  explicit IsolatedDecoder(Work work);
  ~IsolatedDecoder();  // kills the child
  IsolatedDecoder(const IsolatedDecoder&) = delete;
  IsolatedDecoder& operator=(const IsolatedDecoder&) = delete;

  // Has the child run work(request, out, bytes) and returns `out`, valid until the next call.
  // An exception thrown by work is rethrown as io::Error with the same message; a crash, an
  // exit or running past timeoutS as io::Error("cannot decode '<file>' (<codec>): <what
  // happened>[: the child's last line on stderr]").
  const unsigned char* decode(const std::string& request, std::size_t bytes, const std::string& file,
                              const std::string& codec, double timeoutS);

  // Forks the child now unless one is running (a child that has died is replaced).
  void ensureStarted();

 private:
  void start(const std::string& failed);
  void stop(int* status = nullptr);  // kills and reaps the child (its wait status to *status)
  void reserve(std::size_t bytes, const std::string& failed);
  // The child dies with the thread that forked it (PR_SET_PDEATHSIG), a loading thread that
  // may have finished since (the start-up prefetch's, say): true once that thread has ended.
  bool orphaned() const;

  Work work_;
  pid_t pid_ = -1;
  pid_t forker_ = -1;  // the thread that forked pid_
  int pidFd_ = -1, socketFd_ = -1, stderrFd_ = -1, sharedFd_ = -1;  // socketFd_: requests and replies
  unsigned char* shared_ = nullptr;
  std::size_t sharedBytes_ = 0;
};

// Decoder children shared by the loading threads. Fork copies only the calling thread: a lock
// another thread holds at that moment (an allocator's, say) stays locked in the child for
// good, and the child hangs on it (seen under ASan: a decoder stuck until its time limit).
// So the loader calls prepare() before it starts its threads, and the children it forks then
// serve every load after, from whichever thread asks.
class DecoderPool {
 public:
  explicit DecoderPool(IsolatedDecoder::Work work);

  // Starts children until `count` are running (replacing any that died). Call it while no
  // other loading thread runs.
  void prepare(std::size_t count);

  // A decoder to oneself until the lease ends; waits while all are busy. With none prepared,
  // one is started on first use.
  class Lease {
   public:
    Lease(DecoderPool& pool, std::size_t index) : pool_(pool), index_(index) {}
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    IsolatedDecoder& decoder() const { return *pool_.decoders_[index_]; }

   private:
    DecoderPool& pool_;
    std::size_t index_;
  };
  Lease acquire();

 private:
  void growTo(std::size_t count);  // with mutex_ held

  IsolatedDecoder::Work work_;
  std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<std::unique_ptr<IsolatedDecoder>> decoders_;
  std::vector<bool> busy_;
};

}  // namespace io::detail
