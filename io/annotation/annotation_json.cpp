// graspscope: io/annotation/annotation_json.cpp — sidecar JSON (schema in annotation_sidecar.h).
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/formats/json_text.h"

namespace graspscope::io {
using nlohmann::json;

namespace {

// Refuses counts that could only come from a damaged file, before allocating labels for them.
constexpr std::uint64_t kMaxPointCount = std::uint64_t{1} << 31;

// Invalid UTF-8 (a note pasted from a binary source, a byte-named path) is replaced by U+FFFD
// rather than failing the save: losing one character beats losing the annotation.
std::string dumpValue(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

void appendRuns(std::string& out, const std::vector<PointLabel>& labels) {
  std::size_t lineStart = out.size();
  bool first = true;
  for (std::size_t i = 0; i < labels.size();) {
    std::size_t end = i + 1;
    while (end < labels.size() && labels[end] == labels[i])
      ++end;
    if (labels[i] != PointLabel::Unlabelled) {
      if (!first) out += ",";
      // A few runs per line keeps large sidecars readable and diffable.
      if (first || out.size() - lineStart > 90) {
        out += "\n      ";
        lineStart = out.size();
      } else {
        out += " ";
      }
      out += "[" + std::to_string(i) + ", " + std::to_string(end - i) + ", " +
             std::to_string(static_cast<int>(labels[i])) + "]";
      first = false;
    }
    i = end;
  }
  out += first ? "]" : "\n    ]";
}

std::uint64_t readCount(const json& value, const std::string& what, const std::string& source) {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer())
    throw Error(source, what + " must not be negative, got " + dumpValue(value));
  throw Error(source, what + " must be a non-negative integer, got " + dumpValue(value));
}

std::string readString(const json& object, const char* key, const std::string& where,
                       const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return {};
  if (!it->is_string())
    throw Error(source, where + "'" + key + "' must be a string, got " + dumpValue(*it));
  return it->get<std::string>();
}

const json& require(const json& object, const char* key, const std::string& where,
                    const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end()) throw Error(source, where + "missing '" + key + "'");
  return *it;
}

GraspAnnotation parseGrasp(const json& entry, std::size_t k, const std::string& source) {
  const std::string where = "grasps[" + std::to_string(k) + "]: ";
  if (!entry.is_object()) throw Error(source, where + "must be an object");
  GraspAnnotation a;
  a.graspIndex = readCount(require(entry, "index", where, source), where + "'index'", source);

  const json& row = require(entry, "grasp", where, source);
  if (!row.is_array() || row.size() != static_cast<std::size_t>(kGraspRowLength))
    throw Error(source, where + "'grasp' must be an array of 17 numbers");
  std::array<double, kGraspRowLength> values{};
  for (int i = 0; i < kGraspRowLength; ++i) {
    if (!row[i].is_number())
      throw Error(source, where + "'grasp' value " + std::to_string(i) + " is not a number");
    values[i] = row[i].get<double>();
  }
  a.grasp = Grasp::fromRow(values.data());
  if (const std::string problem = graspStorageProblem(a.grasp); !problem.empty())
    throw Error(source, where + "grasp " + std::to_string(a.graspIndex) + ": " + problem);

  const json& verdict = require(entry, "verdict", where, source);
  const auto v = verdict.is_string() ? parseGraspVerdict(verdict.get<std::string>()) : std::nullopt;
  if (!v)
    throw Error(source, where + "'verdict' must be \"unset\", \"good\" or \"bad\", got " +
                            dumpValue(verdict));
  a.verdict = *v;

  if (const auto it = entry.find("reason"); it != entry.end() && !it->is_null()) {
    const auto r = it->is_string() ? parseBadReason(it->get<std::string>()) : std::nullopt;
    if (!r) {
      std::string known;
      for (BadReason reason : allBadReasons())
        known += std::string(known.empty() ? "" : ", ") + badReasonKey(reason);
      throw Error(source, where + "unknown 'reason' " + dumpValue(*it) + " (known: " + known + ")");
    }
    a.reason = *r;
  }
  a.note = readString(entry, "note", where, source);
  return a;
}

std::vector<PointLabel> parseLabels(const json& labels, std::size_t pointCount,
                                    const std::string& source) {
  const std::string where = "point_labels: ";
  if (!labels.is_object()) throw Error(source, where + "must be an object");
  const json& encoding = require(labels, "encoding", where, source);
  if (encoding != "runs")
    throw Error(source, where + "unsupported encoding " + dumpValue(encoding) +
                            " (only \"runs\" is known)");
  const json& runs = require(labels, "runs", where, source);
  if (!runs.is_array()) throw Error(source, where + "'runs' must be an array");

  std::vector<PointLabel> out(pointCount, PointLabel::Unlabelled);
  std::uint64_t previousEnd = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string run = where + "run " + std::to_string(k) + " ";
    const json& r = runs[k];
    if (!r.is_array() || r.size() != 3)
      throw Error(source, run + "must be [start, length, label], got " + dumpValue(r));
    const std::uint64_t start = readCount(r[0], run + "start", source);
    const std::uint64_t length = readCount(r[1], run + "length", source);
    const std::uint64_t label = readCount(r[2], run + "label", source);
    if (length == 0) throw Error(source, run + "has length 0");
    if (label > kMaxPointLabel)
      throw Error(source, run + "has label " + std::to_string(label) + "; labels are 0 to 3");
    if (start < previousEnd)
      throw Error(source, run + "starts at " + std::to_string(start) +
                              ", inside or before the previous run (runs must ascend)");
    if (length > pointCount || start > pointCount - length)
      throw Error(source, run + dumpValue(r) + " labels points beyond point_count " +
                              std::to_string(pointCount));
    std::fill_n(out.begin() + static_cast<std::ptrdiff_t>(start), length,
                static_cast<PointLabel>(label));
    previousEnd = start + length;
  }
  return out;
}

}  // namespace

