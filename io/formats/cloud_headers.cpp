// graspscope: io/formats/cloud_headers.cpp
#include "io/formats/cloud_headers.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream ss(line);
  std::vector<std::string> out;
  for (std::string w; ss >> w;)
    out.push_back(w);
  return out;
}

bool parseCount(const std::string& s, std::size_t& out) {
  // At most 15 digits: every product of two header numbers below then fits in 64 bits, and
  // std::stoull never throws.
  if (s.empty() || s.size() > 15 || !std::all_of(s.begin(), s.end(), ::isdigit)) return false;
  out = std::stoull(s);
  return true;
}

std::size_t plyTypeSize(const std::string& t) {
  static const std::map<std::string, std::size_t> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

std::string hexByte(unsigned char c) {
  const char* digits = "0123456789abcdef";
  return {digits[c >> 4], digits[c & 15]};
}

}  // namespace

void validatePcdFile(const std::string& path) {
  const auto bytes = readFileBytes(path);
  std::map<std::string, std::vector<std::string>> header;
  std::size_t pos = 0, dataStart = 0;
  std::string dataKind;
  while (pos < bytes.size()) {
    const auto* nl =
        static_cast<const std::uint8_t*>(std::memchr(bytes.data() + pos, '\n', bytes.size() - pos));
    const std::size_t end = nl ? static_cast<std::size_t>(nl - bytes.data()) : bytes.size();
    const std::string line(bytes.begin() + static_cast<long>(pos),
                           bytes.begin() + static_cast<long>(end));
    pos = end + 1;
    // PCL's reader mishandles field names with NUL or high bytes (a use-after-free inside
    // PCDReader::read, found by tests/fuzz/pcd_fuzz): a header is printable ASCII, or refused.
    for (const char c : line)
      if ((c < 0x20 || c > 0x7e) && c != '\t' && c != '\r')
        throw Error(path, "is not a PCD file (a header line holds the byte 0x" +
                              hexByte(static_cast<unsigned char>(c)) + ")");
    if (line.empty() || line[0] == '#') continue;
    auto w = words(line);
    // PCDReader::read dereferences null on a header line of blanks only (found by fuzzing); an
    // empty line it skips.
    if (w.empty()) throw Error(path, "is not a PCD file (a header line holds only blanks)");
    const std::string key = w[0];
    w.erase(w.begin());
    if (key == "DATA") {
      dataKind = w.empty() ? "" : w[0];
      dataStart = pos;
      break;
    }
    static const char* known[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE",      "TYPE",
                                  "COUNT",   "WIDTH",  "HEIGHT",  "VIEWPOINT", "POINTS"};
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return key == k; }) ==
        std::end(known))
      throw Error(path, "is not a PCD file (unexpected header line '" + line.substr(0, 40) + "')");
    header[key == "COLUMNS" ? "FIELDS" : key] = w;
  }
  if (dataKind.empty()) throw Error(path, "is not a PCD file (no DATA line)");
  if (dataKind != "ascii" && dataKind != "binary" && dataKind != "binary_compressed")
    throw Error(path,
                "PCD DATA must be ascii, binary or binary_compressed, not '" + dataKind + "'");
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS"})
    if (header[k].empty()) throw Error(path, std::string("PCD header has no ") + k);
  const std::size_t nFields = header["FIELDS"].size();
  if (header["COUNT"].empty()) header["COUNT"].assign(nFields, "1");
  if (header["SIZE"].size() != nFields || header["TYPE"].size() != nFields ||
      header["COUNT"].size() != nFields)
    throw Error(path, "PCD header lists " + std::to_string(nFields) +
                          " FIELDS but SIZE/TYPE/COUNT disagree");
  // Sizes are checked against the file before PCL sees them: PCL allocates POINTS × step bytes
  // from the header alone, so COUNT 99999999999 was a bad_alloc.
  constexpr std::size_t kMaxCount = std::size_t{1} << 20, kMaxPoints = std::size_t{1} << 32;
  std::size_t step = 0, values = 0;
  for (std::size_t i = 0; i < nFields; ++i) {
    std::size_t size = 0, count = 0;
    const std::string& type = header["TYPE"][i];
    if (!parseCount(header["SIZE"][i], size) || !parseCount(header["COUNT"][i], count) ||
        (type != "F" && type != "I" && type != "U") ||
        (size != 1 && size != 2 && size != 4 && size != 8))
      throw Error(path, "PCD field '" + header["FIELDS"][i] + "' has a bad SIZE/TYPE/COUNT");
    // PCL has no 1- or 2-byte floats: it reads such a field as 4 bytes (past the point's end
    // on the last point, found by tests/fuzz/pcd_fuzz).
    if (type == "F" && size != 4 && size != 8)
      throw Error(path, "PCD field '" + header["FIELDS"][i] + "' is a float of SIZE " +
                            header["SIZE"][i] + "; floats have SIZE 4 or 8");
    if (count == 0 || count > kMaxCount)
      throw Error(path, "PCD field '" + header["FIELDS"][i] + "' has COUNT " + header["COUNT"][i] +
                            ", outside 1.." + std::to_string(kMaxCount));
    step += size * count;
    values += count;
  }
  std::size_t width = 0, height = 0, points = 0;
  if (!parseCount(header["WIDTH"][0], width) || !parseCount(header["HEIGHT"][0], height) ||
      !parseCount(header["POINTS"][0], points) || width * height != points)
    throw Error(path, "PCD WIDTH x HEIGHT does not equal POINTS");
  if (points > kMaxPoints)
    throw Error(path, "PCD POINTS " + std::to_string(points) + " is more than 2^32");
  const std::size_t remaining = bytes.size() - std::min(dataStart, bytes.size());
  // ASCII data are numbers ("nan" and "inf" included) between blanks. PCL's reader mishandles
  // NUL and other bytes there (an allocation of 10^14 bytes inside PCDReader::read, found by
  // tests/fuzz/pcd_fuzz), so nothing else reaches it.
  if (dataKind == "ascii")
    for (std::size_t i = dataStart; i < bytes.size(); ++i) {
      const unsigned char c = bytes[i];
      if (c == 0 || (!std::isdigit(c) && !std::strchr("+-.eEnNaAiIfF \t\r\n", c)))
        throw Error(path, "PCD ASCII data hold the byte 0x" + hexByte(c) + " at byte " +
                              std::to_string(i) + ", which is not part of a number");
    }
  // Every ASCII value takes at least two bytes (a digit and a separator).
  if (dataKind == "ascii" && points > 0 && remaining / 2 / points < values)
    throw Error(path, "PCD ASCII data is truncated: " + std::to_string(points) + " points of " +
                          std::to_string(values) + " values cannot fit in " +
                          std::to_string(remaining) + " bytes");
  if (dataKind == "binary" && (step == 0 ? false : remaining / step < points)) {
    throw Error(path, "PCD data is truncated: " + std::to_string(points) + " points need " +
                          std::to_string(points * step) + " bytes, the file holds " +
                          std::to_string(remaining));
  }
  if (dataKind == "binary_compressed") {
    if (remaining < 8) throw Error(path, "PCD compressed data is truncated");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, bytes.data() + dataStart, 4);
    std::memcpy(&uncompressed, bytes.data() + dataStart + 4, 4);
    if (compressed > remaining - 8) throw Error(path, "PCD compressed data is truncated");
    if (uncompressed != points * step)
      throw Error(path, "PCD compressed data does not match POINTS");
  }
}

