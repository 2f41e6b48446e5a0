#include "cli/line_input.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>
#include <unistd.h>

namespace cli {

LineReader::LineReader(int fd, std::size_t block) : fd_(fd), buf_(block) {}

// Moves the unfinished line to the front, grows the buffer if that line fills it, reads more.
bool LineReader::fill() {
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buf_.size()) buf_.resize(buf_.size() * 2);
  if (before_read_) before_read_();
  while (true) {
    const ssize_t r = ::read(fd_, buf_.data() + end_, buf_.size() - end_);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw std::system_error(errno, std::generic_category(), "reading standard input");
    if (r == 0) eof_ = true;
    end_ += static_cast<std::size_t>(r);
    return r > 0;
  }
}

bool LineReader::next(std::string_view& line) {
  while (true) {
    char* const first = buf_.data() + begin_;
    if (auto* nl = static_cast<char*>(std::memchr(first, '\n', end_ - begin_))) {
      std::size_t len = static_cast<std::size_t>(nl - first);
      begin_ += len + 1;
      if (len > 0 && first[len - 1] == '\r') --len;
      line = std::string_view(first, len);
      ++line_number_;
      return true;
    }
    if (eof_) {
      if (begin_ == end_) return false;
      // A last line without a newline.
      std::size_t len = end_ - begin_;
      if (first[len - 1] == '\r') --len;
      line = std::string_view(first, len);
      begin_ = end_;
      ++line_number_;
      return true;
    }
    fill();
  }
}

}  // namespace cli
