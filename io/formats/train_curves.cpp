// graspscope: io/formats/train_curves.cpp
#include "io/formats/train_curves.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/color/colormap.h"
#include "engine/image/line_plot.h"
#include "io/formats/atomic_file.h"
#include "io/formats/png_io.h"

namespace graspscope::io {
namespace fs = std::filesystem;

void CurveTable::write(const fs::path& dir, const std::string& name) const {
  std::string csv;
  for (std::size_t k = 0; k < columns.size(); ++k)
    csv += (k ? "," : "") + columns[k];
  csv += "\n";
  std::vector<PlotSeries> series(columns.size() > keyColumns ? columns.size() - keyColumns : 0);
  for (std::size_t k = 0; k < series.size(); ++k)
    series[k].color = colormap(ColormapId::Categorical).category(static_cast<int>(k) + 1);
  for (const auto& r : rows) {
    char cell[64];
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (k < keyColumns)
        std::snprintf(cell, sizeof cell, "%s%.0f", k ? "," : "", r[k]);
      else
        std::snprintf(cell, sizeof cell, ",%.6g", r[k]);
      csv += cell;
      if (k >= keyColumns) series[k - keyColumns].values.push_back(r[k]);
    }
    csv += "\n";
  }
  io::writeFileAtomic((dir / (name + ".csv")).string(), csv);
  io::writePng((dir / (name + ".png")).string(), plotLogSeries(series));
}

void CurveTable::read(const fs::path& file) {
  if (!fs::exists(file)) return;
  const auto bytes = io::readFileBytes(file.string());
  const std::string text(bytes.begin(), bytes.end());
  std::size_t start = text.find('\n');
  if (start == std::string::npos) return;
  const std::string header = text.substr(0, start);
  std::size_t headerColumns = 1;
  for (char c : header)
    headerColumns += c == ',';
  if (headerColumns > columns.size()) return;  // another table: never mix it in
  while (start + 1 < text.size()) {
    const std::size_t end = text.find('\n', start + 1);
    const std::string line = text.substr(start + 1, end - start - 1);
    std::vector<double> r;
    std::size_t p = 0;
    while (p <= line.size()) {
      const std::size_t q = std::min(line.find(',', p), line.size());
      r.push_back(std::atof(line.substr(p, q - p).c_str()));
      p = q + 1;
    }
    if (r.size() == headerColumns) {
      r.resize(columns.size(), std::nan(""));
      rows.push_back(r);
    }
    if (end == std::string::npos) break;
    start = end;
  }
}

void CurveTable::dropFromEpoch(double epoch) {
  while (!rows.empty() && rows.back().front() >= epoch)
    rows.pop_back();
}

void CurveTable::dropFrom(double epoch, double step) {
  while (!rows.empty() &&
         (rows.back()[0] > epoch || (rows.back()[0] == epoch && rows.back()[1] >= step)))
    rows.pop_back();
}

}  // namespace graspscope::io
