// A FILE* whose text a test reads back (open_memstream): for code that
// writes its output and errors to streams it is handed.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace test_support {

class CapturedStream {
 public:
  CapturedStream() : stream_(open_memstream(&buffer_, &size_)) {}
  CapturedStream(const CapturedStream&) = delete;
  CapturedStream& operator=(const CapturedStream&) = delete;
  ~CapturedStream() {
    if (stream_ != nullptr) {
      std::fclose(stream_);
    }
    std::free(buffer_);
  }
  std::FILE* stream() const { return stream_; }
  std::string text() {
    std::fflush(stream_);
    return {buffer_, size_};
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* stream_;
};

}  // namespace test_support
