// graspscope: io/formats/sdf_file.cpp
#include "io/formats/sdf_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {
namespace {

constexpr std::size_t kMaxCells = std::size_t{1} << 28;

// A cursor over the file's bytes that reads whitespace-separated numbers and tracks lines.
class Scanner {
 public:
  Scanner(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  bool atEnd() {
    skipSpace();
    return pos_ >= text_.size();
  }
  std::size_t line() const { return line_; }
  std::size_t bytesLeft() const { return text_.size() - pos_; }

  std::string token() {
    skipSpace();
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])))
      ++pos_;
    return text_.substr(b, pos_ - b);
  }

  double number(const char* what) {
    skipSpace();
    if (pos_ >= text_.size())
      throw Error(path_, std::string("ends before ") + what + " (line " + std::to_string(line_) +
                             "): the file is truncated");
    const char* b = text_.data() + pos_;
    char* e = nullptr;
    const double v = std::strtod(b, &e);
    const std::size_t used = static_cast<std::size_t>(e - b);
    if (used == 0 || (pos_ + used < text_.size() &&
                      !std::isspace(static_cast<unsigned char>(text_[pos_ + used]))))
      throw Error(path_, std::string(what) + " on line " + std::to_string(line_) + " is '" +
                             token() + "', not a number");
    pos_ += used;
    if (!std::isfinite(v))
      throw Error(path_, std::string(what) + " on line " + std::to_string(line_) +
                             " is not finite (" + std::string(b, used) + ")");
    return v;
  }

 private:
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  const std::string& path_;
  const std::string& text_;
  std::size_t pos_ = 0, line_ = 1;
};

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot be opened (missing or unreadable)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Error(path, "could not be read");
  return s.str();
}

void appendShortest(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

SdfGrid readSdf(const std::string& path) {
  const std::string text = readText(path);
  Scanner in(path, text);
  SdfGrid g;
  for (int a = 0; a < 3; ++a) {
    const double d = in.number("the grid size");
    if (d != std::floor(d) || d < 1 || d > 4096)
      throw Error(path, "grid size " + std::to_string(d) +
                            " on line 1 is not a whole number of cells in 1..4096");
    g.dims[a] = static_cast<int>(d);
  }
  if (in.line() != 1) throw Error(path, "line 1 must hold the three grid sizes nx ny nz");
  if (g.size() > kMaxCells)
    throw Error(path, "grid " + std::to_string(g.dims.x()) + "x" + std::to_string(g.dims.y()) +
                          "x" + std::to_string(g.dims.z()) + " has more than 2^28 cells");
  for (int a = 0; a < 3; ++a)
    g.origin[a] = in.number("the origin");
  if (in.line() != 2) throw Error(path, "line 2 must hold the three origin coordinates");
  g.resolution = in.number("the cell size");
  if (in.line() != 3) throw Error(path, "line 3 must hold the cell size alone");
  if (!(g.resolution > 0))
    throw Error(path, "cell size " + std::to_string(g.resolution) + " is not positive");
  // Reserved up to what the bytes can hold (a value and its separator take two at least), not
  // what the header declares: a 35-byte file promising 2^27 cells zero-filled a gigabyte first
  // (found by fuzzing, as a timeout).
  g.values.reserve(std::min(g.size(), in.bytesLeft() / 2 + 1));
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (in.atEnd())
      throw Error(path, "holds " + std::to_string(i) + " values, but its header " +
                            std::to_string(g.dims.x()) + " " + std::to_string(g.dims.y()) + " " +
                            std::to_string(g.dims.z()) + " needs " + std::to_string(g.size()) +
                            ": the file is truncated");
    g.values.push_back(in.number("a distance value"));
  }
  if (!in.atEnd())
    throw Error(path, "has more values than its header " + std::to_string(g.dims.x()) + " " +
                          std::to_string(g.dims.y()) + " " + std::to_string(g.dims.z()) +
                          " promises (extra data from line " + std::to_string(in.line()) + ")");
  return g;
}

void writeSdf(const std::string& path, const SdfGrid& g) {
  if (g.values.size() != g.size() || g.size() == 0 || !(g.resolution > 0))
    throw Error(path, "refusing to write an SDF whose header and values disagree");
  std::string out;
  out.reserve(g.values.size() * 12 + 128);
  out += std::to_string(g.dims.x()) + " " + std::to_string(g.dims.y()) + " " +
         std::to_string(g.dims.z()) + "\n";
  for (int a = 0; a < 3; ++a) {
    appendShortest(out, g.origin[a]);
    out += a < 2 ? ' ' : '\n';
  }
  appendShortest(out, g.resolution);
  out += '\n';
  for (double v : g.values) {
    if (!std::isfinite(v)) throw Error(path, "refusing to write a non-finite distance value");
    appendShortest(out, v);
    out += '\n';
  }
  writeFileAtomic(path, out);
}

}  // namespace graspscope::io