void validatePlyFile(const std::string& path) {
  const auto bytes = readFileBytes(path);
  const std::string head(
      bytes.begin(), bytes.begin() + static_cast<long>(std::min<std::size_t>(bytes.size(), 65536)));
  // end_header on a line of its own ("property end_header" is a damaged property line, which
  // crashed Open3D's reader: tests/fuzz/ply_fuzz), ended by its line feed: a file cut right
  // after "end_header" made Open3D's rply abort on an assertion (fuzz_ply, 2026-12-23).
  std::size_t endHeader = std::string::npos;
  for (std::size_t at = head.find("\nend_header"); at != std::string::npos;
       at = head.find("\nend_header", at + 1)) {
    const std::size_t after = at + 11;
    const bool lineFeed = after < head.size() && head[after] == '\n';
    const bool crlf = after + 1 < head.size() && head[after] == '\r' && head[after + 1] == '\n';
    if (lineFeed || crlf) {
      endHeader = at + 1;
      break;
    }
    if (after == bytes.size())
      throw Error(path,
                  "PLY file is truncated: nothing follows end_header, not even its line feed");
  }
  if (head.rfind("ply", 0) != 0 || endHeader == std::string::npos)
    throw Error(path, "is not a PLY file");
  const std::size_t dataStart = head.find('\n', endHeader) + 1;
  // A PLY header is ASCII text (UTF-8 allowed in comments). Open3D's reader leaks its buffers
  // when it stops on other bytes (form feeds in an element name, found by tests/fuzz/ply_fuzz),
  // so they are refused here.
  bool comment = false, lineStart = true;
  for (std::size_t i = 0; i < endHeader; ++i) {
    const auto c = static_cast<unsigned char>(head[i]);
    if (lineStart)
      comment = head.compare(i, 8, "comment ") == 0 || head.compare(i, 9, "obj_info ") == 0;
    lineStart = c == '\n';
    if ((c < 0x20 && c != '\t' && c != '\r' && c != '\n') || c == 0x7f || (c > 0x7f && !comment))
      throw Error(path, "is not a PLY file (its header holds the byte 0x" + hexByte(c) +
                            " at byte " + std::to_string(i) + ")");
  }
  std::istringstream lines(head.substr(0, endHeader));
  std::string line, format, current;
  std::set<std::string> propertyNames;  // of the current element
  // Every element's count and the fewest bytes one instance can take (binary: its fixed-size
  // properties and list counts; ASCII: a digit and a separator per property).
  std::vector<std::pair<std::size_t, std::size_t>> elementSizes;
  std::size_t vertices = 0, vertexStep = 0, elementsBeforeVertex = 0;
  bool hasX = false, hasY = false, hasZ = false, vertexHasList = false, seenVertex = false;
  while (std::getline(lines, line)) {
    const auto w = words(line);
    if (w.empty()) continue;
    // The header grammar, strictly: Open3D's reader misbehaves on lines it does not expect.
    const bool known = w[0] == "ply" || w[0] == "format" || w[0] == "comment" ||
                       w[0] == "obj_info" || w[0] == "element" || w[0] == "property";
    const bool property = w[0] == "property" &&
                          (w.size() == 3 ? plyTypeSize(w[1]) != 0
                                         : w.size() == 5 && w[1] == "list" &&
                                               plyTypeSize(w[2]) != 0 && plyTypeSize(w[3]) != 0);
    if (!known || (w[0] == "element" && w.size() != 3) || (w[0] == "property" && !property))
      throw Error(path, "is not a PLY file (bad header line '" + line.substr(0, 60) + "')");
    if (w[0] == "format" && w.size() >= 2) format = w[1];
    // Two properties of one name in an element crashed Open3D's reader (tests/fuzz/ply_fuzz).
    if (w[0] == "property" && !propertyNames.insert(w.back()).second)
      throw Error(path, "is not a PLY file (element '" + current + "' has two properties named '" +
                            w.back() + "')");
    if (w[0] == "element" && w.size() >= 3) {
      propertyNames.clear();
      current = w[1];
      std::size_t n = 0;
      if (!parseCount(w[2], n)) throw Error(path, "PLY element '" + current + "' has a bad count");
      elementSizes.emplace_back(n, 0);
      if (current == "vertex") {
        vertices = n;
        seenVertex = true;
      } else if (!seenVertex) {
        ++elementsBeforeVertex;
      }
    }
    if (w[0] == "property" && !elementSizes.empty())
      elementSizes.back().second +=
          format == "ascii" ? 2 : plyTypeSize(w[1] == "list" ? w[2] : w[1]);
    if (w[0] == "property" && w.size() >= 3 && current == "vertex") {
      const bool list = w[1] == "list";
      vertexHasList |= list;
      if (!list) vertexStep += plyTypeSize(w[1]);
      hasX |= w.back() == "x";
      hasY |= w.back() == "y";
      hasZ |= w.back() == "z";
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw Error(path, "PLY format must be ascii, binary_little_endian or binary_big_endian");
  if (!seenVertex) throw Error(path, "PLY file has no vertex element");
  if (!hasX || !hasY || !hasZ) throw Error(path, "PLY vertices have no x, y, z properties");
  // Open3D's reader visits every instance of every element: 46 billion instances of an element
  // without properties hung fuzz_ply (2026-12-23). Each element must fit in the bytes left.
  // (+1 for ASCII: the last value may end the file without its line feed.)
  std::size_t budget = bytes.size() - std::min(dataStart, bytes.size()) + (format == "ascii");
  for (std::size_t e = 0; e < elementSizes.size(); ++e) {
    const auto [count, least] = elementSizes[e];
    if (count == 0) continue;
    if (least == 0)
      throw Error(path, "PLY element " + std::to_string(e + 1) + " has " + std::to_string(count) +
                            " instances but no properties");
    if (count > budget / least)
      throw Error(path, "PLY data is truncated: element " + std::to_string(e + 1) + " has " +
                            std::to_string(count) + " instances of at least " +
                            std::to_string(least) + " bytes, " + std::to_string(budget) +
                            " bytes are left");
    budget -= count * least;
  }
  // Binary vertex data of fixed-size properties that comes first in the file: check its length.
  if (format != "ascii" && !vertexHasList && elementsBeforeVertex == 0) {
    const std::size_t remaining = bytes.size() - std::min(dataStart, bytes.size());
    if (remaining < vertices * vertexStep) {
      throw Error(path, "PLY vertex data is truncated: " + std::to_string(vertices) +
                            " vertices need " + std::to_string(vertices * vertexStep) +
                            " bytes, the file holds " + std::to_string(remaining));
    }
  }
}

}  // namespace graspscope::io
