#pragma once
// Reads a file descriptor line by line in big blocks (read(2) of 1 MiB at a time), handing out
// string_views into its own buffer: no per-line allocation, no iostream.
#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

namespace cli {

class LineReader {
 public:
  explicit LineReader(int fd, std::size_t block = std::size_t{1} << 20);

  // The next line without its "\n" or "\r\n"; valid until the next call. False at end of input.
  // Throws std::system_error if reading fails.
  bool next(std::string_view& line);

  // 1-based number of the line last returned by next().
  std::size_t line_number() const { return line_number_; }

  // Called just before every read(2), i.e. when the reader is about to wait for input. Callers
  // flush their output there, so that someone typing at a terminal sees each answer as soon as
  // the line is entered, while a pipe still gets one write per block.
  void on_before_read(std::function<void()> f) { before_read_ = std::move(f); }

 private:
  bool fill();
  int fd_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  std::size_t line_number_ = 0;
  std::function<void()> before_read_;
};

}  // namespace cli