std::string annotationJson(const AnnotationDocument& d) {
  if (!d.pointLabels.empty() && d.pointLabels.size() != d.pointCount)
    throw Error("annotation document has " + std::to_string(d.pointLabels.size()) +
                " point labels for " + std::to_string(d.pointCount) + " points");
  std::string out = "{\n";
  out += "  \"format\": " + dumpValue(kAnnotationFormat) + ",\n";
  out += "  \"version\": " + std::to_string(kAnnotationVersion) + ",\n";
  out += "  \"input\": " + dumpValue(d.input) + ",\n";
  out += "  \"grasps_file\": " + dumpValue(d.graspsFile) + ",\n";
  out += std::string("  \"point_space\": ") +
         (d.pointSpace == AnnotationPointSpace::FramePixels ? "\"pixels\"" : "\"points\"") + ",\n";
  out += "  \"point_count\": " + std::to_string(d.pointCount) + ",\n";
  out += "  \"grasps\": [";
  bool first = true;
  for (const auto& [index, a] : d.grasps) {
    if (const std::string problem = graspStorageProblem(a.grasp); !problem.empty())
      throw Error("annotated grasp " + std::to_string(index) + " cannot be saved: " + problem);
    const auto row = a.grasp.toRow();
    // One grasp per line, keys in schema order, so a sidecar diffs line by line.
    out += first ? "\n    {" : ",\n    {";
    out += "\"index\": " + std::to_string(index);
    out += ", \"grasp\": " + dumpValue(json(std::vector<double>(row.begin(), row.end())));
    out += ", \"verdict\": " + dumpValue(graspVerdictKey(a.verdict));
    out += ", \"reason\": " + dumpValue(badReasonKey(a.reason));
    out += ", \"note\": " + dumpValue(a.note) + "}";
    first = false;
  }
  out += first ? "],\n" : "\n  ],\n";
  if (d.pointLabels.empty()) {
    out += "  \"point_labels\": null\n";
  } else {
    out += "  \"point_labels\": {\n    \"encoding\": \"runs\",\n    \"runs\": [";
    appendRuns(out, d.pointLabels);
    out += "\n  }\n";
  }
  out += "}\n";
  return out;
}

AnnotationDocument parseAnnotationJson(const std::string& text, const std::string& source) {
  const json j = parseJson(text, source);
  if (!j.is_object()) throw Error(source, "is not a graspscope annotation file (not an object)");
  const auto format = j.find("format");
  if (format == j.end() || *format != kAnnotationFormat)
    throw Error(source, std::string("is not a graspscope annotation file (\"format\" is ") +
                            (format == j.end() ? "missing" : dumpValue(*format)) + ", expected \"" +
                            kAnnotationFormat + "\")");
  const json& version = require(j, "version", "", source);
  if (version.is_number_unsigned() && version.get<std::uint64_t>() > kAnnotationVersion)
    throw Error(source, "was written by a newer graspscope (annotation version " +
                            dumpValue(version) + "); this build reads version " +
                            std::to_string(kAnnotationVersion));
  if (version != 1 && version != kAnnotationVersion)
    throw Error(source, "unsupported annotation version " + dumpValue(version));

  AnnotationDocument d;
  d.version = version.get<int>();
  if (d.version >= 2) {
    const json& space = require(j, "point_space", "", source);
    if (space == "pixels")
      d.pointSpace = AnnotationPointSpace::FramePixels;
    else if (space != "points")
      throw Error(source,
                  "'point_space' must be \"pixels\" or \"points\", got " + dumpValue(space));
  }
  d.input = readString(j, "input", "", source);
  d.graspsFile = readString(j, "grasps_file", "", source);
  const std::uint64_t count =
      readCount(require(j, "point_count", "", source), "'point_count'", source);
  if (count > kMaxPointCount)
    throw Error(source, "'point_count' " + std::to_string(count) + " is implausibly large");
  d.pointCount = static_cast<std::size_t>(count);

  if (const auto grasps = j.find("grasps"); grasps != j.end() && !grasps->is_null()) {
    if (!grasps->is_array()) throw Error(source, "'grasps' must be an array");
    for (std::size_t k = 0; k < grasps->size(); ++k) {
      GraspAnnotation a = parseGrasp((*grasps)[k], k, source);
      const std::size_t index = a.graspIndex;
      if (!d.grasps.emplace(index, std::move(a)).second)
        throw Error(source, "grasps[" + std::to_string(k) + "]: grasp index " +
                                std::to_string(index) + " is annotated twice");
    }
  }
  if (const auto labels = j.find("point_labels"); labels != j.end() && !labels->is_null())
    d.pointLabels = parseLabels(*labels, d.pointCount, source);
  return d;
}

}  // namespace graspscope::io
